"""Body landmarks to BodyLandmarksArray and back, and what a malformed one gives."""
import math

import numpy as np
import pytest

pytest.importorskip("rospy")
msg_module = pytest.importorskip("pointing_gesture.msg")
from std_msgs.msg import Header  # noqa: E402

from pointing_gesture.detection.landmarks import BodyLandmarks  # noqa: E402
from pointing_gesture.ros.conversions import bodies_from_msg, bodies_to_msg  # noqa: E402


def body(offset=0.0):
    points = np.column_stack((np.arange(33.0) + offset, np.arange(33.0) * 2))
    return BodyLandmarks(points, np.zeros(33), np.linspace(0, 1, 33), np.ones(33), 0.9)


def test_round_trip_keeps_points_visibility_and_header():
    header = Header(frame_id="camera_color_optical_frame")
    msg = bodies_to_msg([body(), body(100.0)], header)
    assert msg.header.frame_id == "camera_color_optical_frame"
    assert len(msg.bodies) == 2 and len(msg.bodies[0].x) == msg_module.BodyLandmarks.COUNT
    bodies, problems = bodies_from_msg(msg)
    assert problems == [] and len(bodies) == 2
    assert bodies[1].points == pytest.approx(body(100.0).points)
    assert bodies[0].visibility == pytest.approx(np.linspace(0, 1, 33), abs=1e-6)
    assert bodies[0].score == pytest.approx(0.9)
    assert msg.bodies[0].x[msg_module.BodyLandmarks.LEFT_WRIST] == pytest.approx(15.0)


def test_malformed_bodies_are_dropped_with_a_reason():
    msg = bodies_to_msg([body(), body(), body()], Header())
    msg.bodies[0].x = msg.bodies[0].x[:10]
    msg.bodies[1].y[3] = math.nan
    bodies, problems = bodies_from_msg(msg)
    assert len(bodies) == 1
    assert "landmarks, expected 33" in problems[0] and "NaN" in problems[1]
