"""run_demo: starts demo.launch on a private ROS master, tells in plain words what
happens, and exits 0 when the robot arrives within tolerance of the pointed target
(roslaunch itself always exits 0, so this wrapper reads the outcome)."""
from __future__ import annotations

import argparse
import math
import os
import signal
import socket
import subprocess
import sys
import threading
import time

from ...sim.scenario import Scenario
from .messages import default_scenario

LAUNCH = ("pointing_gesture", "demo.launch")


def pointed_target(scenario: Scenario):
    """The first floor target anybody points at in the scenario."""
    for actor in scenario.actors:
        for phase in actor.timeline:
            if phase.state == "point":
                return phase.target
    raise ValueError("nobody points in this scenario")


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Narrator:
    """Watches the demo's topics and says what happens, once per event."""

    def __init__(self, target, tolerance):
        import rospy
        import tf2_ros
        from move_base_msgs.msg import MoveBaseActionGoal, MoveBaseActionResult

        from pointing_gesture.msg import PointingGesture

        self.rospy = rospy
        self.target = target
        self.tolerance = tolerance
        self.said = set()
        self.seen = {key: threading.Event() for key in ("resting", "pointing", "goal", "arrived")}
        self.done = threading.Event()
        self.outcome = None
        self.tf_buffer = tf2_ros.Buffer()
        self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)
        self.subs = [
            rospy.Subscriber("/pointing", PointingGesture, self.on_gesture, queue_size=5),
            rospy.Subscriber("/move_base/goal", MoveBaseActionGoal, self.on_goal),
            rospy.Subscriber("/move_base/result", MoveBaseActionResult, self.on_result),
        ]

    def say(self, key, text):
        if key not in self.said:
            self.said.add(key)
            print("[demo %5.1f s] %s" % (time.monotonic() - START, text), flush=True)
            if key in self.seen:
                self.seen[key].set()

    def on_gesture(self, msg):
        if msg.is_pointing and msg.target_valid:
            self.say("pointing", "Pointing gesture seen: the person points at (%.2f, %.2f) m "
                     "on the floor (%s frame, the robot's)."
                     % (msg.target.point.x, msg.target.point.y, msg.target.header.frame_id))
        elif not msg.is_pointing and "pointing" not in self.said:
            self.say("resting", "A person is in view, arm resting: not pointing, nothing sent.")

    def on_goal(self, msg):
        p = msg.goal.target_pose.pose.position
        if self.target is None:  # real frames: no true target, the goal stands for it
            self.target = (p.x, p.y)
        self.say("goal", "The gesture was held steady (30 steady targets): goal sent "
                 "to move_base at (%.2f, %.2f) in %s." % (p.x, p.y,
                                                          msg.goal.target_pose.header.frame_id))

    def on_result(self, msg):
        from actionlib_msgs.msg import GoalStatus

        if msg.status.status != GoalStatus.SUCCEEDED:
            self.say("failed", "move_base ended the goal without arriving (status %d: %s)."
                     % (msg.status.status, msg.status.text))
            self.outcome = False
            self.done.set()
            return
        try:
            t = self.tf_buffer.lookup_transform("map", "base_footprint", self.rospy.Time(0),
                                                self.rospy.Duration(1.0)).transform.translation
        except Exception as why:  # noqa: BLE001 - report, do not crash the narrator
            self.say("failed", "Robot arrived, but its pose is unknown: %s" % why)
            self.outcome = False
            self.done.set()
            return
        error = math.hypot(t.x - self.target[0], t.y - self.target[1])
        self.say("arrived", "Robot arrived at (%.2f, %.2f): %.2f m from the floor target the "
                 "person pointed at (%.2f, %.2f)." % (t.x, t.y, error, *self.target))
        self.outcome = error <= self.tolerance
        if not self.outcome:
            self.say("far", "That is more than the %.2f m allowed." % self.tolerance)
        self.done.set()


START = time.monotonic()


class DemoRun:
    """demo.launch on a private ROS master, with a narrator attached; a context
    manager that shuts everything down on exit."""

    def __init__(self, launch_args=(), tolerance: float = 0.3, log_path: str = None,
                 extra_env: dict = None):
        self.launch_args = list(launch_args)
        self.tolerance = tolerance
        self.log_path = log_path or os.path.expanduser("~/.ros/pointing_gesture_demo.log")
        self.extra_env = extra_env or {}
        self.launch = None
        self.narrator = None

    def __enter__(self) -> "DemoRun":
        scenario_path = default_scenario()
        real = False
        for a in self.launch_args:
            if a.startswith("scenario:="):
                scenario_path = a.split(":=", 1)[1]
            real = real or a == "source:=real"
        # Recorded frames have no true target: the robot is judged against its goal.
        target = None if real else pointed_target(Scenario.from_file(scenario_path))
        port = free_port()
        os.environ["ROS_MASTER_URI"] = "http://127.0.0.1:%d" % port
        env = dict(os.environ, **self.extra_env)
        os.makedirs(os.path.dirname(self.log_path), exist_ok=True)
        self.log = open(self.log_path, "w")
        self.launch = subprocess.Popen(["roslaunch", "-p", str(port), *LAUNCH, *self.launch_args],
                                       env=env, stdout=self.log, stderr=subprocess.STDOUT)
        try:
            import rosgraph
            import rospy

            deadline = time.monotonic() + 30.0
            while not rosgraph.is_master_online():
                if time.monotonic() > deadline or self.launch.poll() is not None:
                    raise RuntimeError("the ROS master did not start; see %s" % self.log_path)
                time.sleep(0.2)
            rospy.init_node("demo_narrator", disable_signals=True)
            self.narrator = Narrator(target, self.tolerance)
        except BaseException:
            self.__exit__()  # roslaunch is running: stop it before giving up
            raise
        return self

    def __exit__(self, *exc) -> None:
        if self.launch is not None and self.launch.poll() is None:
            self.launch.send_signal(signal.SIGINT)
            try:
                self.launch.wait(20)
            except subprocess.TimeoutExpired:
                self.launch.kill()
        self.log.close()


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--timeout", type=float, default=90.0, help="seconds before giving up")
    parser.add_argument("--tolerance", type=float, default=0.3,
                        help="metres allowed between the robot and the true target")
    parser.add_argument("--log", default=os.path.expanduser("~/.ros/pointing_gesture_demo.log"))
    parser.add_argument("launch_args", nargs="*", help="demo.launch arguments, name:=value")
    args = parser.parse_args(argv)
    camera = ("recorded D435 frames through the real detector"
              if "source:=real" in args.launch_args else "simulated camera")
    print("Starting the demo (%s, pointing and behaviour nodes, simulated robot); node "
          "output goes to %s" % (camera, args.log), flush=True)
    try:
        with DemoRun(args.launch_args, args.tolerance, args.log) as demo:
            if not demo.narrator.done.wait(args.timeout):
                print("[demo] No arrival within %.0f s: the demo failed; see %s"
                      % (args.timeout, args.log))
                return 1
            ok = bool(demo.narrator.outcome)
            print("[demo] %s" % ("Success." if ok else "Failed."), flush=True)
            return 0 if ok else 1
    except RuntimeError as why:
        print("[demo] %s" % why)
        return 1


if __name__ == "__main__":
    sys.exit(main())
