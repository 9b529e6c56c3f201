"""Real RealSense D435 frames (../shared/testdata/d435_pointing) with hand-drawn boxes
(test/fixtures/d435_boxes.yaml). No metric truth: the labels give the pointing side
and whether the person points at all."""
import json
import os

import numpy as np
import pytest

from conftest import REPO, TESTDATA
from pointing_gesture.datasets import d435_camera, load_d435_pointing
from pointing_gesture.geometry import level_camera_to_ground
from pointing_gesture.gesture import GestureEstimator, PointingOptions
from pointing_gesture.keypoints import KeypointOptions

DATA = os.path.join(TESTDATA, "d435_pointing")
BOXES = os.path.join(REPO, "test", "fixtures", "d435_boxes.yaml")
pytestmark = pytest.mark.skipif(not os.path.isdir(DATA), reason="../shared/testdata is absent")

METHODS = [("cobb", "mean"), ("cobb", "median"), ("cobb", "closest"),
           ("dbscan", "mean"), ("dbscan", "median")]
SIDE_SIGN = {"image_left": ("x", -1), "image_right": ("x", 1), "toward_camera": ("z", -1)}


@pytest.fixture(scope="module")
def frames():
    return load_d435_pointing(DATA, BOXES)


@pytest.fixture(scope="module")
def camera():
    return d435_camera(DATA)


def gestures(frames, camera, method, statistic, selection="topmost"):
    estimator = GestureEstimator(PointingOptions(
        keypoints=KeypointOptions(outlier_rejection=method, depth_statistic=statistic),
        hand_selection=selection))
    to_ground = level_camera_to_ground(1.0)  # the sofa scene's camera is about level
    out = {}
    for f in frames:
        result = estimator.estimate(f.depth, camera, f.detections, to_ground)
        assert len(result.gestures) == 1, (f.name, result.problems)
        out[f.name] = (f.label, result.gestures[0])
    return out


def test_fixture_covers_every_pointing_rest_and_chest_frame(frames):
    labels = json.load(open(os.path.join(DATA, "labels.json")))["frames"]
    wanted = {n for n, label in labels.items()
              if label["state"] in ("pointing", "rest", "hands_at_chest")}
    assert {f.name for f in frames} == wanted
    assert len(wanted) == 32


def test_intrinsics_are_read_column_major(camera):
    assert camera.fx == pytest.approx(617.25) and camera.cx == pytest.approx(317.392, abs=1e-3)
    assert camera.cy == pytest.approx(245.980, abs=1e-3)


@pytest.mark.parametrize("method,statistic", METHODS)
def test_ray_side_matches_label_on_every_pointing_frame(frames, camera, method, statistic):
    for name, (label, g) in gestures(frames, camera, method, statistic).items():
        if label["state"] != "pointing":
            continue
        axis, sign = SIDE_SIGN[label["side"]]
        component = g.direction[0] if axis == "x" else g.direction[2]
        assert np.sign(component) == sign, (name, label, g.direction)
        assert np.all(np.isfinite(g.direction)) and np.isclose(np.linalg.norm(g.direction), 1)


@pytest.mark.parametrize("method,statistic", METHODS)
def test_not_pointing_on_every_rest_and_chest_frame(frames, camera, method, statistic):
    for name, (label, g) in gestures(frames, camera, method, statistic).items():
        if label["state"] in ("rest", "hands_at_chest"):
            assert not g.is_pointing, (name, label["state"], g.arm)


def test_pointing_recognised_on_most_pointing_frames(frames, camera):
    """Measured with the default thresholds: CoBB/mean 10 of 14 pointing frames,
    CoBB/median 12 of 14, DBSCAN 10 of 14, with no rest or chest frame called pointing.
    00028 and 00030 point low at the cup with the arm barely off the knee; 00040 and
    00044 point toward the camera, where the fist's depth bleeds into the arm and the
    measured extension falls to 0.43-0.45 m."""
    for statistic, floor in (("mean", 10), ("median", 12)):
        results = gestures(frames, camera, "cobb", statistic)
        pointing = [g.is_pointing for label, g in results.values()
                    if label["state"] == "pointing"]
        assert len(pointing) == 14
        assert sum(pointing) >= floor, statistic
