"""config/*.yaml and the option classes' defaults say the same, so a node started
without the YAML behaves as documented."""
import dataclasses
import math
import os

import pytest
import yaml

from conftest import REPO
from pointing_gesture.behaviour import BehaviourOptions, WindowOptions
from pointing_gesture.gesture import PointingOptions
from pointing_gesture.keypoints import KeypointOptions
from pointing_gesture.tracking import TrackerOptions


def load(name):
    with open(os.path.join(REPO, "config", name)) as f:
        return yaml.safe_load(f)


def check(values, cls, skip=()):
    for f in dataclasses.fields(cls):
        if f.default is dataclasses.MISSING or f.name in skip or f.name not in values:
            continue
        assert values[f.name] == pytest.approx(f.default) if isinstance(f.default, float) \
            else values[f.name] == f.default, f.name


def test_pointing_yaml():
    values = load("pointing.yaml")
    check(values, KeypointOptions)
    check(values, PointingOptions, skip=("max_depression",))
    assert math.radians(values["max_depression_deg"]) == pytest.approx(
        PointingOptions.max_depression)


def test_behaviour_yaml():
    values = load("behaviour.yaml")
    check(values, WindowOptions)
    check(values, BehaviourOptions)


def test_detector_yaml():
    pytest.importorskip("filterpy")
    pytest.importorskip("onnxruntime")
    from pointing_gesture.detection.mediapipe import MediapipeOptions
    from pointing_gesture.detection.yolo import YoloOptions

    values = load("detector.yaml")
    check(values, MediapipeOptions, skip=("models_dir",))
    check(values, YoloOptions, skip=("model", "class_labels"))
    assert tuple(values["class_labels"]) == YoloOptions().class_labels
    check(values, TrackerOptions)
    from pointing_gesture.detection.body import BodyOptions

    assert {f.name for f in dataclasses.fields(BodyOptions)} <= set(values)
    check(values, BodyOptions)
