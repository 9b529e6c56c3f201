"""rviz_screenshot: the picture a user sees before installing. Starts a virtual
screen (Xvfb, software GL) and the demo with rviz on it (rviz/pointing.rviz), waits
until the goal is sent, and saves a PNG of the screen: the camera image, the blue and
red ROI clusters, the arm, ray and target markers, and the goal."""
from __future__ import annotations

import argparse
import os
import subprocess
import sys
import time

from .sim.demo import DemoRun


def package_path() -> str:
    import rospkg

    return rospkg.RosPack().get_path("pointing_gesture")


def free_display() -> int:
    for n in range(90, 200):
        if not (os.path.exists("/tmp/.X11-unix/X%d" % n)
                or os.path.exists("/tmp/.X%d-lock" % n)):
            return n
    raise RuntimeError("no free X display number")


def displayed_topics(config_path: str) -> list:
    """The topics an rviz config's displays show (every "... Topic" value)."""
    import yaml

    def walk(node):
        if isinstance(node, dict):
            for key, value in node.items():
                if str(key).endswith("Topic") and isinstance(value, str):
                    yield value
                else:
                    yield from walk(value)
        elif isinstance(node, list):
            for item in node:
                yield from walk(item)

    with open(config_path) as f:
        return sorted(set(walk(yaml.safe_load(f))))


def rviz_subscribed(topics, node: str = "/rviz") -> bool:
    """rviz has loaded its displays: it subscribes to each of `topics`."""
    import rosgraph

    _, subscribers, _ = rosgraph.Master("/rviz_screenshot").getSystemState()
    taken = {topic for topic, nodes in subscribers if node in nodes}
    return all(t in taken for t in topics)


def grab(display: str, path: str) -> None:
    """The whole virtual screen to a PNG (xwd, then ImageMagick's convert)."""
    xwd = subprocess.run(["xwd", "-root", "-silent", "-display", display],
                         check=True, capture_output=True).stdout
    subprocess.run(["/usr/bin/convert", "xwd:-", "png:" + path], input=xwd, check=True)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("output", help="PNG file to write")
    parser.add_argument("--delay", type=float, default=1.5,
                        help="seconds after the goal is sent before the picture")
    parser.add_argument("--timeout", type=float, default=120.0)
    args = parser.parse_args(argv)
    display = ":%d" % free_display()
    xvfb = subprocess.Popen(["Xvfb", display, "-screen", "0", "1280x800x24", "-nolisten", "tcp"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        time.sleep(1.0)
        if xvfb.poll() is not None:
            print("Xvfb did not start", file=sys.stderr)
            return 1
        env = {"DISPLAY": display, "LIBGL_ALWAYS_SOFTWARE": "1", "QT_X11_NO_MITSHM": "1"}
        # The person holds the gesture and the robot waits, so the picture shows the
        # clusters, the ray and the target together with the goal.
        # Half speed: rviz on software GL must not starve the pipeline of CPU.
        launch_args = ["rviz:=true", "robot_delay:=4.0", "real_time_factor:=0.5",
                       "scenario:=" + os.path.join(package_path(), "config", "scenarios",
                                                   "point_and_hold.yaml")]
        with DemoRun(launch_args, extra_env=env) as demo:
            deadline = time.monotonic() + args.timeout
            if not demo.narrator.seen["goal"].wait(args.timeout):
                print("no goal was sent within %.0f s" % args.timeout, file=sys.stderr)
                return 1
            # On software GL under load rviz can come up after the goal (a picture of
            # an empty view otherwise); the goal marker is latched, the rest streams.
            topics = displayed_topics(os.path.join(package_path(), "rviz", "pointing.rviz"))
            while not rviz_subscribed(topics):
                if time.monotonic() > deadline:
                    print("rviz did not subscribe to %s within %.0f s"
                          % (", ".join(topics), args.timeout), file=sys.stderr)
                    return 1
                time.sleep(0.5)
            time.sleep(args.delay)
            grab(display, args.output)
        print("saved %s" % args.output)
        return 0
    finally:
        xvfb.terminate()
        xvfb.wait(10)


if __name__ == "__main__":
    sys.exit(main())
