"""Synthetic RGB-D frames with known geometry: flat discs (face, hands) in front of a
wall, seen by a pinhole camera. Used by the unit tests (the simulator, sim/, renders
people); the disc centres are the exact keypoints a clean frame should give."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Optional, Sequence, Tuple

import numpy as np

from ..camera import PinholeCamera
from ..boxes import Box, Detection
from ..geometry import RigidTransform


@dataclass(frozen=True)
class Disc:
    """A fronto-parallel disc in the camera optical frame."""

    centre: Tuple[float, float, float]
    radius: float
    label: int
    track_id: int = 0


def render_depth_m(camera: PinholeCamera, discs: Sequence[Disc], background: float = 4.0,
                   noise_std: float = 0.0, rng: Optional[np.random.Generator] = None
                   ) -> np.ndarray:
    """Depth in metres (float32); nearer discs hide farther ones. `noise_std` adds
    Gaussian axial noise (metres) to every pixel."""
    depth = np.full((camera.height, camera.width), background, dtype=np.float64)
    for disc in sorted(discs, key=lambda d: -d.centre[2]):  # far to near: near wins
        x, y, z = disc.centre
        u0, v0 = camera.project(np.array([x, y, z]))
        r = disc.radius * camera.fx / z
        us = np.arange(max(int(u0 - r) - 1, 0), min(int(u0 + r) + 2, camera.width))
        vs = np.arange(max(int(v0 - r) - 1, 0), min(int(v0 + r) + 2, camera.height))
        if us.size == 0 or vs.size == 0:
            continue
        inside = ((us[None, :] - u0) ** 2 + ((vs[:, None] - v0) * camera.fx / camera.fy) ** 2
                  <= r * r)
        window = depth[vs[0]:vs[-1] + 1, us[0]:us[-1] + 1]
        window[inside] = z
    if noise_std > 0:
        rng = rng if rng is not None else np.random.default_rng(0)
        depth += rng.normal(0.0, noise_std, depth.shape)
    return depth.astype(np.float32)


def to_millimetres(depth_m: np.ndarray) -> np.ndarray:
    """As a 16UC1 sensor stores it: uint16 millimetres, 0 where there is no data."""
    mm = np.rint(np.nan_to_num(depth_m, nan=0.0) * 1000.0)
    return np.clip(mm, 0, 65535).astype(np.uint16)


def disc_box(camera: PinholeCamera, disc: Disc, margin: float = 1.2) -> Box:
    """A detector-like box: the disc's projection, `margin` times larger."""
    u, v = camera.project(np.array(disc.centre))
    r = disc.radius * camera.fx / disc.centre[2]
    return Box(float(u), float(v), 2 * r * margin, 2 * r * margin * camera.fy / camera.fx)


def disc_detections(camera: PinholeCamera, discs: Sequence[Disc], margin: float = 1.2
                    ) -> list:
    return [Detection(d.label, disc_box(camera, d, margin), 0.9, d.track_id) for d in discs]


def pointing_pose(face_in_ground, target_in_ground, arm_length: float = 0.6):
    """Face and hand positions (ground frame) of a person pointing at a floor target
    along the eye-to-hand line, so the ray meets the floor exactly at the target."""
    face = np.asarray(face_in_ground, dtype=float)
    ray = np.asarray(target_in_ground, dtype=float) - face
    return face, face + arm_length * ray / np.linalg.norm(ray)


def in_camera(camera_to_ground: RigidTransform, point_in_ground) -> Tuple[float, float, float]:
    p = camera_to_ground.inverse().apply(point_in_ground)
    return float(p[0]), float(p[1]), float(p[2])
