"""config/*.yaml and the option classes' defaults say the same, so a node started
without the YAML behaves as documented."""
import dataclasses
import math
import os
import re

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


def readme_parameters(node):
    """The README's parameter table of a node's section: {name: default}."""
    with open(os.path.join(REPO, "README.md")) as f:
        readme = f.read()
    start = readme.index("### `%s`" % node)
    section = readme[start:readme.index("\n### ", start + 4)]
    table = section[section.index("**Parameters**"):]
    rows = re.findall(r"^\| `(\w+)` \| `([^`]*)` \|", table, re.MULTILINE)
    names = [name for name, _ in rows]
    assert len(names) == len(set(names)), "a parameter listed twice"
    return {name: yaml.safe_load(default) for name, default in rows}


@pytest.mark.parametrize("node", ["detector", "pointing", "behaviour"])
def test_readme_lists_every_parameter_with_its_default(node):
    """Each node's README table names every key of its YAML, and no other, with the
    YAML's default: a parameter added, removed or changed without its documentation
    fails here."""
    values = load("%s.yaml" % node)
    documented = readme_parameters("%s_node" % node)
    assert set(documented) - set(values) == set(), "documented, not in the YAML"
    assert set(values) - set(documented) == set(), "in the YAML, not documented"
    for name, value in values.items():
        assert documented[name] == value, name
