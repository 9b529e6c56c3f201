"""A detector and the tracker bank together: what the detector node runs per frame."""
from __future__ import annotations

import dataclasses
from typing import Any, Dict, List, Optional

import numpy as np

from ..detections import Detection
from ..tracking import TrackerBank, TrackerOptions
from .base import Detector, ModelError
from .mediapipe import MediapipeDetector, MediapipeOptions
from .yolo import YoloDetector, YoloOptions

BACKENDS = {"mediapipe": (MediapipeDetector, MediapipeOptions),
            "yolo": (YoloDetector, YoloOptions)}


def make_detector(backend: str, settings: Dict[str, Any]) -> Detector:
    """A backend from a flat settings dict (parameter names = option fields); settings
    that belong to no option of the backend are ignored (tracker settings, say)."""
    if backend not in BACKENDS:
        raise ModelError("backend must be one of %s, not %r" % (sorted(BACKENDS), backend))
    cls, options_cls = BACKENDS[backend]
    fields = {f.name: f for f in dataclasses.fields(options_cls)}
    values = {}
    for name, value in settings.items():
        if name in fields:
            default = fields[name].default
            values[name] = tuple(value) if isinstance(default, tuple) else type(default)(value)
    return cls(options_cls(**values))


class DetectionPipeline:
    def __init__(self, detector: Detector, tracker: Optional[TrackerBank] = None):
        self.detector = detector
        self.tracker = tracker
        self.hints: List[Detection] = []

    @classmethod
    def from_settings(cls, backend: str, settings: Dict[str, Any], track: bool = True
                      ) -> "DetectionPipeline":
        tracker = None
        if track:
            names = {f.name for f in dataclasses.fields(TrackerOptions)}
            tracker = TrackerBank(TrackerOptions(**{k: v for k, v in settings.items()
                                                    if k in names}))
        return cls(make_detector(backend, settings), tracker)

    def reset(self) -> None:
        """Forget every track and the detector's schedule (a new stream, time going
        back)."""
        self.detector.reset()
        self.hints = []
        if self.tracker is not None:
            self.tracker = TrackerBank(self.tracker.options)

    def process(self, image: np.ndarray, stamp: float) -> List[Detection]:
        """This frame's detections: tracked (smoothed, with ids) when tracking."""
        found = self.detector.detect(image, self.hints)
        if self.tracker is None:
            return found
        tracks = self.tracker.update(found, stamp)
        # Look closer where anything is tracked, born or not, so newcomers are born fast.
        self.hints = self.tracker.live()
        return tracks
