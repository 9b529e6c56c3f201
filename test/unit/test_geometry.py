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
