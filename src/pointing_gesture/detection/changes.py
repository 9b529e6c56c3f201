"""Where an image changed: thumbnails of cell means, compared with what was there
when someone last looked (numpy in, plain values out)."""
from __future__ import annotations

from typing import Optional, Sequence

import cv2
import numpy as np

from .base import Region

CELL = 20      # thumbnail cell side, pixels
SEE_STEP = 4   # ChangedRegions's thumbnails: of every 4th pixel (25 of a cell's 400)


def thumbnail(image: np.ndarray, step: int = 1) -> np.ndarray:
    """The image shrunk CELL times by cell means (a person 5.5 m from a 640x360
    camera still covers several cells); `step`: of every step-th pixel of every
    step-th row (on 1280x720 0.36 ms with 4, against 0.96 with 1)."""
    height, width = image.shape[:2]
    small = cv2.resize(image[::step, ::step], (max(1, width // CELL), max(1, height // CELL)),
                       interpolation=cv2.INTER_AREA)
    return small.astype(np.float32)


def still(view: np.ndarray, before: np.ndarray, change: float) -> bool:
    """No cell of the thumbnail changed by more than `change` grey levels."""
    return view.shape == before.shape and float(np.max(np.abs(view - before))) <= change


class ChangedRegions:
    """The cells of the newest frame's thumbnail that differ by more than `change`
    grey levels (any channel) from what they held when a look last covered them, and
    of given regions the one most of whose cells did so: where someone may have come
    since the scan last looked, but those a look left out for a while (`looked`'s
    `rest`). The first frame, or one of another size, is taken as looked at
    everywhere."""

    def __init__(self, change: float, least_cells: int):
        self.change, self.least_cells = change, least_cells
        self.reset()

    def reset(self) -> None:
        self.now: Optional[np.ndarray] = None    # the newest frame's thumbnail
        self.seen: Optional[np.ndarray] = None   # each cell as last looked at
        self.scale = (1.0, 1.0)                  # image pixels a cell, x and y
        self.frame = 0                           # frames seen
        self.resting: Optional[np.ndarray] = None   # each cell's last frame left out

    def see(self, image: np.ndarray) -> None:
        """The newest frame (BGR, as check_image passes it)."""
        self.now = thumbnail(image, SEE_STEP)
        rows, cols = self.now.shape[:2]
        self.scale = (image.shape[1] / cols, image.shape[0] / rows)
        self.frame += 1
        if self.seen is None or self.seen.shape != self.now.shape:
            self.seen = self.now.copy()
            self.resting = np.zeros((rows, cols), np.int64)

    def cells(self, region: Region) -> tuple:
        """The thumbnail's rows and columns whose centres lie in `region`."""
        sx, sy = self.scale
        rows, cols = self.now.shape[:2]
        half = region.side / 2.0
        c0, c1 = np.ceil((region.cx - half) / sx - 0.5), np.floor((region.cx + half) / sx - 0.5)
        r0, r1 = np.ceil((region.cy - half) / sy - 0.5), np.floor((region.cy + half) / sy - 0.5)
        return (slice(int(max(r0, 0)), int(min(r1, rows - 1)) + 1),
                slice(int(max(c0, 0)), int(min(c1, cols - 1)) + 1))

    def looked(self, region: Region, rest: int = 0) -> None:
        """A look covered `region`: its cells are as seen now, and no change for the
        next `rest` frames."""
        if self.now is not None:
            rows, cols = self.cells(region)
            self.seen[rows, cols] = self.now[rows, cols]
            if rest:
                self.resting[rows, cols] = self.frame + rest

    def most_changed(self, regions: Sequence[Region], skip: Sequence[Region] = ()
                     ) -> Optional[int]:
        """Of `regions`, the index of the one with the largest share of changed cells
        (cells in `skip`, tracked people's crops, left out), where at least
        `least_cells` changed; None where none has."""
        if self.now is None:
            return None
        changed = ((np.max(np.abs(self.now - self.seen), axis=2) > self.change)
                   & (self.resting < self.frame))
        for region in skip:
            changed[self.cells(region)] = False
        best, best_share = None, 0.0
        for i, region in enumerate(regions):
            inside = changed[self.cells(region)]
            count = int(np.count_nonzero(inside))
            if count >= self.least_cells and count / inside.size > best_share:
                best, best_share = i, count / inside.size
        return best
