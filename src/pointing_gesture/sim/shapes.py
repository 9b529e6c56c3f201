"""Ray casting of the scene's primitives, vectorised over pixels.

Rays start at the camera centre (the optical frame's origin) and are unit vectors;
each intersector returns the ray parameter t (metres along the ray) of the first hit,
or inf where the ray misses.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Tuple

import numpy as np


@dataclass(frozen=True)
class Sphere:
    centre: np.ndarray
    radius: float

    def extremes(self) -> Tuple[np.ndarray, ...]:
        return (self.centre,)

    def intersect(self, rays: np.ndarray) -> np.ndarray:
        b = rays @ self.centre
        disc = b * b - (self.centre @ self.centre - self.radius ** 2)
        with np.errstate(invalid="ignore"):
            t = b - np.sqrt(disc)
        return np.where((disc >= 0) & (t > 0), t, np.inf)


@dataclass(frozen=True)
class Capsule:
    """A cylinder of `radius` around the segment a-b with hemispherical ends."""

    a: np.ndarray
    b: np.ndarray
    radius: float

    def extremes(self) -> Tuple[np.ndarray, ...]:
        return (self.a, self.b)

    def intersect(self, rays: np.ndarray) -> np.ndarray:
        # The ray-capsule intersection of Inigo Quilez, for rays from the origin.
        ba = self.b - self.a
        oa = -self.a
        baba = ba @ ba
        bard = rays @ ba
        baoa = ba @ oa
        rdoa = rays @ oa
        oaoa = oa @ oa
        qa = baba - bard * bard
        qb = baba * rdoa - baoa * bard
        qc = baba * oaoa - baoa * baoa - self.radius ** 2 * baba
        h = qb * qb - qa * qc
        t = np.full(rays.shape[:-1], np.inf)
        with np.errstate(invalid="ignore", divide="ignore"):
            side = (-qb - np.sqrt(h)) / qa
            y = baoa + side * bard
            on_side = (h >= 0) & (y > 0) & (y < baba) & (side > 0)
            t[on_side] = side[on_side]
            # The end caps: spheres at a (y <= 0) or b (y >= baba).
            for centre, which in ((self.a, y <= 0), (self.b, y >= baba)):
                bc = rays @ centre
                hc = bc * bc - (centre @ centre - self.radius ** 2)
                tc = bc - np.sqrt(hc)
                cap = (h >= 0) & ~on_side & which & (hc >= 0) & (tc > 0)
                t[cap] = np.minimum(t[cap], tc[cap])
        return t


@dataclass(frozen=True)
class Plane:
    """Points p with normal . p = offset, in the optical frame."""

    normal: np.ndarray
    offset: float

    def intersect(self, rays: np.ndarray) -> np.ndarray:
        denom = rays @ self.normal
        with np.errstate(divide="ignore", invalid="ignore"):
            t = self.offset / denom
        return np.where(np.isfinite(t) & (t > 0), t, np.inf)
