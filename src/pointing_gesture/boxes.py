"""Detector output as plain values: labels and pixel boxes."""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional, Tuple

# Same values as pointing_gesture/Detection.msg.
HAND = 0
FACE = 1


@dataclass(frozen=True)
class Box:
    """An axis-aligned box in pixels: centre (cx, cy) and size (width, height).

    Pixel coordinates follow image_geometry: integer (u, v) is the centre of pixel
    column u, row v.
    """

    cx: float
    cy: float
    width: float
    height: float

    @classmethod
    def from_corners(cls, x0: float, y0: float, x1: float, y1: float) -> "Box":
        return cls((x0 + x1) / 2.0, (y0 + y1) / 2.0, x1 - x0, y1 - y0)

    def is_valid(self) -> bool:
        values = (self.cx, self.cy, self.width, self.height)
        return all(math.isfinite(v) for v in values) and self.width > 0 and self.height > 0

    def scaled(self, sx: float, sy: float) -> "Box":
        """The same box in an image resized by (sx, sy), pixel centres kept aligned."""
        return Box((self.cx + 0.5) * sx - 0.5, (self.cy + 0.5) * sy - 0.5,
                   self.width * sx, self.height * sy)

    def pixel_bounds(self, width: int, height: int) -> Optional[Tuple[int, int, int, int]]:
        """Rows and columns the box covers, clipped to the image, as (u0, u1, v0, v1)
        half-open ranges; None when nothing of the box is inside the image."""
        u0 = max(int(math.ceil(self.cx - self.width / 2.0)), 0)
        u1 = min(int(math.floor(self.cx + self.width / 2.0)) + 1, width)
        v0 = max(int(math.ceil(self.cy - self.height / 2.0)), 0)
        v1 = min(int(math.floor(self.cy + self.height / 2.0)) + 1, height)
        if u0 >= u1 or v0 >= v1:
            return None
        return u0, u1, v0, v1

    def contains(self, x: float, y: float, scale: float = 1.0) -> bool:
        """(x, y) lies inside the box grown `scale` times about its centre."""
        return (abs(x - self.cx) <= scale * self.width / 2.0
                and abs(y - self.cy) <= scale * self.height / 2.0)

    @property
    def top(self) -> float:
        return self.cy - self.height / 2.0


@dataclass(frozen=True)
class Detection:
    label: int
    box: Box
    score: float = 1.0
    track_id: int = 0
