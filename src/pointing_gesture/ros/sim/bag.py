"""sim_to_bag: writes a scenario's simulated camera stream to a rosbag (no ROS master
needed), for launch/replay.launch or for testing other consumers."""
from __future__ import annotations

import argparse

import rosbag
import rospy
from cv_bridge import CvBridge
from tf2_msgs.msg import TFMessage

from ...sim.scenario import Scenario, SimulatedCamera
from ..conversions import transform_msg
from .messages import TOPICS, default_scenario, frame_messages


def write_bag(scenario: Scenario, path: str, duration: float, rate: float = 30.0,
              namespace: str = "camera", base_frame: str = "base_footprint",
              camera_frame: str = "camera_color_optical_frame", seed: int = 0,
              start: float = 1.0) -> int:
    """Writes `duration` seconds of frames; returns the number of frames."""
    sim = SimulatedCamera(scenario, seed)
    bridge = CvBridge()
    frames = int(round(duration * rate))
    with rosbag.Bag(path, "w") as bag:
        t0 = rospy.Time.from_sec(start)
        mount = TFMessage([transform_msg(scenario.mount.optical_to_base, base_frame,
                                         camera_frame, t0)])
        # Latched, as tf2's static broadcaster publishes it, so that `rosbag play` gives
        # it to listeners that subscribe after the bag's first second.
        header = {"topic": "/tf_static", "type": mount._type, "md5sum": mount._md5sum,
                  "message_definition": mount._full_text, "latching": "1"}
        bag.write("/tf_static", mount, t0, connection_header=header)
        for i in range(frames):
            stamp = rospy.Time.from_sec(start + i / rate)
            msgs = frame_messages(sim.frame(i / rate), sim.camera, stamp, camera_frame, bridge)
            for key, msg in msgs.items():
                topic = "/" + TOPICS[key] if key == "detections" else \
                    "/%s/%s" % (namespace, TOPICS[key])
                bag.write(topic, msg, stamp)
    return frames


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("output", help="bag file to write")
    parser.add_argument("--scenario", default=None, help="default: config/scenarios/demo.yaml")
    parser.add_argument("--duration", type=float, default=8.0, help="seconds")
    parser.add_argument("--rate", type=float, default=30.0, help="frames per second")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    scenario = args.scenario or default_scenario()
    n = write_bag(Scenario.from_file(scenario), args.output, args.duration, args.rate,
                  seed=args.seed)
    print("wrote %d frames of %s to %s" % (n, scenario, args.output))
    return 0
