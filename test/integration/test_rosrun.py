"""`rosrun pointing_gesture <node>` finds exactly one executable of each name and
starts the node, with no terminal (stdin closed), as a user's script would; every
node reads its parameters through one reader: its YAML is used in full, a misspelt
parameter is reported, a bad value stops it with the same wording."""
import os
import shutil
import socket
import subprocess
import time

import pytest

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
TESTDATA = os.path.join(REPO, "..", "shared", "testdata", "d435_pointing")
NODES = ["pointing_node", "detector_node", "behaviour_node", "sim_camera_node",
         "sim_robot_node", "frame_player_node"]
YAML = {"pointing_node": "pointing.yaml", "detector_node": "detector.yaml",
        "behaviour_node": "behaviour.yaml"}
BAD = {"pointing_node": ("max_age", "abc", "must be a number"),
       "detector_node": ("threads", "two", "must be an integer"),
       "behaviour_node": ("window_size", "1.5", "must be an integer"),
       "sim_camera_node": ("rate", "fast", "must be a number"),
       "sim_robot_node": ("rate", "-1", "must be positive"),
       "frame_player_node": ("rate", "fast", "must be a number")}
pytestmark = pytest.mark.skipif(shutil.which("rosrun") is None or
                                shutil.which("roscore") is None, reason="needs ROS")


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def master():
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % port)
    core = subprocess.Popen(["roscore", "-p", str(port)], env=env, stdin=subprocess.DEVNULL,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    import rosgraph
    deadline = time.monotonic() + 30
    while not rosgraph.Master("/test_rosrun", master_uri=env["ROS_MASTER_URI"]).is_online():
        assert time.monotonic() < deadline, "roscore did not start"
        time.sleep(0.2)
    yield env
    core.terminate()
    core.wait(20)


def registered(env, name):
    import rosgraph
    try:
        rosgraph.Master("/test_rosrun", master_uri=env["ROS_MASTER_URI"]).lookupNode(name)
        return True
    except rosgraph.MasterError:
        return False


def test_rosrun_finds_each_node_once(master):
    """rosrun's own search (its script, ROS 1.15-1.16): the devel-space relay and the
    script it runs, which rosrun resolves to the relay; no file-system loops."""
    for node in NODES:
        search = ('pkg=$(rospack find pointing_gesture); '
                  'find -L $(catkin_find --without-underlays --libexec --share pointing_gesture) '
                  '"$pkg" -name %s -type f -perm /111 ! -regex ".*$pkg/build/.*" | uniq' % node)
        found = subprocess.run(["bash", "-c", search], env=master, capture_output=True,
                               text=True)
        paths = sorted(set(found.stdout.split()))
        assert found.stderr == "", found.stderr
        assert len(paths) == 2, paths
        assert sum("/devel/lib/pointing_gesture/" in p for p in paths) == 1, paths


def node_args(node):
    args = ["rosrun", "pointing_gesture", node]
    if node == "frame_player_node":
        if not os.path.isdir(TESTDATA):
            pytest.skip("../shared/testdata is absent")
        args.append("_folder:=%s" % TESTDATA)
    return args


@pytest.fixture
def params_cleared(master):
    """The node's private parameters are gone after the test (they outlive it)."""
    import rosgraph
    yield
    params = rosgraph.Master("/test_rosrun", master_uri=master["ROS_MASTER_URI"])
    for node in NODES:
        if params.hasParam("/" + node):
            params.deleteParam("/" + node)


@pytest.mark.parametrize("node", NODES)
def test_rosrun_starts_the_node_without_a_terminal(master, params_cleared, node):
    if node in YAML:  # as the launch files load it
        subprocess.run(["rosparam", "load", os.path.join(REPO, "config", YAML[node]),
                        "/" + node], env=master, check=True)
    args = node_args(node) + ["_no_such_parameter:=1"]
    proc = subprocess.Popen(args, env=master, stdin=subprocess.DEVNULL,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        deadline = time.monotonic() + 60  # the detector loads its models first
        while not registered(master, "/" + node):
            assert proc.poll() is None, "%s exited: %s" % (node, proc.stdout.read())
            assert time.monotonic() < deadline, "%s never registered" % node
            time.sleep(0.2)
        time.sleep(1.0)
    finally:
        proc.terminate()
        try:
            out, _ = proc.communicate(timeout=20)
        except subprocess.TimeoutExpired:
            proc.kill()
            out, _ = proc.communicate()
    assert "non-unique" not in out and "#?" not in out, out
    # Every parameter of its YAML is used; the misspelt one is reported.
    unused = [line for line in out.splitlines() if "is not used by this node" in line]
    assert len(unused) == 1 and "~no_such_parameter" in unused[0], unused


@pytest.mark.parametrize("node", NODES)
def test_a_bad_value_stops_the_node_with_the_same_wording(master, params_cleared, node):
    name, value, words = BAD[node]
    done = subprocess.run(node_args(node) + ["_%s:=%s" % (name, value)], env=master,
                          stdin=subprocess.DEVNULL, capture_output=True, text=True,
                          timeout=60)
    assert done.returncode != 0
    assert "%s: bad parameter ~%s: %s" % (node, name, words) in done.stdout + done.stderr, \
        done.stdout + done.stderr
