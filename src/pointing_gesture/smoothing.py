"""Per-track smoothing of the face and hand keypoints over the last frames.

The detector tracks each face and hand (`track_id`), so the same person's keypoints
can be averaged over a short window: depth noise is fresh each frame, and at 4-5 m
one frame's depth is off by 10-20 cm. A keypoint that moves across the image farther
than `jump` from its track's mean (the arm moved; measured on the optical frame's x
and y, which depth noise hardly moves), or along the depth axis four times that, a
gap over `window`, or time going back starts the track again, so a new gesture is
never averaged with an old one.
"""
from __future__ import annotations

from collections import deque
from typing import Deque, Dict, Hashable, Tuple

import numpy as np


class KeypointSmoother:
    def __init__(self, window: float, jump: float):
        self.window = window
        self.jump = jump
        self.tracks: Dict[Hashable, Deque[Tuple[float, np.ndarray, np.ndarray]]] = {}

    def smooth(self, key: Hashable, stamp: float, face: np.ndarray, hand: np.ndarray
               ) -> Tuple[np.ndarray, np.ndarray, int]:
        """The mean face and hand of track `key` over the last `window` seconds,
        this frame's included, and how many frames that is."""
        history = self.tracks.setdefault(key, deque())
        if history:
            last = history[-1][0]
            f_mean = np.mean([f for _, f, _ in history], axis=0)
            h_mean = np.mean([h for _, _, h in history], axis=0)
            if (stamp < last or stamp - last > self.window
                    or self.moved(hand, h_mean) or self.moved(face, f_mean)):
                history.clear()
        history.append((stamp, np.asarray(face, float), np.asarray(hand, float)))
        while history and history[0][0] < stamp - self.window + 1e-9 and len(history) > 1:
            history.popleft()
        faces = np.array([f for _, f, _ in history])
        hands = np.array([h for _, _, h in history])
        return faces.mean(axis=0), hands.mean(axis=0), len(history)

    def moved(self, point: np.ndarray, mean: np.ndarray) -> bool:
        step = np.asarray(point, float) - mean
        return bool(np.hypot(step[0], step[1]) > self.jump or abs(step[2]) > 4 * self.jump)

    def forget_before(self, stamp: float) -> None:
        """Drops tracks not seen since `stamp` (people who left)."""
        for key in [k for k, h in self.tracks.items() if not h or h[-1][0] < stamp]:
            del self.tracks[key]

    def reset(self) -> None:
        self.tracks.clear()
