"""What a stereo RGB-D sensor and a CNN detector make of a rendered scene: depth
noise (axial error growing with z^2, missing pixels past the rated range, flying
pixels at edges), an RGB picture, and detector-like boxes (a little larger than the
head or fist, jittered, sometimes missed)."""
from __future__ import annotations

import dataclasses
from collections import OrderedDict
from dataclasses import dataclass
from typing import List, Optional

import cv2
import numpy as np
import yaml

from ..camera import PinholeCamera
from ..boxes import FACE, HAND, Box, Detection
from .scene import Rendered, Surface

@dataclass(frozen=True)
class DepthNoise:
    """The defaults are those of config/sim_depth_noise.yaml, where each is cited (a
    test keeps the two equal)."""

    axial_coefficient: float = 0.0042
    missing_base: float = 0.02
    rated_range: float = 2.8
    max_range: float = 8.0
    missing_at_max: float = 0.9
    edge_jump: float = 0.1
    flying_probability: float = 0.3
    quantisation: float = 0.001
    # Off by default; config/sim_depth_noise_realistic.yaml turns them on.
    correlated_fraction: float = 0.0   # of the axial variance, smooth over correlation_px
    correlation_px: float = 16.0
    scale_error: float = 0.0           # sd of a per-camera depth-scale error

    @classmethod
    def from_file(cls, path: str) -> "DepthNoise":
        with open(path) as f:
            values = yaml.safe_load(f) or {}
        known = {f.name for f in dataclasses.fields(cls)}
        unknown = set(values) - known
        if unknown:
            raise ValueError("unknown depth-noise parameters in %s: %s" % (path, sorted(unknown)))
        return cls(**{k: float(v) for k, v in values.items()})

    @classmethod
    def none(cls) -> "DepthNoise":
        return cls(0.0, 0.0, 1e9, 1e9 + 1, 0.0, 1e9, 0.0, 0.0, 0.0, 16.0, 0.0)

    def scaled(self, factor: float) -> "DepthNoise":
        """The same sensor with `factor` times the axial noise."""
        return dataclasses.replace(self, axial_coefficient=self.axial_coefficient * factor)

    def missing_probability(self, z: np.ndarray) -> np.ndarray:
        rise = np.clip((z - np.float32(self.rated_range))
                       / np.float32(self.max_range - self.rated_range), 0.0, 1.0)
        p = (np.float32(self.missing_base)
             + np.float32(self.missing_at_max - self.missing_base) * rise)
        return np.where(z >= self.max_range, np.float32(1.0), p)

    def correlated_field(self, shape, rng: np.random.Generator) -> np.ndarray:
        """Unit-variance noise, smooth over about correlation_px pixels (stereo
        matching errors come in patches of the matching window's size)."""
        cell = max(self.correlation_px, 1.0)
        small = rng.standard_normal((int(shape[0] / cell) + 3, int(shape[1] / cell) + 3))
        field = cv2.resize(small.astype(np.float32), None, fx=cell, fy=cell,
                           interpolation=cv2.INTER_CUBIC)[:shape[0], :shape[1]]
        return field / np.float32(max(float(field.std()), 1e-6))

    def apply(self, depth: np.ndarray, rng: np.random.Generator,
              scale: float = 1.0) -> np.ndarray:
        """Noisy depth in metres (float32), NaN where the sensor gives nothing;
        `scale` is the camera's depth-scale error (1 + e, e ~ N(0, scale_error))."""
        z = np.where(np.isfinite(depth), depth, np.float32(self.max_range)).astype(np.float32)
        pool = _RandomPool.of(rng, z.size)
        if self.flying_probability > 0:
            kernel = np.ones((3, 3), np.uint8)
            high, low = cv2.dilate(z, kernel), cv2.erode(z, kernel)
            edge = np.flatnonzero(high - low > self.edge_jump)
            edge = edge[pool.uniform(edge.size) < self.flying_probability]
            flat = z.reshape(-1)
            lo, hi = low.reshape(-1)[edge], high.reshape(-1)[edge]
            flat[edge] = lo + pool.uniform(edge.size) * (hi - lo)
        if self.axial_coefficient > 0:
            noise = pool.normal(z.size).reshape(z.shape)
            if self.correlated_fraction > 0:
                f = np.float32(self.correlated_fraction)
                noise = np.sqrt(1 - f) * noise + np.sqrt(f) * self.correlated_field(z.shape, rng)
            z += noise * np.float32(self.axial_coefficient) * z * z
        if scale != 1.0:
            z *= np.float32(scale)
        missing = pool.uniform(z.size).reshape(z.shape) < self.missing_probability(z)
        z[missing | ~(z > 0)] = np.nan
        if self.quantisation > 0:
            z = np.round(z / np.float32(self.quantisation)) * np.float32(self.quantisation)
        return z


class _RandomPool:
    """Pre-drawn random numbers, read from a random offset each call: drawing a fresh
    640x480 field each frame costs more than the rest of the sensor model. Pools are
    kept for the few generators used last (one per simulated camera), so an
    experiment with a generator per trial keeps memory flat (each pool is ~10 MB)."""

    KEEP = 3
    _pools: "OrderedDict[int, _RandomPool]" = OrderedDict()

    def __init__(self, rng: np.random.Generator, size: int):
        self.rng = rng
        self.normals = rng.standard_normal(4 * size, dtype=np.float32)
        self.uniforms = rng.random(4 * size, dtype=np.float32)

    @classmethod
    def of(cls, rng: np.random.Generator, size: int) -> "_RandomPool":
        pool = cls._pools.get(id(rng))
        if pool is None or pool.rng is not rng or pool.normals.size < 4 * size:
            pool = cls._pools[id(rng)] = cls(rng, size)
        cls._pools.move_to_end(id(rng))
        while len(cls._pools) > cls.KEEP:
            cls._pools.popitem(last=False)
        return pool

    def _take(self, values: np.ndarray, n: int) -> np.ndarray:
        start = int(self.rng.integers(0, values.size - n + 1))
        return values[start:start + n]

    def normal(self, n: int) -> np.ndarray:
        return self._take(self.normals, n)

    def uniform(self, n: int) -> np.ndarray:
        return self._take(self.uniforms, n)


@dataclass(frozen=True)
class DetectorModel:
    """Boxes as a CNN gives them: `scale` times the object's extent, centre jittered
    by `jitter` and size by `size_jitter` (default: `jitter`) of the size, missed with
    `miss_rate` (and always when less than `min_visible` of the object shows), and
    with probability `false_hand_rate` a false hand box per person (on the body or
    beside it, where a palm detector finds knees and pouches)."""

    scale: float = 1.15
    jitter: float = 0.04
    miss_rate: float = 0.03
    min_visible: float = 0.3
    score: float = 0.9
    size_jitter: float = -1.0          # negative: the same as jitter
    false_hand_rate: float = 0.0

    @classmethod
    def perfect(cls) -> "DetectorModel":
        return cls(1.15, 0.0, 0.0, 0.3, 1.0)

    @classmethod
    def cnn(cls) -> "DetectorModel":
        """As a CNN's boxes were measured against ours: centre jitter 8 % and size
        jitter 10 % of the size, 3 % misses, a false hand box in 10 % of frames."""
        return cls(1.15, 0.08, 0.03, 0.3, 0.9, 0.10, 0.10)

    def detect(self, rendered: Rendered, camera: PinholeCamera,
               rng: np.random.Generator) -> List[Detection]:
        out = []
        for truth in rendered.truths:
            objects = [(FACE, truth.head, Surface.HEAD, truth.track_id)]
            objects += [(HAND, fist, Surface.HAND, truth.track_id * 10 + i + 1)
                        for i, (fist, _) in enumerate(truth.hands)]
            for label, sphere, surface, track in objects:
                box = self.box(rendered, camera, sphere, surface, rng)
                if box is not None:
                    out.append(Detection(label, box, self.score, track))
            if self.false_hand_rate > 0 and rng.random() < self.false_hand_rate:
                false = self.false_hand(truth, camera, rng)
                if false is not None:
                    out.append(Detection(HAND, false, self.score * 0.8, truth.track_id * 10 + 9))
        return out

    def false_hand(self, truth, camera: PinholeCamera, rng: np.random.Generator
                   ) -> Optional[Box]:
        """A hand-sized box 0.3-0.9 m below the head and up to 0.4 m to a side."""
        c = truth.head.centre + np.array([rng.uniform(-0.4, 0.4), rng.uniform(0.3, 0.9), 0.0])
        if c[2] <= 0.3:
            return None
        u, v = camera.project(c)
        size = 2.0 * camera.fx * 0.06 / c[2] * self.scale
        if not (0 <= u < camera.width and 0 <= v < camera.height):
            return None
        return Box(float(u), float(v), float(size), float(size))

    def box(self, rendered: Rendered, camera: PinholeCamera, sphere, surface: int,
            rng: np.random.Generator) -> Optional[Box]:
        c = sphere.centre
        if c[2] <= sphere.radius + 0.1:
            return None
        u, v = camera.project(c)
        r = camera.fx * sphere.radius / np.sqrt(c[2] ** 2 - sphere.radius ** 2)
        rows = slice(max(int(v - r), 0), max(min(int(v + r) + 1, camera.height), 0))
        cols = slice(max(int(u - r), 0), max(min(int(u + r) + 1, camera.width), 0))
        visible = np.count_nonzero(rendered.labels[rows, cols] == surface)
        if visible < self.min_visible * np.pi * r * r or rng.random() < self.miss_rate:
            return None
        size = 2.0 * r * self.scale
        size_jitter = self.jitter if self.size_jitter < 0 else self.size_jitter
        du, dv = rng.normal(0.0, self.jitter, 2) * size if self.jitter > 0 else (0.0, 0.0)
        ds = rng.normal(0.0, size_jitter) * size if size_jitter > 0 else 0.0
        return Box(float(u + du), float(v + dv), float(size + ds), float(size + ds))


# Colours (BGR) of the RGB picture, by surface label.
_COLOURS = {Surface.NOTHING: (0, 0, 0), Surface.FLOOR: (60, 90, 120),
            Surface.WALL: (200, 210, 215), Surface.HEAD: (150, 180, 225),
            Surface.HAND: (130, 170, 220), Surface.BODY: (110, 60, 40)}


_LUT = np.array([_COLOURS.get(i, (0, 0, 0)) for i in range(256)],
                dtype=np.uint8).reshape(256, 1, 3)


def rgb_picture(rendered: Rendered) -> np.ndarray:
    """A flat-coloured BGR picture of the surfaces, for rviz and debug views."""
    return cv2.LUT(cv2.merge([rendered.labels] * 3), _LUT)
