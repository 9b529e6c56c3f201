"""`catkin_make install` gives a working install space: from a shell that sources
only install/setup.bash, the package, its messages, Python library, nodes, launch and
config files and the detector's models are found there, and `roslaunch
pointing_gesture demo.launch` runs the demo until the robot is sent to the target."""
import os
import shutil
import signal
import subprocess
import time

import pytest

from test_rosrun import free_port

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
PYTHON = os.path.join(REPO, ".venv", "bin", "python3")
pytestmark = pytest.mark.skipif(shutil.which("catkin_make") is None or
                                not os.path.exists(PYTHON), reason="needs catkin and .venv")


# None of this session's ROS environment.
CLEAN_ENV = {"HOME": os.environ["HOME"], "PATH": "/usr/bin:/bin", "LANG": "C.UTF-8",
             "PYTHONUNBUFFERED": "1"}


def clean_shell(script, timeout, **kwargs):
    return subprocess.run(["bash", "-c", script], env=CLEAN_ENV, capture_output=True, text=True,
                          timeout=timeout, **kwargs)


@pytest.fixture(scope="module")
def install_space(tmp_path_factory):
    source_space = os.path.dirname(subprocess.run(
        ["rospack", "find", "pointing_gesture"], capture_output=True, text=True,
        check=True).stdout.strip())
    # Outside the package: roslaunch and rosrun search the package's folder for files
    # and would find the installed copies too.
    root = str(tmp_path_factory.mktemp("install-test"))
    built = clean_shell(
        "cd %s && catkin_make --source %s --build %s/build -DCATKIN_DEVEL_PREFIX=%s/devel "
        "-DCMAKE_INSTALL_PREFIX=%s/install -DPYTHON_EXECUTABLE=%s -DCMAKE_BUILD_TYPE=Release "
        "install" % (root, source_space, root, root, root, PYTHON), timeout=600)
    assert built.returncode == 0, built.stdout[-3000:] + built.stderr[-3000:]
    return os.path.join(root, "install")


def in_install(install, script, timeout=120, **kwargs):
    return clean_shell("source %s/setup.bash && export PATH=%s:$PATH && %s"
                       % (install, os.path.dirname(PYTHON), script), timeout, **kwargs)


def test_the_install_space_holds_everything(install_space):
    done = in_install(install_space, "rospack find pointing_gesture && python3 -c '"
                      "import pointing_gesture.ros.pointing_node, pointing_gesture.msg as m; "
                      "print(pointing_gesture.__file__); print(m.PointingGesture._type)'")
    assert done.returncode == 0, done.stderr
    share, library, message = done.stdout.split()
    assert share == os.path.join(install_space, "share", "pointing_gesture")
    assert library.startswith(os.path.join(install_space, "lib"))
    assert message == "pointing_gesture/PointingGesture"
    for path in ("launch/demo.launch", "launch/robot.launch", "config/pointing.yaml",
                 "config/scenarios/demo.yaml", "rviz/pointing.rviz", "msg/Detection.msg"):
        assert os.path.isfile(os.path.join(share, path)), path
    if os.path.isfile(os.path.join(REPO, ".models", "manifest.json")):
        assert os.path.isfile(os.path.join(share, ".models", "manifest.json"))
        assert not os.path.exists(os.path.join(share, ".models", "wheel"))
    for node in ("pointing_node", "detector_node", "behaviour_node", "sim_camera_node",
                 "sim_robot_node", "frame_player_node"):
        assert os.access(os.path.join(install_space, "lib", "pointing_gesture", node),
                         os.X_OK), node


def test_demo_launch_from_the_install_space_sends_the_robot(install_space, tmp_path):
    log = str(tmp_path / "demo.log")
    port = free_port()
    script = ("export ROS_MASTER_URI=http://localhost:%d ROS_LOG_DIR=%s && "
              "exec roslaunch -p %d pointing_gesture demo.launch > %s 2>&1"
              % (port, tmp_path, port, log))
    launch = subprocess.Popen(["bash", "-c", "source %s/setup.bash && export PATH=%s:$PATH && %s"
                               % (install_space, os.path.dirname(PYTHON), script)], env=CLEAN_ENV,
                              stdin=subprocess.DEVNULL, start_new_session=True)
    text = ""
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and launch.poll() is None:
            with open(log) if os.path.exists(log) else open(os.devnull) as f:
                text = f.read()
            if "goal ended: SUCCEEDED" in text:
                break
            time.sleep(0.5)
    finally:
        os.killpg(launch.pid, signal.SIGINT)
        try:
            launch.wait(30)
        except subprocess.TimeoutExpired:
            os.killpg(launch.pid, signal.SIGKILL)
    assert "behaviour_node: goal sent" in text, text[-3000:]
    assert "goal ended: SUCCEEDED" in text, text[-3000:]
    assert os.path.join(install_space, "share", "pointing_gesture", "launch",
                        "demo.launch") in text
