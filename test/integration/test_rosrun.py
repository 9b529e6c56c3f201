"""`rosrun pointing_gesture <node>` finds exactly one executable of each name and
starts the node, with no terminal (stdin closed), as a user's script would."""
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


@pytest.mark.parametrize("node", NODES)
def test_rosrun_starts_the_node_without_a_terminal(master, node):
    args = ["rosrun", "pointing_gesture", node]
    if node == "frame_player_node":
        if not os.path.isdir(TESTDATA):
            pytest.skip("../shared/testdata is absent")
        args.append("_folder:=%s" % TESTDATA)
    proc = subprocess.Popen(args, env=master, stdin=subprocess.DEVNULL,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        deadline = time.monotonic() + 60  # the detector loads its models first
        while not registered(master, "/" + node):
            assert proc.poll() is None, "%s exited: %s" % (node, proc.stdout.read())
            assert time.monotonic() < deadline, "%s never registered" % node
            time.sleep(0.2)
    finally:
        proc.terminate()
        try:
            out, _ = proc.communicate(timeout=20)
        except subprocess.TimeoutExpired:
            proc.kill()
            out, _ = proc.communicate()
    assert "non-unique" not in out and "#?" not in out, out
