"""The shipped-model detector on real D435 frames against hand-drawn boxes, at the
real size and shrunk to stand for 3.2, 4.3 and 5.4 m. Each frame is fed as a 0.5 s
stream (15 frames) through the tracker, as a person holding a pose. The floors are
what the detector reaches (bench/bench_detector.py reports against the targets)."""
import os

import pytest

from conftest import REPO, TESTDATA

pytest.importorskip("onnxruntime")
pytest.importorskip("filterpy")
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

# factor: (face recall, pointing-fist recall, two faces seen, false hands per frame)
FLOORS = {1.0: (0.96, 0.92, 0.94, 0.25),
          1.5: (0.96, 0.85, 0.94, 0.25),
          2.0: (0.96, 0.85, 0.94, 0.25),
          2.5: (0.93, 0.78, 0.70, 0.35)}


@pytest.fixture(scope="module")
def detector():
    return MediapipeDetector(MediapipeOptions(models_dir=MODELS))


@pytest.mark.parametrize("factor", sorted(FLOORS))
def test_recall_at_simulated_distance(detector, factor):
    def fresh():
        detector.frame = 0
        return detector

    row = evaluate(fresh, TESTDATA, BOXES, factor, frames=15).row()
    face, fist, two, false_hands = FLOORS[factor]
    assert row["face_recall"] >= face, row
    assert row["fist_recall"] >= fist, row
    assert row["two_faces"] >= two, row
    assert row["false_hands_per_frame"] <= false_hands, row
