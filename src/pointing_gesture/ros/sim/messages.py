"""Messages of the simulated camera: what a RealSense driver and the detector node
would publish for one simulated frame, for the live node, the bag writer and the demo."""
from __future__ import annotations

import os

from cv_bridge import CvBridge

from ...sim.scenario import SimFrame
from ..conversions import camera_info_msg, detections_to_msg


def default_scenario() -> str:
    import rospkg

    return os.path.join(rospkg.RosPack().get_path("pointing_gesture"), "config", "scenarios",
                        "demo.yaml")


TOPICS = {"rgb": "rgb/image_rect_color", "info": "rgb/camera_info",
          "depth": "depth_registered/image_rect", "detections": "detections"}


def frame_messages(frame: SimFrame, camera, stamp, camera_frame: str, bridge: CvBridge) -> dict:
    """The four input messages of the pointing node for one simulated frame."""
    rgb = bridge.cv2_to_imgmsg(frame.rgb, "bgr8")
    depth = bridge.cv2_to_imgmsg(frame.depth_mm, "16UC1")
    for msg in (rgb, depth):
        msg.header.stamp, msg.header.frame_id = stamp, camera_frame
    return {"rgb": rgb, "info": camera_info_msg(camera, rgb.header), "depth": depth,
            "detections": detections_to_msg(frame.detections, rgb.header)}
