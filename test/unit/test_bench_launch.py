"""The benches' A/B launch file (bench/private_ros.launch_file): the chain's launch file
included with its arguments, then each detector_node parameter set over it."""
import os
import sys
import xml.etree.ElementTree as ElementTree

import pytest

from conftest import REPO

sys.path.insert(0, os.path.join(REPO, "bench"))
from private_ros import launch_file  # noqa: E402


def test_the_launch_file_includes_the_chain_then_sets_each_detector_parameter():
    path = launch_file("$(find pointing_gesture)/launch/pointing.launch",
                       ["new_face_square=false", "class_labels=[hand, face]", 'note=a "b" & c'],
                       {"folder": "/data/d435 pointing", "body": "true"}, prefix="test_")
    try:
        assert os.path.basename(path).startswith("test_") and path.endswith(".launch")
        root = ElementTree.parse(path).getroot()
    finally:
        os.remove(path)
    assert root.tag == "launch"
    include, *params = list(root)
    assert include.tag == "include"
    assert include.get("file") == "$(find pointing_gesture)/launch/pointing.launch"
    assert [(a.get("name"), a.get("value")) for a in include] == [
        ("body", "true"), ("folder", "/data/d435 pointing")]
    # After the include, so that they override what it loaded from config/*.yaml.
    assert [(p.tag, p.get("name"), p.get("value")) for p in params] == [
        ("param", "detector_node/new_face_square", "false"),
        ("param", "detector_node/class_labels", "[hand, face]"),
        ("param", "detector_node/note", 'a "b" & c')]


def test_the_launch_file_without_parameters_is_the_include_alone():
    path = launch_file("/somewhere/system.launch", [])
    try:
        root = ElementTree.parse(path).getroot()
    finally:
        os.remove(path)
    assert [child.tag for child in root] == ["include"] and list(root[0]) == []


@pytest.mark.parametrize("pair", ["new_face_square", "=false", ""])
def test_a_parameter_that_is_not_name_equals_value_stops_the_bench(pair):
    with pytest.raises(SystemExit, match="NAME=VALUE"):
        launch_file("/somewhere/system.launch", [pair])


def test_the_host_reference_times_the_shipped_palm_model():
    """bench_system's host reference: the palm model's median ms a run on one thread,
    a positive, finite time; a missing model is the detector's own error."""
    import math

    from pointing_gesture.detection.base import ModelError
    from private_ros import host_reference_ms

    models = os.path.join(REPO, ".models")
    if not os.path.isfile(os.path.join(models, "palm_detection_full.onnx")):
        pytest.skip("no .models (make models)")
    ms = host_reference_ms(models, runs=3)
    assert math.isfinite(ms) and 0.1 < ms < 1000.0
    with pytest.raises(ModelError, match="does not exist"):
        host_reference_ms(os.path.join(REPO, "no such folder"), runs=1)
