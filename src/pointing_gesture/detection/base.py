"""What every detector backend shares: the interface, square regions of an image
resampled to a model's input, SSD anchors, and non-maximum suppression."""
from __future__ import annotations

import math
import os
from dataclasses import dataclass
from typing import List, Sequence, Tuple

import cv2
import numpy as np

from ..boxes import Detection


class ModelError(RuntimeError):
    """A model file that is missing or is not a usable model."""


class Detector:
    """Finds hands and faces in one BGR image. `hints` are the tracker's predicted
    boxes for this frame, which a backend may use to look closer (crops);
    `hands_known`: every tracked person's hands come from elsewhere this frame (the
    body stage), so a backend may look for hands less often."""

    def detect(self, image: np.ndarray, hints: Sequence[Detection] = (),
               hands_known: bool = False) -> List[Detection]:
        raise NotImplementedError

    def reset(self) -> None:
        """Forget per-stream state (a new camera stream starts)."""

    def is_hand(self, detection: Detection) -> bool:
        """A second opinion on a hand of the last frame's detections, asked only where
        it matters (before a hand track is born): True unless the backend has a closer
        look that says no."""
        return True

    def is_sure_hand(self, detection: Detection) -> bool:
        """Whether that closer look is sure enough of a hand that its track need not
        wait for more matches: False unless the backend says so."""
        return False


def check_image(image) -> np.ndarray:
    image = np.asarray(image)
    if image.ndim != 3 or image.shape[2] != 3 or image.dtype != np.uint8:
        raise ValueError("expected an 8-bit, 3-channel BGR image, got %s %s"
                         % (image.dtype, image.shape))
    if min(image.shape[:2]) < 16:
        raise ValueError("image %dx%d is too small to detect anything"
                         % (image.shape[1], image.shape[0]))
    return image


@dataclass(frozen=True)
class Region:
    """A square of the image (centre and side, pixels), possibly reaching outside it."""

    cx: float
    cy: float
    side: float

    @classmethod
    def whole(cls, width: int, height: int) -> "Region":
        """The letterbox square around the whole image."""
        return cls((width - 1) / 2.0, (height - 1) / 2.0, float(max(width, height)))

    def sample(self, image: np.ndarray, size: int, fill: int = 0) -> np.ndarray:
        """The region resampled to size x size (outside the image: `fill` grey), as
        the letterboxing of the models' own pipelines does."""
        scale = size / self.side
        x0 = self.cx - self.side / 2.0   # the region's left and top edges, in the
        y0 = self.cy - self.side / 2.0   # pixel-centre coordinates of image_geometry
        # Edge-aligned: patch pixel j covers image x in [x0 + j / scale, x0 + (j + 1) / scale].
        m = np.array([[scale, 0.0, -x0 * scale - 0.5], [0.0, scale, -y0 * scale - 0.5]])
        interpolation = cv2.INTER_AREA if scale < 1 else cv2.INTER_LINEAR
        return cv2.warpAffine(image, m, (size, size), flags=interpolation,
                              borderMode=cv2.BORDER_CONSTANT, borderValue=(fill, fill, fill))

    def to_image(self, boxes: np.ndarray) -> np.ndarray:
        """Boxes (N, 4: cx, cy, w, h, then any keypoints as x, y pairs) normalised to
        the region, in image pixels."""
        out = np.empty_like(boxes)
        left, top = self.cx - self.side / 2.0, self.cy - self.side / 2.0
        out[:, 0::2] = left + boxes[:, 0::2] * self.side
        out[:, 1::2] = top + boxes[:, 1::2] * self.side
        out[:, 2:4] = boxes[:, 2:4] * self.side
        return out


@dataclass(frozen=True)
class SsdSpec:
    """mediapipe's SsdAnchorsCalculator and TensorsToDetectionsCalculator options."""

    input_size: int
    strides: Tuple[int, ...]
    min_scale: float = 0.1484375
    max_scale: float = 0.75
    interpolated_scale_aspect_ratio: float = 1.0
    num_coords: int = 16


def ssd_anchor_centres(spec: SsdSpec) -> np.ndarray:
    """Anchor centres (N, 2), normalised, in the models' order. All these models use
    fixed-size anchors, so only the centres matter."""
    centres = []
    layer = 0
    while layer < len(spec.strides):
        same = layer
        per_cell = 0
        while same < len(spec.strides) and spec.strides[same] == spec.strides[layer]:
            per_cell += 1 + (1 if spec.interpolated_scale_aspect_ratio > 0 else 0)
            same += 1
        cells = int(math.ceil(spec.input_size / spec.strides[layer]))
        ys, xs = np.meshgrid(np.arange(cells), np.arange(cells), indexing="ij")
        grid = np.stack(((xs + 0.5) / cells, (ys + 0.5) / cells), axis=-1).reshape(-1, 2)
        centres.append(np.repeat(grid, per_cell, axis=0))
        layer = same
    return np.concatenate(centres).astype(np.float32)


def model_input(patch: np.ndarray, low: float, high: float) -> np.ndarray:
    """A BGR uint8 patch as the [1, 3, S, S] RGB float input of a model that takes
    values in [low, high]."""
    # One OpenCV call (channel swap, layout, scaling): 0.17 against 0.28 ms in numpy.
    scale = (high - low) / 255.0
    mean = -low / scale
    return cv2.dnn.blobFromImage(patch, scale, None, (mean, mean, mean), swapRB=True,
                                 crop=False)


def iou_one_to_many(box: np.ndarray, boxes: np.ndarray) -> np.ndarray:
    x0 = np.maximum(box[0] - box[2] / 2, boxes[:, 0] - boxes[:, 2] / 2)
    y0 = np.maximum(box[1] - box[3] / 2, boxes[:, 1] - boxes[:, 3] / 2)
    x1 = np.minimum(box[0] + box[2] / 2, boxes[:, 0] + boxes[:, 2] / 2)
    y1 = np.minimum(box[1] + box[3] / 2, boxes[:, 1] + boxes[:, 3] / 2)
    inter = np.clip(x1 - x0, 0, None) * np.clip(y1 - y0, 0, None)
    union = box[2] * box[3] + boxes[:, 2] * boxes[:, 3] - inter
    return inter / np.maximum(union, 1e-12)


def nms(boxes: np.ndarray, scores: np.ndarray, iou_threshold: float,
        weighted: bool = False):
    """Non-maximum suppression of (N, 4: cx, cy, w, h) boxes. Weighted (mediapipe's
    WEIGHTED): each kept box is the score-weighted mean of the boxes it suppresses.
    Returns (boxes, scores) of the kept ones, best first."""
    order = np.argsort(-scores)
    boxes, scores = boxes[order], scores[order]
    kept_boxes, kept_scores = [], []
    alive = np.ones(len(scores), dtype=bool)
    for i in range(len(scores)):
        if not alive[i]:
            continue
        overlap = alive & (iou_one_to_many(boxes[i], boxes) > iou_threshold)
        overlap[i] = True
        if weighted:
            w = scores[overlap]
            kept_boxes.append((boxes[overlap] * w[:, None]).sum(axis=0) / w.sum())
        else:
            kept_boxes.append(boxes[i])
        kept_scores.append(scores[i])
        alive &= ~overlap
    if not kept_boxes:
        return np.zeros((0, 4)), np.zeros(0)
    return np.array(kept_boxes), np.array(kept_scores)


def onnx_session(path: str, threads: int = 2):
    """An onnxruntime CPU session that does not spin its threads between runs (two
    sessions run back to back would otherwise halve each other's speed)."""
    import onnxruntime as ort

    if not os.path.isfile(path):
        raise ModelError("model file %s does not exist (run `make models`?)" % path)
    options = ort.SessionOptions()
    options.intra_op_num_threads = int(threads)
    options.inter_op_num_threads = 1
    options.add_session_config_entry("session.intra_op.allow_spinning", "0")
    options.log_severity_level = 3
    try:
        return ort.InferenceSession(path, options, providers=["CPUExecutionProvider"])
    except Exception as why:  # onnxruntime raises its own types for a bad file
        raise ModelError("%s is not a usable ONNX model: %s" % (path, why)) from why
