"""Detector recall on the labelled real frames, at the real size and shrunk onto a
640x480 canvas to stand for a person farther away (the seated man is 2.15 m away,
so a shrink by f stands for about 2.15 f metres)."""
from __future__ import annotations

import json
import os
import time
from dataclasses import dataclass, field
from typing import Callable, Dict, Iterator, List, Optional, Tuple

import cv2
import numpy as np
import yaml

from ..boxes import FACE, HAND, Box, Detection
from .base import Detector
from .body import BodyOptions, BodyTracker
from .pipeline import DetectionPipeline
from ..tracking import TrackerBank

SEATED_DISTANCE = 2.15  # metres, d435_pointing


def shrink(image: np.ndarray, factor: float):
    """The image shrunk by `factor`, pasted at the centre of a black canvas of the
    same size; returns it and the (scale, dx, dy) that maps original pixels to it."""
    if factor == 1.0:
        return image, (1.0, 0.0, 0.0)
    h, w = image.shape[:2]
    small = cv2.resize(image, (int(round(w / factor)), int(round(h / factor))),
                       interpolation=cv2.INTER_AREA)
    canvas = np.zeros_like(image)
    y0, x0 = (h - small.shape[0]) // 2, (w - small.shape[1]) // 2
    canvas[y0:y0 + small.shape[0], x0:x0 + small.shape[1]] = small
    return canvas, (1.0 / factor, float(x0), float(y0))


def moved(box: Box, transform) -> Box:
    s, dx, dy = transform
    return Box((box.cx + 0.5) * s - 0.5 + dx, (box.cy + 0.5) * s - 0.5 + dy,
               box.width * s, box.height * s)


def found(truth: Box, detections: List[Detection], label: int) -> bool:
    """A detection of `label` whose centre falls inside the truth box."""
    return any(d.label == label and abs(d.box.cx - truth.cx) <= truth.width / 2
               and abs(d.box.cy - truth.cy) <= truth.height / 2 for d in detections)


def play(detector: Detector, image: np.ndarray, frames: int,
         body: Optional[BodyTracker] = None) -> Iterator[Tuple[List[Detection], list]]:
    """(detections, body landmarks the frame used) for each of `frames` frames of the
    same image at 30 Hz, as when a person holds a pose in front of the camera. With a
    body stage, as the detector node runs it: at its rate from the first frame, each
    result used from the frame after the one it was read from (it runs beside the
    detector)."""
    detector.reset()
    if body is not None:
        body.reset()
    options = body.options if body is not None else BodyOptions()
    pipeline = DetectionPipeline(detector, TrackerBank(), options)
    every = max(1, int(round(30.0 / options.body_rate)))
    bodies: list = []
    for i in range(frames):
        used = bodies
        yield pipeline.process(image, i / 30.0, used), used
        if body is not None and i % every == 0:
            bodies = body.update(image, i / 30.0)


def stream(detector: Detector, image: np.ndarray, frames: int,
           body: Optional[BodyTracker] = None) -> List[Detection]:
    """What the tracking pipeline reports after `frames` frames of the same image."""
    out: List[Detection] = []
    for detections, _ in play(detector, image, frames, body):
        out = detections
    return out


@dataclass
class Recall:
    factor: float
    frames: int = 0
    faces: int = 0
    pointing: int = 0
    fists: int = 0
    false_hands: int = 0
    both_faces_frames: int = 0
    both_faces: int = 0
    times: List[float] = field(default_factory=list)

    @property
    def distance(self) -> float:
        return SEATED_DISTANCE * self.factor

    def row(self) -> Dict[str, float]:
        return {"factor": self.factor, "distance": self.distance,
                "face_recall": self.faces / max(self.frames, 1),
                "fist_recall": self.fists / max(self.pointing, 1),
                "false_hands_per_frame": self.false_hands / max(self.frames, 1),
                "two_faces": self.both_faces / max(self.both_faces_frames, 1)}


def evaluate(detector_factory: Callable[[], Detector], testdata: str, boxes_path: str,
             factor: float, frames: int = 6, body: Optional[BodyTracker] = None) -> Recall:
    """Face recall and pointing-fist recall on d435_pointing, two-face recall on
    d435_two_people, and false hands per frame, at one shrink factor."""
    with open(boxes_path) as f:
        drawn = yaml.safe_load(f)
    result = Recall(factor)
    folder = os.path.join(testdata, "d435_pointing")
    with open(os.path.join(folder, "labels.json")) as f:
        labels = json.load(f)["frames"]
    for name, boxes in sorted(drawn["d435_pointing"]["frames"].items()):
        image, transform = shrink(cv2.imread(os.path.join(folder, "color", name + ".png")), factor)
        t0 = time.perf_counter()
        out = stream(detector_factory(), image, frames, body)
        result.times.append((time.perf_counter() - t0) / frames)
        hands = {k: moved(Box.from_corners(*v), transform) for k, v in boxes["hands"].items()}
        result.frames += 1
        result.faces += found(moved(Box.from_corners(*boxes["face"]), transform), out, FACE)
        if labels[name]["state"] == "pointing":
            result.pointing += 1
            result.fists += found(hands[labels[name]["arm"]], out, HAND)
        result.false_hands += sum(
            1 for d in out if d.label == HAND and not any(found(t, [d], HAND)
                                                           for t in hands.values()))
    folder = os.path.join(testdata, "d435_two_people")
    for name, boxes in sorted(drawn["d435_two_people"]["frames"].items()):
        faces = [Box.from_corners(*b) for b in boxes["faces"].values() if b]
        if len(faces) < 2:
            continue
        image, transform = shrink(cv2.imread(os.path.join(folder, "color", name + ".png")), factor)
        out = stream(detector_factory(), image, frames, body)
        result.both_faces_frames += 1
        result.both_faces += all(found(moved(b, transform), out, FACE) for b in faces)
    return result
