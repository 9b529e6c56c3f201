"""Pinhole camera model of a rectified image, as image_geometry's PinholeCameraModel."""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np


class InvalidCamera(ValueError):
    """Camera parameters that cannot deproject a pixel (zero focal length, no size)."""


@dataclass(frozen=True)
class PinholeCamera:
    fx: float
    fy: float
    cx: float
    cy: float
    width: int
    height: int

    def __post_init__(self):
        values = (self.fx, self.fy, self.cx, self.cy)
        if not all(math.isfinite(v) for v in values):
            raise InvalidCamera("camera intrinsics contain NaN or infinity")
        if self.fx <= 0 or self.fy <= 0:
            raise InvalidCamera("focal lengths fx=%g fy=%g must be positive" % (self.fx, self.fy))
        if self.width <= 0 or self.height <= 0:
            raise InvalidCamera("image size %dx%d is empty" % (self.width, self.height))

    @classmethod
    def from_matrices(cls, K: Sequence[float], P: Sequence[float], width: int,
                      height: int) -> "PinholeCamera":
        """From CameraInfo's K (3x3) and P (3x4), row-major. Rectified images use P,
        as image_geometry does; K is the fallback where P is all zero."""
        p = np.asarray(P, dtype=float).reshape(-1)
        k = np.asarray(K, dtype=float).reshape(-1)
        if p.size == 12 and np.any(p != 0):
            return cls(p[0], p[5], p[2], p[6], int(width), int(height))
        if k.size == 9:
            return cls(k[0], k[4], k[2], k[5], int(width), int(height))
        raise InvalidCamera("camera matrices have the wrong size (K %d, P %d)" % (k.size, p.size))

    def scaled_to(self, width: int, height: int) -> "PinholeCamera":
        """The same camera for an image resampled to width x height (e.g. a depth
        image registered to the RGB frame at another resolution)."""
        sx = width / float(self.width)
        sy = height / float(self.height)
        return PinholeCamera(self.fx * sx, self.fy * sy, (self.cx + 0.5) * sx - 0.5,
                             (self.cy + 0.5) * sy - 0.5, int(width), int(height))

    def deproject(self, u, v, z) -> np.ndarray:
        """Pixel (u, v) at depth z (metres along the optical axis) to optical-frame
        points, shape (..., 3)."""
        u = np.asarray(u, dtype=np.float64)
        v = np.asarray(v, dtype=np.float64)
        z = np.asarray(z, dtype=np.float64)
        return np.stack(((u - self.cx) / self.fx * z, (v - self.cy) / self.fy * z, z), axis=-1)

    def project(self, points) -> np.ndarray:
        """Optical-frame points (..., 3) to pixels (..., 2)."""
        p = np.asarray(points, dtype=np.float64)
        return np.stack((self.fx * p[..., 0] / p[..., 2] + self.cx,
                         self.fy * p[..., 1] / p[..., 2] + self.cy), axis=-1)
