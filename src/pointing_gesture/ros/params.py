"""Private parameters (~name) into the core's option objects."""
from __future__ import annotations

import dataclasses
import math
from typing import Any, Dict

import rospy

from ..gesture import PointingOptions
from ..keypoints import KeypointOptions


def _fields_from_params(cls, renames: Dict[str, str] = None) -> Dict[str, Any]:
    """Each field of dataclass `cls` read from ~field (default: the field's default),
    cast to the default's type so a YAML int where a float is meant still works."""
    renames = renames or {}
    values = {}
    for f in dataclasses.fields(cls):
        if f.default is dataclasses.MISSING:
            continue
        name = renames.get(f.name, f.name)
        value = rospy.get_param("~" + name, f.default)
        values[f.name] = type(f.default)(value)
    return values


def keypoint_options() -> KeypointOptions:
    return KeypointOptions(**_fields_from_params(KeypointOptions))


def pointing_options() -> PointingOptions:
    values = _fields_from_params(PointingOptions, {"max_depression": "max_depression_deg"})
    # Angles are degrees on the parameter server, radians in the core.
    if rospy.has_param("~max_depression_deg"):
        values["max_depression"] = math.radians(float(rospy.get_param("~max_depression_deg")))
    return PointingOptions(keypoints=keypoint_options(), **values)
