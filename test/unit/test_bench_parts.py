"""bench/bench_detector_parts.py: the part timer counts only inside a frame, and the
table's runs a frame, times and shares come from those counts."""
import os
import sys

import numpy as np
import pytest

from conftest import REPO

sys.path.insert(0, os.path.join(REPO, "bench"))
pytest.importorskip("onnxruntime")
pytest.importorskip("filterpy")
from bench_detector_parts import FRAME, PartTimer, parts_table  # noqa: E402
from pointing_gesture.detection.evaluation import PEOPLE_DISTANCES  # noqa: E402


class _Model:
    def __init__(self):
        self.runs = 0

    def run(self, x):
        self.runs += 1
        return x * 2


def test_the_part_timer_counts_calls_inside_frames_only_and_keeps_results():
    model = _Model()
    timer = PartTimer()
    timer.wrap(model, "run", "model")
    assert model.run(1) == 2                        # outside a frame: not counted
    assert timer.frame(lambda: model.run(2) + model.run(3)) == 10
    assert timer.frame(model.run, 4) == 8
    timer.frame(lambda: None)
    assert model.runs == 4 and len(timer.frames) == 3
    assert len(timer.frames[0]["model"]) == 2 and len(timer.frames[1]["model"]) == 1
    assert "model" not in timer.frames[2]
    assert all(len(f[FRAME]) == 1 and f[FRAME][0] >= 0 for f in timer.frames)
    with pytest.raises(ZeroDivisionError):          # a failing frame is still timed
        timer.frame(lambda: 1 / 0)
    assert len(timer.frames) == 4 and not timer.inside


def test_the_parts_table_gives_runs_a_frame_times_shares_and_the_slowest_frames():
    # Ten frames of 10 ms, each with one 2 ms face run; the slowest (30 ms) with a palm run.
    frames = [{FRAME: [0.010], "face": [0.002]} for _ in range(9)]
    frames.append({FRAME: [0.030], "face": [0.002], "palm": [0.015]})
    rows = parts_table(frames)
    assert rows[0].startswith("| part | runs a frame") and "slowest 10 %" in rows[0]
    face, palm = rows[2:]
    # face: 1 run a frame, 2 ms a run and a frame, 2 / 12 ms of the mean frame.
    assert face == "| face | 1.00 | 2.00 | 2.00 | 17 % | 1.00 |"
    # palm: in one frame of ten, 15 ms, 1.5 ms a frame; every run in the slowest frame.
    assert palm == "| palm | 0.10 | 15.00 | 1.50 | 12 % | 1.00 |"


def test_the_arrival_frames_put_black_frames_before_each_arrival_stream(monkeypatch):
    import bench_detector_parts

    before, after = np.zeros((4, 6, 3), np.uint8), np.full((4, 6, 3), 9, np.uint8)
    cells = []

    def fake_streams(people, canvas, distance):
        cells.append((canvas, distance))
        for _ in range(2):
            yield [before] * 3 + [after] * 2, {"faces": [], "hands": []}

    monkeypatch.setattr(bench_detector_parts, "load_people", lambda folder, split: {})
    monkeypatch.setattr(bench_detector_parts, "arrival_streams", fake_streams)
    frames = list(bench_detector_parts.arrival_frames("people", "tuning"))
    per_stream = bench_detector_parts.BLACK + 5
    assert len(frames) == 2 * per_stream * len(cells)
    assert len(cells) == len(bench_detector_parts.CANVASES) * len(PEOPLE_DISTANCES)
    first = frames[:per_stream]
    assert all(f.shape == before.shape and not f.any() for f in first[:-2])
    assert all(f is after for f in first[-2:])
    # One canvas asked for: its cells only.
    cells.clear()
    frames = list(bench_detector_parts.arrival_frames("people", "tuning", ["640x360"]))
    assert cells == [("640x360", d) for d in PEOPLE_DISTANCES]
    assert len(frames) == 2 * per_stream * len(PEOPLE_DISTANCES)
