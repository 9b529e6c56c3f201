"""A generic YOLO ONNX backend, for a user who brings a hands-and-faces model of their
own (as the paper's lab trained one). Reads the two common output layouts:

- YOLOv5: [1, N, 5 + C] rows of cx, cy, w, h, objectness, C class scores;
- YOLOv8 / YOLO11: [1, 4 + C, N] columns of cx, cy, w, h, C class scores;

boxes in input pixels of the letterboxed square. `class_labels` maps class indices to
"hand", "face" or "" (ignored).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import List, Sequence, Tuple

import numpy as np

from ..boxes import FACE, HAND, Box, Detection
from .base import Detector, ModelError, Region, check_image, nms, onnx_session

LABELS = {"hand": HAND, "face": FACE}


@dataclass(frozen=True)
class YoloOptions:
    model: str = ""
    layout: str = "auto"              # auto | v5 | v8
    class_labels: Tuple[str, ...] = field(default=("hand", "face"))
    score_threshold: float = 0.4
    yolo_nms_iou: float = 0.45
    pad_value: int = 114              # the letterbox grey of Ultralytics' exports
    threads: int = 2


def decode_yolo(output: np.ndarray, layout: str, n_classes: int) -> Tuple[np.ndarray, np.ndarray,
                                                                          np.ndarray]:
    """(boxes (N, 4) in input pixels, best class score (N), class index (N))."""
    out = np.asarray(output, dtype=np.float32)
    if out.ndim == 3:
        out = out[0]
    if out.ndim != 2:
        raise ModelError("YOLO output must be [1, rows, cols], got %s" % (output.shape,))
    if layout == "auto":
        v8, v5 = out.shape[0] == 4 + n_classes, out.shape[1] == 5 + n_classes
        if v8 != v5:
            layout = "v8" if v8 else "v5"
        else:  # both or neither fit: v8 puts its few values per box on the short axis
            layout = "v8" if out.shape[0] < out.shape[1] else "v5"
    if layout == "v8":
        rows = out.T
        if rows.shape[1] != 4 + n_classes:
            raise ModelError("v8 output has %d values per box, expected 4 + %d classes"
                             % (rows.shape[1], n_classes))
        class_scores = rows[:, 4:]
    elif layout == "v5":
        rows = out
        if rows.shape[1] != 5 + n_classes:
            raise ModelError("v5 output has %d values per box, expected 5 + %d classes"
                             % (rows.shape[1], n_classes))
        class_scores = rows[:, 5:] * rows[:, 4:5]
    else:
        raise ModelError("layout must be auto, v5 or v8, not %r" % layout)
    best = np.argmax(class_scores, axis=1)
    return rows[:, :4], class_scores[np.arange(len(rows)), best], best


class YoloDetector(Detector):
    def __init__(self, options: YoloOptions):
        unknown = [c for c in options.class_labels if c and c not in LABELS]
        if unknown:
            raise ModelError("class_labels may name hand, face or '' only, not %s" % unknown)
        self.options = options
        self.session = onnx_session(options.model, options.threads)
        shape = self.session.get_inputs()[0].shape
        if len(shape) != 4 or not isinstance(shape[2], int) or shape[2] != shape[3]:
            raise ModelError("%s: expected a square static input [1, 3, S, S], got %s"
                             % (options.model, shape))
        self.size = int(shape[2])
        self.input_name = self.session.get_inputs()[0].name

    def detect(self, image: np.ndarray, hints: Sequence[Detection] = (),
               hands_known: bool = False) -> List[Detection]:
        o = self.options
        image = check_image(image)
        region = Region.whole(image.shape[1], image.shape[0])
        patch = region.sample(image, self.size, o.pad_value)[:, :, ::-1]
        x = patch.transpose(2, 0, 1)[None].astype(np.float32) / 255.0
        output = self.session.run(None, {self.input_name: x})[0]
        boxes, scores, classes = decode_yolo(output, o.layout, len(o.class_labels))
        keep = scores >= o.score_threshold
        boxes = region.to_image(boxes[keep] / self.size)
        scores, classes = scores[keep], classes[keep]
        out = []
        for index, name in enumerate(o.class_labels):
            if not name:
                continue
            mine = classes == index
            for (cx, cy, w, h), score in zip(*nms(boxes[mine], scores[mine], o.yolo_nms_iou)):
                out.append(Detection(LABELS[name], Box(float(cx), float(cy), float(w), float(h)),
                                     float(score)))
        return out
