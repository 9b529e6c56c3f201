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
        # The infinite-cylinder part of Inigo Quilez's ray-capsule test, rays from the origin.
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
        # The capsule is the union of the finite cylinder and the two end spheres, so
        # its first hit is the nearest of theirs (rays along the axis have no side).
        with np.errstate(invalid="ignore", divide="ignore"):
            side = (-qb - np.sqrt(h)) / qa
            y = baoa + side * bard
            on_side = (h >= 0) & (qa > 1e-12) & (y > 0) & (y < baba) & (side > 0)
        t = np.where(on_side, side, np.inf)
        for end in (self.a, self.b):
            t = np.minimum(t, Sphere(end, self.radius).intersect(rays))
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
