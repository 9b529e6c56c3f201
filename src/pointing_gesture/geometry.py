"""Rigid transforms and the pointing ray's meeting with the floor."""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional, Sequence

import numpy as np


@dataclass(frozen=True)
class RigidTransform:
    """Maps points from a source frame into a target frame: p_t = R p_s + t."""

    rotation: np.ndarray
    translation: np.ndarray

    @classmethod
    def identity(cls) -> "RigidTransform":
        return cls(np.eye(3), np.zeros(3))

    @classmethod
    def from_quaternion(cls, translation: Sequence[float],
                        quaternion_xyzw: Sequence[float]) -> "RigidTransform":
        x, y, z, w = (float(c) for c in quaternion_xyzw)
        n = math.sqrt(x * x + y * y + z * z + w * w)
        if not math.isfinite(n) or n < 1e-9:
            raise ValueError("quaternion is zero or not finite")
        x, y, z, w = x / n, y / n, z / n, w / n
        rotation = np.array([
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ])
        return cls(rotation, np.asarray(translation, dtype=float).reshape(3))

    def quaternion_xyzw(self) -> np.ndarray:
        r = self.rotation
        w = math.sqrt(max(0.0, 1.0 + r[0, 0] + r[1, 1] + r[2, 2])) / 2.0
        x = math.copysign(math.sqrt(max(0.0, 1.0 + r[0, 0] - r[1, 1] - r[2, 2])) / 2.0,
                          r[2, 1] - r[1, 2])
        y = math.copysign(math.sqrt(max(0.0, 1.0 - r[0, 0] + r[1, 1] - r[2, 2])) / 2.0,
                          r[0, 2] - r[2, 0])
        z = math.copysign(math.sqrt(max(0.0, 1.0 - r[0, 0] - r[1, 1] + r[2, 2])) / 2.0,
                          r[1, 0] - r[0, 1])
        return np.array([x, y, z, w])

    def apply(self, points) -> np.ndarray:
        p = np.asarray(points, dtype=float)
        return p @ self.rotation.T + self.translation

    def apply_vector(self, vectors) -> np.ndarray:
        return np.asarray(vectors, dtype=float) @ self.rotation.T

    def compose(self, inner: "RigidTransform") -> "RigidTransform":
        """self after inner: maps inner's source frame into self's target frame."""
        return RigidTransform(self.rotation @ inner.rotation,
                              self.rotation @ inner.translation + self.translation)

    def inverse(self) -> "RigidTransform":
        rt = self.rotation.T
        return RigidTransform(rt, -rt @ self.translation)


# Optical frame (x right, y down, z ahead) to a REP-103 body frame (x ahead, y left, z up).
OPTICAL_TO_BODY = np.array([[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])


def level_camera_to_ground(camera_height: float, pitch_down: float = 0.0) -> RigidTransform:
    """Optical frame of a camera `camera_height` metres above the floor, looking
    ahead and tilted down by `pitch_down` radians, into the floor frame under it
    (x ahead, y left, z up, z = 0 on the floor): the paper's fixed-ground model."""
    c, s = math.cos(pitch_down), math.sin(pitch_down)
    # Pitch about the body y axis; positive pitch_down turns the view to the floor.
    pitch = np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])
    return RigidTransform(pitch @ OPTICAL_TO_BODY, np.array([0.0, 0.0, float(camera_height)]))


@dataclass(frozen=True)
class GroundHit:
    """Where a ray meets the plane z = 0 of the ground frame."""

    point: Optional[np.ndarray]  # ground frame, z = 0; None when it never meets it ahead
    valid: bool
    reason: str = ""


def intersect_ground(origin, through, max_range: float) -> GroundHit:
    """The ray from `origin` through `through` (both ground-frame points) against the
    floor z = 0. Valid only ahead of the person (beyond `through`, the hand), below
    the horizon and within `max_range` metres of the ground frame's origin."""
    origin = np.asarray(origin, dtype=float)
    through = np.asarray(through, dtype=float)
    direction = through - origin
    length = float(np.linalg.norm(direction))
    if not np.all(np.isfinite(direction)) or length < 1e-6:
        return GroundHit(None, False, "face and hand coincide")
    if origin[2] <= 0.0:
        return GroundHit(None, False, "face at or below the floor")
    if direction[2] >= -1e-9 * length:
        return GroundHit(None, False, "ray at or above the horizon")
    t = -origin[2] / direction[2]  # in units of the face-to-hand length
    point = origin + t * direction
    point[2] = 0.0
    if t < 1.0:
        # The floor is met between face and hand: the hand is under the floor.
        return GroundHit(point, False, "target behind the hand (hand below the floor)")
    if math.hypot(point[0], point[1]) > max_range:
        return GroundHit(point, False, "target beyond max_range %.1f m" % max_range)
    return GroundHit(point, True)
