import math

import numpy as np
import pytest

from pointing_gesture.geometry import (RigidTransform, intersect_ground,
                                       level_camera_to_ground)


def test_ground_intersection_hand_computed():
    # Face 1.5 m up; hand 0.3 m ahead and 0.3 m lower: a 45 degree ray.
    hit = intersect_ground([0.0, 0.0, 1.5], [0.3, 0.0, 1.2], max_range=10.0)
    assert hit.valid
    assert np.allclose(hit.point, [1.5, 0.0, 0.0])
    # Face (1, 2, 1.6), hand (1.2, 1.9, 1.4): t = 8 face-to-hand lengths.
    hit = intersect_ground([1.0, 2.0, 1.6], [1.2, 1.9, 1.4], max_range=10.0)
    assert np.allclose(hit.point, [2.6, 1.2, 0.0])


@pytest.mark.parametrize("face,hand,reason", [
    ([0, 0, 1.5], [0.5, 0, 1.5], "horizon"),       # level ray never meets the floor
    ([0, 0, 1.5], [0.5, 0, 1.7], "horizon"),       # pointing up
    ([0, 0, 1.5], [0.05, 0, 1.495], "max_range"),   # nearly level: far away
    ([0, 0, 0.3], [0.1, 0, -0.2], "behind"),       # hand under the floor
    ([0, 0, 1.0], [0, 0, 1.0], "coincide"),
])
def test_ground_intersection_invalid(face, hand, reason):
    hit = intersect_ground(face, hand, max_range=10.0)
    assert not hit.valid
    assert reason in hit.reason


def test_level_camera_axes():
    t = level_camera_to_ground(1.2)
    # Optical z (ahead) is ground x; optical x (right) is ground -y; optical y (down) -z.
    assert np.allclose(t.apply([0.0, 0.0, 2.0]), [2.0, 0.0, 1.2])
    assert np.allclose(t.apply([1.0, 0.0, 0.0]), [0.0, -1.0, 1.2])
    assert np.allclose(t.apply([0.0, 1.0, 0.0]), [0.0, 0.0, 0.2])


def test_pitched_camera_looks_down():
    t = level_camera_to_ground(1.0, math.radians(30))
    ahead = t.apply_vector([0.0, 0.0, 1.0])
    assert np.allclose(ahead, [math.cos(math.radians(30)), 0.0, -0.5])


def test_quaternion_round_trip_and_inverse():
    rng = np.random.default_rng(3)
    for _ in range(20):
        q = rng.normal(size=4)
        q /= np.linalg.norm(q)
        t = RigidTransform.from_quaternion(rng.normal(size=3), q)
        q2 = t.quaternion_xyzw()
        assert np.isclose(abs(np.dot(q, q2)), 1.0)
        p = rng.normal(size=3)
        assert np.allclose(t.inverse().apply(t.apply(p)), p)
        assert np.allclose(t.compose(t.inverse()).apply(p), p)
    with pytest.raises(ValueError):
        RigidTransform.from_quaternion([0, 0, 0], [0, 0, 0, 0])


def test_a_frame_on_a_stream_canvas_shows_the_same_scene_from_the_same_place():
    pytest.importorskip("cv2")
    from pointing_gesture.camera import PinholeCamera
    from pointing_gesture.datasets import StreamCanvas

    recorded = PinholeCamera(615.0, 615.0, 320.0, 240.0, 640, 480)
    canvas = StreamCanvas.of(recorded, "1280x720")
    cam = canvas.camera
    assert (cam.width, cam.height) == (1280, 720)
    assert cam.fx == pytest.approx(910.0) and cam.fy == pytest.approx(910.0)
    # A point in the scene lands where the canvas's camera projects it.
    point = np.array([[0.4, -0.2, 2.5]])
    u, v = recorded.project(point)[0]
    uc, vc = cam.project(point)[0]
    assert uc == pytest.approx((u + 0.5) * canvas.scale - 0.5 + canvas.x0)
    assert vc == pytest.approx((v + 0.5) * canvas.scale - 0.5 + canvas.y0)
    depth = np.full((480, 640), 2500, np.uint16)
    depth[:, 320:] = 3000
    placed = canvas.place(depth, depth=True)
    assert placed.shape == (720, 1280) and placed.dtype == np.uint16
    assert set(np.unique(placed)) == {0, 2500, 3000}        # nearest: never blended
    assert placed[0, 0] == 0 and placed[360, 640 - 40] == 2500 and placed[360, 680] == 3000
    colour = canvas.place(np.full((480, 640, 3), 200, np.uint8))
    assert colour.shape == (720, 1280, 3) and colour[0, 0].tolist() == [0, 0, 0]
    with pytest.raises(ValueError):
        StreamCanvas.of(recorded, "1920x1080")
    with pytest.raises(ValueError):      # a wide recording does not fit a smaller stream
        StreamCanvas.of(PinholeCamera(455.0, 455.0, 640.0, 360.0, 1280, 720), "640x360")
