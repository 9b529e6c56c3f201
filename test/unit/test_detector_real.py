"""The shipped-model detector on real D435 frames against hand-drawn boxes, at the
real size and shrunk to stand for 3.2, 4.3 and 5.4 m. Each frame is fed as a 0.5 s
stream (15 frames) through the tracker, as a person holding a pose. The floors are
what the detector reaches (bench/bench_detector.py reports against the targets)."""
import os

import pytest

from conftest import REPO, TESTDATA

pytest.importorskip("onnxruntime")
pytest.importorskip("filterpy")
from pointing_gesture.detection.body import BodyOptions, BodyTracker  # noqa: E402
from pointing_gesture.detection.evaluation import evaluate  # noqa: E402
from pointing_gesture.detection.mediapipe import MediapipeDetector, MediapipeOptions  # noqa: E402

MODELS = os.path.join(REPO, ".models")
BOXES = os.path.join(REPO, "test", "fixtures", "d435_boxes.yaml")
pytestmark = [
    pytest.mark.skipif(not os.path.isdir(os.path.join(TESTDATA, "d435_pointing")),
                       reason="../shared/testdata is absent"),
    pytest.mark.skipif(not os.path.isfile(os.path.join(MODELS, "manifest.json")),
                       reason="no converted models: run `make models`"),
]

# The detector as detector_node runs it by default: with the body stage at its rate.
# factor: (face recall, pointing-fist recall, two faces seen, false hands per frame),
# each frame a 0.5 s stream. Measured: fists 93-100 %, false hands 0-0.09.
FLOORS = {1.0: (0.96, 0.92, 0.94, 0.1),
          1.5: (0.96, 0.92, 0.94, 0.1),
          2.0: (0.96, 0.92, 0.94, 0.1),
          2.5: (0.93, 0.92, 0.70, 0.15)}


@pytest.fixture(scope="module")
def detector():
    return MediapipeDetector(MediapipeOptions(models_dir=MODELS))


@pytest.fixture(scope="module")
def body():
    return BodyTracker(BodyOptions(), MODELS)


_RESULTS = {}


def result_at(detector, body, factor):
    """evaluate() at `factor`, once for the tests below (a 0.5 s stream a frame)."""
    if factor not in _RESULTS:
        _RESULTS[factor] = evaluate(lambda: detector, TESTDATA, BOXES, factor, frames=15,
                                    body=body)
    return _RESULTS[factor]


@pytest.mark.parametrize("factor", sorted(FLOORS))
def test_recall_at_simulated_distance(detector, body, factor):
    row = result_at(detector, body, factor).row()
    face, fist, two, false_hands = FLOORS[factor]
    assert row["face_recall"] >= face, row
    assert row["fist_recall"] >= fist, row
    assert row["two_faces"] >= two, row
    assert row["false_hands_per_frame"] <= false_hands, row


@pytest.mark.parametrize("factor", sorted(FLOORS))
def test_a_pointing_hand_is_reported_within_six_frames(detector, body, factor):
    """Issue 9's acquisition target (>= 85 % within 6 frames) from a cold start
    (nobody tracked yet), harder than a hand raised by a tracked person. Measured:
    100 % at every factor with the body stage; the palm model alone 50-57 % to 4.3 m,
    79 % at 5.4 m."""
    row = result_at(detector, body, factor).row()
    assert row["fist_within_6"] >= 0.85, row


@pytest.mark.parametrize("factor", sorted(FLOORS))
def test_a_raised_hand_of_a_tracked_person_is_reported_within_six_frames(
        detector, body, factor):
    """The target as issue 9 words it: the man rests 1 s (tracked), then points at
    once; his pointing fist is reported within 6 frames of the first pointing frame
    (>= 85 %), and a newly arrived face within 10 frames of a cold start (>= 95 %).
    Measured: raised fists 93 / 100 / 100 / 100 % (13 to 14 of 14, on the 4th frame
    mostly), faces within 10 frames 100 % at every factor."""
    result = result_at(detector, body, factor)
    row = result.row()
    assert len(result.raised_after) == result.pointing == 14, result.raised_after
    assert row["raised_within_6"] >= 0.85, result.raised_after
    assert row["face_within_10"] >= 0.95, row


def test_detected_boxes_give_the_labelled_gestures(detector, body):
    """The whole pipeline on real frames as the nodes run it by default: detector and
    body stage (0.5 s stream), then the pointing core with the body's shoulders.
    Measured: the side agrees on all 14 pointing frames, all 14 are is_pointing (10
    without the body stage), and 1 of the 18 rest and chest frames is called pointing
    (00020, a hand on the knee; 00022 before the torso thresholds were tuned again,
    2026-12-15; they were tuned on the other half of the episodes, which neither is
    in)."""
    import json

    import cv2
    import numpy as np

    from pointing_gesture.datasets import d435_camera
    from pointing_gesture.detection.evaluation import play
    from pointing_gesture.geometry import level_camera_to_ground
    from pointing_gesture.gesture import GestureEstimator
    from pointing_gesture.keypoints import DepthImage

    folder = os.path.join(TESTDATA, "d435_pointing")
    labels = json.load(open(os.path.join(folder, "labels.json")))["frames"]
    camera, estimator = d435_camera(folder), GestureEstimator()
    axis_sign = {"image_left": (0, -1), "image_right": (0, 1), "toward_camera": (2, -1)}
    sides = pointing = false_pointing = 0
    for name, label in sorted(labels.items()):
        if label["state"] not in ("pointing", "rest", "hands_at_chest"):
            continue
        image = cv2.imread(os.path.join(folder, "color", name + ".png"))
        dets, bodies = list(play(detector, image, 15, body))[-1]
        depth = cv2.imread(os.path.join(folder, "depth", name + ".png"), cv2.IMREAD_UNCHANGED)
        out = estimator.estimate(DepthImage.from_array(depth, "16UC1"), camera, dets,
                                 level_camera_to_ground(1.0), bodies=bodies)
        assert len(out.gestures) == 1, (name, out.problems)
        g = out.gestures[0]
        if label["state"] == "pointing":
            axis, sign = axis_sign[label["side"]]
            sides += int(np.sign(g.direction[axis]) == sign)
            pointing += int(g.is_pointing)
        else:
            false_pointing += int(g.is_pointing)
    assert sides == 14
    assert pointing >= 13, pointing
    assert false_pointing <= 1, false_pointing


def test_the_face_crop_model_is_loaded_once_or_on_its_own(detector):
    """`face_crop_model` empty: the face model's session serves the crops too; the
    short-range model: a session of its own, at its 128 px input; a name that is no face
    model of the manifest, or a palm model, stops the detector at start."""
    from pointing_gesture.detection.base import ModelError

    assert detector.face_crop is detector.face
    short = MediapipeDetector(MediapipeOptions(models_dir=MODELS,
                                               face_crop_model="face_detection_short_range"))
    assert short.face_crop is not short.face and short.face_crop.spec.input_size == 128
    assert short.face.spec.input_size == 192
    with pytest.raises(ModelError, match="unknown model"):
        MediapipeDetector(MediapipeOptions(models_dir=MODELS, face_crop_model="palm"))
    with pytest.raises(ModelError, match="not a face model"):
        MediapipeDetector(MediapipeOptions(models_dir=MODELS,
                                           face_crop_model="palm_detection_lite"))
