"""The paper's experiments, reproduced on the simulator (its VICON stand-in).

Experiment A: people of two heights at 25 positions over the field of view out to
5.5 m, pointing in 4 directions for 2 s each; the angular error of the pointing
vector's pitch and yaw against the truth, and the fraction of frames with a vector,
by distance and method. Experiment B: 5 distances x 3 floor targets x 2 heights; the
ground error of the target (the paper's Table I). Plus the real labelled frames.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Callable, Dict, Iterable, List, Optional, Sequence, Tuple

import numpy as np

from ..gesture import GestureEstimator, PointingOptions
from ..keypoints import DepthImage, KeypointOptions
from .scenario import Scenario, SimulatedCamera
from .scene import Person

METHODS: Dict[str, KeypointOptions] = {
    "cobb/mean": KeypointOptions("cobb", "mean"),
    "cobb/median": KeypointOptions("cobb", "median"),
    "cobb/closest": KeypointOptions("cobb", "closest"),
    "dbscan/mean": KeypointOptions("dbscan", "mean"),
}
DISTANCES = (1.5, 2.5, 3.5, 4.5, 5.5)
HEIGHTS = (1.60, 1.85)
PAPER_TABLE_I_CM = {1.5: 16.1, 2.5: 18.1, 3.5: 14.5, 4.5: 22.4, 5.5: 48.4}


@dataclass(frozen=True)
class Trial:
    distance: float
    bearing: float                  # radians, + to the robot's left
    height: float
    target: Tuple[float, float]     # floor, robot frame

    @property
    def position(self) -> Tuple[float, float]:
        return (self.distance * math.cos(self.bearing), self.distance * math.sin(self.bearing))


def _around(position, offsets) -> List[Tuple[float, float]]:
    """Floor targets at (ahead, left) offsets in the person's frame (ahead = toward
    the camera)."""
    p = np.asarray(position, dtype=float)
    front = -p / np.linalg.norm(p)
    left = np.array([-front[1], front[0]])
    return [tuple(float(c) for c in p + a * front + b * left) for a, b in offsets]


def experiment_a_trials(distances=DISTANCES, bearings_deg=(-20, -10, 0, 10, 20),
                        heights=HEIGHTS) -> List[Trial]:
    # Four directions: to the person's left and right, and ahead-left, ahead-right,
    # about 1.8 m away (nearer floor targets make rays steeper than is_pointing's
    # max_depression: see the README).
    offsets = ((0.0, 1.8), (0.0, -1.8), (1.0, 1.5), (1.0, -1.5))
    trials = []
    for h in heights:
        for d in distances:
            for b in bearings_deg:
                pos = (d * math.cos(math.radians(b)), d * math.sin(math.radians(b)))
                trials += [Trial(d, math.radians(b), h, t) for t in _around(pos, offsets)]
    return trials


def experiment_b_trials(distances=DISTANCES, heights=HEIGHTS) -> List[Trial]:
    offsets = ((0.0, 1.8), (0.0, -1.8), (1.2, 1.2))  # left, right, ahead-left
    return [Trial(d, 0.0, h, t) for h in heights for d in distances
            for t in _around((d, 0.0), offsets)]


@dataclass
class TrialFrame:
    found: bool                      # a pointing vector (is_pointing) was measured
    pitch_error: float = math.nan    # degrees, absolute
    yaw_error: float = math.nan
    ground_error: float = math.nan   # metres, where the target is valid
    seconds: float = 0.0             # pointing-stage time


def _angles(v: np.ndarray) -> Tuple[float, float]:
    return math.atan2(v[2], math.hypot(v[0], v[1])), math.atan2(v[1], v[0])


def run_trial(trial: Trial, scenario: Scenario, methods: Dict[str, KeypointOptions],
              frames: int, seed: int = 0) -> Dict[str, List[TrialFrame]]:
    """Renders `frames` frames of one person pointing and measures every method on
    each (the same frames for all methods)."""
    sim = SimulatedCamera(scenario, seed)
    person = Person(trial.position, trial.height, trial.target)
    to_ground = scenario.mount.optical_to_base
    estimators = {m: GestureEstimator(PointingOptions(keypoints=k)) for m, k in methods.items()}
    results: Dict[str, List[TrialFrame]] = {m: [] for m in methods}
    truth_pitch = truth_yaw = None
    for i in range(frames):
        frame = sim.frame(i / 30.0, people=[person])
        if truth_pitch is None:
            truth = frame.truths[0]
            eye = to_ground.apply(truth.eye)
            truth_pitch, truth_yaw = _angles(np.array([*trial.target, 0.0]) - eye)
        depth = DepthImage.from_array(frame.depth_mm, "16UC1")
        for method, estimator in estimators.items():
            t0 = time.perf_counter()
            out = estimator.estimate(depth, sim.camera, frame.detections, to_ground)
            seconds = time.perf_counter() - t0
            # Only what the system reports as pointing counts: a resting hand (say,
            # when the pointing fist leaves the image) is no pointing vector.
            if not out.gestures or not out.gestures[0].is_pointing:
                results[method].append(TrialFrame(False, seconds=seconds))
                continue
            g = out.gestures[0]
            pitch, yaw = _angles(to_ground.apply_vector(g.direction))
            ground = (float(np.linalg.norm(g.target[:2] - np.asarray(trial.target)))
                      if g.target_valid else math.nan)
            results[method].append(TrialFrame(
                True, abs(math.degrees(pitch - truth_pitch)),
                abs(math.degrees(math.remainder(yaw - truth_yaw, 2 * math.pi))), ground,
                seconds))
    return results


def run(trials: Sequence[Trial], scenario: Scenario, methods=METHODS, frames: int = 60,
        progress: Optional[Callable[[Iterable], Iterable]] = None):
    """Every trial; returns [(trial, {method: [TrialFrame]})]."""
    progress = progress or (lambda x: x)
    return [(t, run_trial(t, scenario, methods, frames, seed=i))
            for i, t in enumerate(progress(trials))]


def summarise_angles(runs, methods=METHODS) -> Dict[str, Dict[float, dict]]:
    """Per method and distance: mean and std of |pitch| and |yaw| error (degrees),
    the fraction of frames with a vector, and the pointing stage's mean time."""
    table: Dict[str, Dict[float, dict]] = {m: {} for m in methods}
    distances = sorted({t.distance for t, _ in runs})
    for m in methods:
        for d in distances:
            rows = [r for t, res in runs if t.distance == d for r in res[m]]
            found = [r for r in rows if r.found]
            pitch = np.array([r.pitch_error for r in found])
            yaw = np.array([r.yaw_error for r in found])
            table[m][d] = {
                "pitch": float(np.mean(pitch)) if found else math.nan,
                "pitch_std": float(np.std(pitch)) if found else math.nan,
                "yaw": float(np.mean(yaw)) if found else math.nan,
                "yaw_std": float(np.std(yaw)) if found else math.nan,
                "coverage": len(found) / max(len(rows), 1),
                "ms": 1000.0 * float(np.mean([r.seconds for r in rows])) if rows else math.nan,
            }
    return table


def summarise_ground(runs, method: str = "cobb/mean") -> Dict[float, dict]:
    """Per distance: mean and std of the floor-target error (metres) over frames with
    a valid target, as the paper's Table I."""
    out = {}
    for d in sorted({t.distance for t, _ in runs}):
        rows = [r for t, res in runs if t.distance == d for r in res[method]]
        errors = np.array([r.ground_error for r in rows if np.isfinite(r.ground_error)])
        out[d] = {"mean": float(np.mean(errors)) if errors.size else math.nan,
                  "std": float(np.std(errors)) if errors.size else math.nan,
                  "valid": errors.size / max(len(rows), 1)}
    return out


def angle_table(summary) -> str:
    distances = sorted(next(iter(summary.values())))
    lines = ["| method | " + " | ".join("%.1f m" % d for d in distances) + " |",
             "|---" * (len(distances) + 1) + "|"]
    for m, by_d in summary.items():
        cells = ["%.1f / %.1f (%d%%)" % (by_d[d]["pitch"], by_d[d]["yaw"],
                                        round(100 * by_d[d]["coverage"])) for d in distances]
        lines.append("| %s | %s |" % (m, " | ".join(cells)))
    return "\n".join(lines)


def ground_table(summary) -> str:
    lines = ["| distance | mean error (cm) | std (cm) | frames with a target | paper mean (cm) |",
             "|---:|---:|---:|---:|---:|"]
    for d, s in summary.items():
        paper = PAPER_TABLE_I_CM.get(d)
        lines.append("| %.1f m | %.1f | %.1f | %d%% | %s |" % (
            d, 100 * s["mean"], 100 * s["std"], round(100 * s["valid"]),
            "%.1f" % paper if paper is not None else "-"))
    return "\n".join(lines)
