"""Whether an image changed: thumbnails of cell means, compared with an earlier one
(numpy in, plain values out)."""
from __future__ import annotations

import cv2
import numpy as np

CELL = 20      # thumbnail cell side, pixels


def thumbnail(image: np.ndarray) -> np.ndarray:
    """The image shrunk CELL times by cell means (a person 5.5 m from a 640x360
    camera still covers several cells)."""
    height, width = image.shape[:2]
    small = cv2.resize(image, (max(1, width // CELL), max(1, height // CELL)),
                       interpolation=cv2.INTER_AREA)
    return small.astype(np.float32)


def still(view: np.ndarray, before: np.ndarray, change: float) -> bool:
    """No cell of the thumbnail changed by more than `change` grey levels."""
    return view.shape == before.shape and float(np.max(np.abs(view - before))) <= change
