"""A bank of Kalman filters that tracks detector boxes from frame to frame.

Each track holds a constant-velocity filter (filterpy) on box centre and size.
Detections are matched to the predicted boxes of tracks of the same label by IoU with
the Hungarian algorithm (scipy); a track is born after `min_hits` matches
(`hand_min_hits` for hands), unless `vet`, asked then, says its detection is not what
it seems: then it waits, unborn, and is asked again at its next match. It keeps its id
for life, is predicted through up to `max_misses` missed frames, then dies.
"""
from __future__ import annotations

import itertools
from dataclasses import dataclass
from typing import Callable, List, Optional, Sequence

import numpy as np
from filterpy.kalman import KalmanFilter
from scipy.optimize import linear_sum_assignment

from .boxes import HAND, Box, Detection


@dataclass(frozen=True)
class TrackerOptions:
    iou_threshold: float = 0.2     # least IoU of a detection with a predicted box to match
    min_hits: int = 3              # matches before a track is reported (a birth)
    # The same for hand tracks; 0: min_hits. 2 finds a raised hand a frame sooner
    # (tuning photos: hands within 6 frames 39 -> 47 %), but the held-out guard of
    # `make test` failed with it, false hands 0.17 against 0.15 a frame (docs/benchmark.md).
    hand_min_hits: int = 0
    max_misses: int = 5            # frames a track is predicted without a match (then dies)
    position_noise: float = 0.05   # process noise, fraction of box size per second
    size_noise: float = 0.05
    measurement_noise: float = 0.05  # fraction of box size
    miss_score_decay: float = 0.8    # score factor per missed frame of a predicted box

    def __post_init__(self):
        if not 0.0 <= self.iou_threshold < 1.0 or self.min_hits < 1 or self.max_misses < 0 \
                or self.hand_min_hits < 0:
            raise ValueError("need 0 <= iou_threshold < 1, min_hits >= 1, max_misses >= 0, "
                             "hand_min_hits >= 0")

    def hits_to_birth(self, label: int) -> int:
        return self.hand_min_hits if label == HAND and self.hand_min_hits else self.min_hits


def iou_matrix(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """IoU of every box in a (N, 4: cx, cy, w, h) with every box in b (M, 4)."""
    def corners(x):
        return (x[:, 0] - x[:, 2] / 2, x[:, 1] - x[:, 3] / 2,
                x[:, 0] + x[:, 2] / 2, x[:, 1] + x[:, 3] / 2)
    ax0, ay0, ax1, ay1 = (c[:, None] for c in corners(a))
    bx0, by0, bx1, by1 = (c[None, :] for c in corners(b))
    iw = np.clip(np.minimum(ax1, bx1) - np.maximum(ax0, bx0), 0, None)
    ih = np.clip(np.minimum(ay1, by1) - np.maximum(ay0, by0), 0, None)
    inter = iw * ih
    union = (a[:, 2] * a[:, 3])[:, None] + (b[:, 2] * b[:, 3])[None, :] - inter
    return np.where(union > 0, inter / np.maximum(union, 1e-12), 0.0)


def _array(box: Box) -> np.ndarray:
    return np.array([box.cx, box.cy, box.width, box.height], dtype=float)


class Track:
    def __init__(self, detection: Detection, options: TrackerOptions):
        self.label = detection.label
        self.score = detection.score
        self.last = detection    # the detection it was last matched to
        self.options = options
        self.id = 0              # given at birth
        self.hits = 1
        self.misses = 0
        self.matched = False
        self.kf = KalmanFilter(dim_x=8, dim_z=4)
        self.kf.H = np.hstack((np.eye(4), np.zeros((4, 4))))
        z = _array(detection.box)
        self.kf.x = np.concatenate((z, np.zeros(4))).reshape(8, 1)
        size = max(z[2], z[3])
        self.kf.P = np.diag([size * 0.1] * 4 + [size * 2.0] * 4) ** 2
        self.kf.R = np.eye(4) * (options.measurement_noise * size) ** 2

    def predict(self, dt: float) -> None:
        o = self.options
        size = max(float(self.kf.x[2, 0]), float(self.kf.x[3, 0]), 1.0)
        self.kf.F = np.eye(8)
        self.kf.F[:4, 4:] = np.eye(4) * dt
        q = np.array([o.position_noise] * 2 + [o.size_noise] * 2) * size
        # Piecewise white-acceleration noise for each (value, rate) pair.
        self.kf.Q = np.zeros((8, 8))
        for i, s in enumerate(q):
            s2 = s * s
            self.kf.Q[i, i] = s2 * dt ** 3 / 3.0
            self.kf.Q[i, i + 4] = self.kf.Q[i + 4, i] = s2 * dt ** 2 / 2.0
            self.kf.Q[i + 4, i + 4] = s2 * dt
        self.kf.predict()
        self.kf.x[2:4] = np.maximum(self.kf.x[2:4], 1.0)  # no negative sizes

    def update(self, detection: Detection) -> None:
        size = max(detection.box.width, detection.box.height)
        self.kf.R = np.eye(4) * (self.options.measurement_noise * size) ** 2
        self.kf.update(_array(detection.box).reshape(4, 1))
        self.score = detection.score
        self.last = detection
        self.hits += 1
        self.misses = 0

    @property
    def box(self) -> Box:
        cx, cy, w, h = (float(v) for v in self.kf.x[:4, 0])
        return Box(cx, cy, w, h)


class TrackerBank:
    def __init__(self, options: TrackerOptions = TrackerOptions()):
        self.options = options
        self.tracks: List[Track] = []
        self._ids = itertools.count(1)
        self.last_time = None

    def update(self, detections: Sequence[Detection], stamp: float,
               vet: Optional[Callable[[Detection], bool]] = None,
               quick: Optional[Callable[[Detection, int], bool]] = None) -> List[Detection]:
        """Feeds one frame's detections (at time `stamp`, seconds); returns the born
        tracks' smoothed boxes with their ids, predicted ones for tracks missed now.
        `vet`: asked of a track's detection of this frame when it is to be born;
        `quick`: asked of an unborn track's detection of this frame, with the track's
        matches so far (1: the detection started it), before it has its matches: True
        lets it be born now (`vet` is still asked)."""
        dt = 1.0 / 30.0 if self.last_time is None else max(stamp - self.last_time, 1e-3)
        self.last_time = stamp
        for track in self.tracks:
            track.predict(dt)
        unmatched = list(range(len(detections)))
        for label in {t.label for t in self.tracks} | {d.label for d in detections}:
            tracks = [t for t in self.tracks if t.label == label]
            dets = [i for i in unmatched if detections[i].label == label]
            if not tracks or not dets:
                continue
            iou = iou_matrix(np.array([_array(t.box) for t in tracks]),
                             np.array([_array(detections[i].box) for i in dets]))
            rows, cols = linear_sum_assignment(-iou)
            for r, c in zip(rows, cols):
                if iou[r, c] >= self.options.iou_threshold:
                    tracks[r].update(detections[dets[c]])
                    tracks[r].matched = True
                    unmatched.remove(dets[c])
        for track in self.tracks:
            if not track.matched:
                track.misses += 1
            track.matched = False
        self.tracks = [t for t in self.tracks if t.misses <= self.options.max_misses]
        self.tracks += [Track(detections[i], self.options) for i in unmatched
                        if detections[i].box.is_valid()]
        out = []
        for track in self.tracks:
            # Matched this frame (misses 0): `vet` judges this frame's detection.
            if (track.id == 0 and track.misses == 0
                    and (track.hits >= self.options.hits_to_birth(track.label)
                         or (quick is not None and quick(track.last, track.hits)))
                    and (vet is None or vet(track.last))):
                track.id = next(self._ids)  # born
            if track.id:
                score = track.score * self.options.miss_score_decay ** track.misses
                out.append(Detection(track.label, track.box, score, track.id))
        return out

    def end(self, track_id: int) -> None:
        """The born track `track_id` ends now (nothing vouches for it any more)."""
        self.tracks = [t for t in self.tracks if t.id != track_id]

    def live(self) -> List[Detection]:
        """Every live track's current box, born or not (id 0): where to look next."""
        return [Detection(t.label, t.box, t.score, t.id) for t in self.tracks]
