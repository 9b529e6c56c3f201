"""ros/params.py: one reader for every node's private parameters."""
import pytest

pytest.importorskip("rospy")

from pointing_gesture.behaviour import BehaviourOptions, WindowOptions  # noqa: E402
from pointing_gesture.ros.params import ParamError, ParamReader, pointing_options  # noqa: E402


def test_values_are_cast_to_the_defaults_type_and_defaults_fill_in():
    r = ParamReader({"a": 1, "b": 2.0, "flag": True, "name": "x", "labels": ["hand", "face"]})
    assert r.get("a", 0.5) == 1.0 and isinstance(r.get("a", 0.5), float)
    assert r.get("b", 3) == 2 and isinstance(r.get("b", 3), int)
    assert r.get("flag", False) is True
    assert r.get("labels", ("",)) == ("hand", "face")
    assert r.get("missing", 7) == 7
    assert r.unused() == ["name"]


@pytest.mark.parametrize("value, default, words", [
    ("abc", 1.0, "must be a number, not 'abc'"),
    (2.5, 3, "must be an integer, not 2.5"),
    ("true", False, "must be true or false, not 'true'"),
    (1, False, "must be true or false, not 1"),
    (True, 1.0, "must be a number, not True"),
    (3, "x", "must be a string, not 3"),
    ("hand", ("",), "must be a list, not 'hand'"),
    (float("nan"), 1.0, "must be finite"),
])
def test_bad_values_get_the_same_wording(value, default, words):
    with pytest.raises(ParamError, match="bad parameter ~p: " + words.replace("(", r"\(")):
        ParamReader({"p": value}).get("p", default)


def test_options_are_built_and_validated():
    r = ParamReader({"window_size": 20, "cooldown": 1, "max_gap": 0.5})
    options = r.options(BehaviourOptions, window=r.options(WindowOptions))
    assert options.window.window_size == 20 and options.window.max_gap == 0.5
    assert options.cooldown == 1.0
    with pytest.raises(ParamError, match="bad parameters: window_size must be at least 2"):
        ParamReader({"window_size": 1}).options(WindowOptions)
    with pytest.raises(ParamError, match="~person_selection"):
        ParamReader({"person_selection": 3}).options(BehaviourOptions)


def test_a_misspelt_parameter_is_reported_with_the_likely_name():
    r = ParamReader({"min_extention": 0.5, "diagnostic_period": 2})
    pointing_options(r)
    assert r.unused() == ["min_extention"]   # diagnostic_period: diagnostic_updater's
    assert r.warn_unused("pointing_node") == ["min_extention"]


def test_required_and_choices():
    with pytest.raises(ParamError, match="bad parameter ~folder: must be set"):
        ParamReader({}).get("folder")
    assert ParamReader({"ground": "fixed"}).choice("ground", "tf", ("tf", "fixed")) == "fixed"
    with pytest.raises(ParamError, match="must be one of tf, fixed, not 'floor'"):
        ParamReader({"ground": "floor"}).choice("ground", "tf", ("tf", "fixed"))


def test_accepted_options_are_not_reported():
    from pointing_gesture.tracking import TrackerOptions
    r = ParamReader({"min_hits": 2})
    r.accept(TrackerOptions)
    assert r.unused() == []


def test_a_bad_value_of_an_accepted_option_is_still_refused():
    """The yolo backend's `threads` while the mediapipe backend runs: not read, but a
    value that could never be used stops the node as a read one would."""
    from pointing_gesture.detection.yolo import YoloOptions
    r = ParamReader({"threads": "two", "layout": "v8"})
    with pytest.raises(ParamError, match="~threads: must be an integer"):
        r.accept(YoloOptions)
    ParamReader({"threads": 1, "layout": "v8", "class_labels": ["hand"]}).accept(YoloOptions)
