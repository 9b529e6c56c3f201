"""Readers for the labelled real RGB-D frames in ../shared/testdata (never copied into
the repository) and the hand-drawn boxes of test/fixtures/d435_boxes.yaml."""
from __future__ import annotations

import json
import os
from dataclasses import dataclass
from typing import Dict, List

import numpy as np
import yaml

from .camera import PinholeCamera
from .boxes import FACE, HAND, Box, Detection
from .keypoints import DepthImage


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
