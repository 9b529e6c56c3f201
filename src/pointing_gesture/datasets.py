"""Readers for the labelled real RGB-D frames in ../shared/testdata (never copied into
the repository) and the hand-drawn boxes of test/fixtures/d435_boxes.yaml."""
from __future__ import annotations

import json
import os
from dataclasses import dataclass
from typing import Dict, List, Tuple

import numpy as np
import yaml

from .camera import PinholeCamera
from .boxes import FACE, HAND, Box, Detection
from .keypoints import DepthImage


def paste_centred(image: np.ndarray, width: int, height: int) -> Tuple[np.ndarray, int, int]:
    """`image` at the centre of a zero (black, no depth) canvas of width x height, and
    the column and row of its top-left corner there."""
    x0, y0 = (width - image.shape[1]) // 2, (height - image.shape[0]) // 2
    canvas = np.zeros((height, width) + image.shape[2:], image.dtype)
    canvas[y0:y0 + image.shape[0], x0:x0 + image.shape[1]] = image
    return canvas, x0, y0


# D435 colour streams: width, height and horizontal focal length in pixels.
D435_STREAMS = {"1280x720": (1280, 720, 910.0), "640x480": (640, 480, 615.0),
                "640x360": (640, 360, 455.0)}


@dataclass(frozen=True)
class StreamCanvas:
    """Where a recorded frame goes to look as a D435 `stream` would show the same scene
    from the same place: scaled by the stream's focal length over the recording's and
    put at the centre of a canvas of the stream's size (black around; depth 0 there,
    no reading), with the camera that goes with it."""

    camera: PinholeCamera          # the canvas's camera
    scale: float
    x0: int
    y0: int
    width: int                     # of the scaled frame on the canvas
    height: int

    @classmethod
    def of(cls, recorded: PinholeCamera, stream: str) -> "StreamCanvas":
        if stream not in D435_STREAMS:
            raise ValueError("unknown stream %r (have %s)" % (stream, sorted(D435_STREAMS)))
        width, height, focal = D435_STREAMS[stream]
        scale = focal / recorded.fx
        w, h = int(round(recorded.width * scale)), int(round(recorded.height * scale))
        if w > width or h > height:
            raise ValueError("a %dx%d recording does not fit the %s stream's canvas"
                             % (recorded.width, recorded.height, stream))
        x0, y0 = (width - w) // 2, (height - h) // 2
        camera = PinholeCamera(recorded.fx * scale, recorded.fy * scale,
                               (recorded.cx + 0.5) * scale - 0.5 + x0,
                               (recorded.cy + 0.5) * scale - 0.5 + y0, width, height)
        return cls(camera, scale, x0, y0, w, h)

    def place(self, image: np.ndarray, depth: bool = False) -> np.ndarray:
        """The recorded colour (or registered depth: nearest, never blended) image on
        the canvas."""
        import cv2

        small = cv2.resize(image, (self.width, self.height),
                           interpolation=cv2.INTER_NEAREST if depth else cv2.INTER_AREA)
        return paste_centred(small, self.camera.width, self.camera.height)[0]


@dataclass
class LabelledFrame:
    name: str
    label: Dict[str, str]          # labels.json entry: state, and arm/side when pointing
    depth: DepthImage
    detections: List[Detection]    # the hand-drawn boxes: face (track 1), hands (2, 3)


def d435_camera(folder: str) -> PinholeCamera:
    """The colour camera of a d435_* folder; its intrinsic matrix is stored column-major."""
    with open(os.path.join(folder, "cam_params_realsense.json")) as f:
        params = json.load(f)
    k = np.array(params["intrinsic_matrix"], dtype=float).reshape(3, 3).T
    return PinholeCamera.from_matrices(k.reshape(-1), [0.0] * 12, params["width"],
                                       params["height"])


def load_d435_pointing(folder: str, boxes_path: str) -> List[LabelledFrame]:
    """Every frame of d435_pointing that has hand-drawn boxes, in name order."""
    import cv2

    with open(os.path.join(folder, "labels.json")) as f:
        labels = json.load(f)["frames"]
    with open(boxes_path) as f:
        drawn = yaml.safe_load(f)["d435_pointing"]["frames"]
    frames = []
    for name, boxes in sorted(drawn.items()):
        depth = cv2.imread(os.path.join(folder, "depth", name + ".png"), cv2.IMREAD_UNCHANGED)
        if depth is None:
            raise OSError("cannot read %s" % os.path.join(folder, "depth", name + ".png"))
        dets = [Detection(FACE, Box.from_corners(*boxes["face"]), 1.0, 1)]
        dets += [Detection(HAND, Box.from_corners(*b), 1.0, 2 + i)
                 for i, b in enumerate(boxes["hands"].values())]
        frames.append(LabelledFrame(name, labels[name], DepthImage.from_array(depth, "16UC1"),
                                    dets))
    return frames
