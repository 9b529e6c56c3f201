"""The is_pointing tuning split and selection (the bench runs them on real frames)."""
import math

import numpy as np

from pointing_gesture.gesture import PointingOptions
from pointing_gesture.tuning import GRID, Score, candidates, score, split_episodes, tune

LABELS = {
    "00": {"state": "rest"}, "02": {"state": "rest"}, "04": {"state": "rest"},
    "06": {"state": "pointing", "arm": "right"}, "08": {"state": "pointing", "arm": "right"},
    "10": {"state": "transition"},
    "12": {"state": "pointing", "arm": "left"}, "14": {"state": "pointing", "arm": "left"},
    "16": {"state": "pointing", "arm": "right"},
    "18": {"state": "hands_at_chest"},
}


def test_each_episode_is_cut_in_two_and_every_state_is_in_the_first_half():
    first, second = split_episodes(LABELS)
    assert first == ["00", "02", "06", "12", "16", "18"]
    assert second == ["04", "08", "14"]
    assert "10" not in first + second  # a transition claims nothing


def test_score_counts_frames_by_majority():
    fractions = {"00": 0.0, "02": 0.6, "04": 0.1, "06": 0.9, "08": 0.4, "12": 1.0,
                 "14": 0.51, "16": 0.0, "18": 0.2}
    s = score(fractions, LABELS, ["00", "02", "06", "08", "12", "18"])
    assert (s.recognised, s.pointing, s.false, s.not_pointing) == (2, 3, 1, 3)
    assert math.isclose(s.false_share, (0.0 + 0.6 + 0.2) / 3)


def test_tune_puts_no_false_frame_before_recall():
    options = candidates(PointingOptions())
    assert len(options) == int(np.prod([len(v) for v in GRID.values()]))
    assert {o.min_background_behind for o in options} == set(GRID["min_background_behind"])
    scores = [Score(5, 5, 1, 5, 0.3), Score(3, 5, 0, 5, 0.2), Score(4, 5, 0, 5, 0.4),
              Score(4, 5, 0, 5, 0.1)]
    assert tune(options[:4], scores) == 3
