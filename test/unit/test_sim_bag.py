"""sim_to_bag writes the simulated stream as the pointing node expects it."""
import os

import pytest

rosbag = pytest.importorskip("rosbag")

from conftest import REPO  # noqa: E402
from pointing_gesture.ros.sim.bag import write_bag  # noqa: E402
from pointing_gesture.sim.scenario import Scenario  # noqa: E402


def test_bag_holds_synced_camera_topics_and_the_mount(tmp_path):
    path = str(tmp_path / "sim.bag")
    scenario = Scenario.from_file(os.path.join(REPO, "config", "scenarios", "demo.yaml"))
    assert write_bag(scenario, path, duration=0.2, rate=30.0) == 6
    with rosbag.Bag(path) as bag:
        counts = bag.get_type_and_topic_info().topics
        stamps = {}
        for topic, msg, _ in bag.read_messages():
            if topic != "/tf_static":
                stamps.setdefault(topic, []).append(msg.header.stamp.to_sec())
            else:
                tf = msg.transforms[0]
    assert counts["/camera/rgb/image_rect_color"].message_count == 6
    assert counts["/camera/depth_registered/image_rect"].msg_type == "sensor_msgs/Image"
    assert counts["/detections"].msg_type == "pointing_gesture/DetectionArray"
    assert len({tuple(s) for s in stamps.values()}) == 1  # every topic, the same stamps
    assert (tf.header.frame_id, tf.child_frame_id) == ("base_footprint",
                                                        "camera_color_optical_frame")
    assert tf.transform.translation.z == pytest.approx(1.1)


def test_the_mount_is_latched(tmp_path):
    path = str(tmp_path / "sim.bag")
    scenario = Scenario.from_file(os.path.join(REPO, "config", "scenarios", "demo.yaml"))
    write_bag(scenario, path, duration=0.1)
    with rosbag.Bag(path) as bag:
        headers = [c.header for c in bag._get_connections(topics=["/tf_static"])]
    assert headers and all(h.get("latching") in ("1", b"1") for h in headers)
