"""A private ROS master with one roslaunch on it, for the benches that run the nodes."""
from __future__ import annotations

import contextlib
import os
import signal
import subprocess
import time
from typing import Iterator, Sequence


class LaunchFailed(RuntimeError):
    pass


@contextlib.contextmanager
def launched(launch_args: Sequence[str], log_name: str) -> Iterator[str]:
    """`roslaunch -p PORT *launch_args` on a free port (ROS_MASTER_URI set to it), its
    output in ROS's log folder as `log_name`; yields the log's path once the master is
    up (LaunchFailed if it is not within 30 s) and stops the launch afterwards."""
    from pointing_gesture.ros.sim.demo import free_port

    port = free_port()
    os.environ["ROS_MASTER_URI"] = "http://127.0.0.1:%d" % port
    # ROS's log folder, which a machine that never ran ROS does not have yet.
    log_dir = os.environ.get("ROS_LOG_DIR") or os.path.join(
        os.environ.get("ROS_HOME") or os.path.expanduser("~/.ros"), "log")
    os.makedirs(log_dir, exist_ok=True)
    log = open(os.path.join(log_dir, log_name), "w")
    launch = subprocess.Popen(["roslaunch", "-p", str(port)] + list(launch_args),
                              stdout=log, stderr=subprocess.STDOUT)
    try:
        import rosgraph

        deadline = time.monotonic() + 30
        while not rosgraph.is_master_online():
            if launch.poll() is not None or time.monotonic() > deadline:
                raise LaunchFailed("the ROS master did not start (is the workspace "
                                   "sourced? see %s)" % log.name)
            time.sleep(0.2)
        yield log.name
    finally:
        launch.send_signal(signal.SIGINT)
        try:
            launch.wait(20)
        except subprocess.TimeoutExpired:
            launch.kill()
        log.close()
