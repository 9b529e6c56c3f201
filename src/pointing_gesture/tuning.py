"""Tuning is_pointing on one part of the labelled frames and reporting on another.

The labelled frames come in episodes (a run of frames with one state: resting,
pointing with one arm, ...), and neighbouring frames of an episode are near copies,
so a split by alternate frames would test on what it tuned on. `split_episodes`
gives each half the first or the second part of every episode instead: both halves
see every state, and only the frames at the cut are neighbours.

A frame counts as pointing when most of the gestures of its stream are (the
behaviour node needs 30 steady pointing targets before a goal)."""
from __future__ import annotations

import dataclasses
import itertools
import math
from dataclasses import dataclass, field
from typing import Dict, Iterable, List, Sequence, Tuple

from .gesture import GestureEstimator, PointingOptions

# States that claim something: pointing, or certainly not pointing.
POINTING = "pointing"
NOT_POINTING = ("rest", "hands_at_chest", "both_arms_out")


def episode_key(label: dict) -> Tuple[str, str]:
    return (label["state"], label.get("arm", ""))


def split_episodes(labels: Dict[str, dict]) -> Tuple[List[str], List[str]]:
    """(first halves, second halves) of every episode of frames with a claim, frames
    in name order; an odd middle frame goes to the first half."""
    names = [n for n in sorted(labels)
             if labels[n]["state"] == POINTING or labels[n]["state"] in NOT_POINTING]
    first: List[str] = []
    second: List[str] = []
    for _, group in itertools.groupby(names, key=lambda n: episode_key(labels[n])):
        run = list(group)
        cut = (len(run) + 1) // 2
        first += run[:cut]
        second += run[cut:]
    return first, second


@dataclass
class StreamFrame:
    """One frame of a held pose as the pointing node saw it."""

    depth: object           # DepthImage
    detections: list        # the detector's tracked boxes
    bodies: list = field(default_factory=list)   # the body stage's newest landmarks


def pointing_fraction(stream: Sequence[StreamFrame], camera, to_ground,
                      estimator: GestureEstimator) -> float:
    """Fraction of a stream's frames with a gesture that is_pointing with a valid
    target (frames without a gesture count as not pointing)."""
    hits = 0
    for f in stream:
        result = estimator.estimate(f.depth, camera, f.detections, to_ground, bodies=f.bodies)
        hits += any(g.is_pointing and g.target_valid for g in result.gestures)
    return hits / max(len(stream), 1)


@dataclass(frozen=True)
class Score:
    recognised: int          # pointing frames called pointing
    pointing: int            # pointing frames
    false: int               # not-pointing frames called pointing
    not_pointing: int
    false_share: float       # mean pointing fraction over not-pointing frames

    def text(self) -> str:
        return "%d/%d pointing, %d/%d false" % (self.recognised, self.pointing, self.false,
                                                self.not_pointing)


def score(fractions: Dict[str, float], labels: Dict[str, dict], names: Iterable[str]) -> Score:
    names = list(names)
    pos = [fractions[n] for n in names if labels[n]["state"] == POINTING]
    neg = [fractions[n] for n in names if labels[n]["state"] in NOT_POINTING]
    return Score(sum(f > 0.5 for f in pos), len(pos), sum(f > 0.5 for f in neg), len(neg),
                 sum(neg) / max(len(neg), 1))


# The face-based rule (no body landmarks) and the torso rule (with them).
GRID = {"min_extension": (0.35, 0.40, 0.45),
        "min_reach": (0.20, 0.28),
        "max_depression": tuple(math.radians(d) for d in (50.0, 55.0, 60.0, 65.0, 70.0)),
        "min_background_behind": (0.0, 0.2, 0.3, 0.4)}
TORSO_GRID = {"min_torso_reach": (0.22, 0.25, 0.28, 0.30, 0.32, 0.35, 0.38),
              "torso_background_behind": (0.0, 0.2, 0.3, 0.4, 0.45, 0.5, 0.55)}


def candidates(base: PointingOptions, grid: Dict[str, Sequence[float]] = GRID
               ) -> List[PointingOptions]:
    keys = sorted(grid)
    return [dataclasses.replace(base, **dict(zip(keys, values)))
            for values in itertools.product(*(grid[k] for k in keys))]


def tune(options: Sequence[PointingOptions], scores: Sequence[Score]) -> int:
    """Index of the best options on the tuning frames: no not-pointing frame called
    pointing first (the robot must not be sent), then the most pointing frames
    recognised, then the least pointing on not-pointing frames."""
    return min(range(len(options)), key=lambda i: (
        scores[i].false, -scores[i].recognised, scores[i].false_share))
