"""Private parameters (~name) into the core's option objects."""
from __future__ import annotations

import dataclasses
import math
from typing import Any, Dict, Iterable

import rospy

from ..gesture import PointingOptions
from ..keypoints import KeypointOptions


def fields_from_params(cls, skip: Iterable[str] = ()) -> Dict[str, Any]:
    """Each field of dataclass `cls` that has a plain default, read from ~field
    (default: the field's default) and cast to the default's type, so a YAML int
    where a float is meant still works."""
    values = {}
    for f in dataclasses.fields(cls):
        if f.default is dataclasses.MISSING or f.name in skip:
            continue
        values[f.name] = type(f.default)(rospy.get_param("~" + f.name, f.default))
    return values


def pointing_options() -> PointingOptions:
    values = fields_from_params(PointingOptions, skip=("max_depression",))
    # Degrees on the parameter server, radians in the core.
    default = math.degrees(PointingOptions.max_depression)
    values["max_depression"] = math.radians(float(rospy.get_param("~max_depression_deg", default)))
    return PointingOptions(keypoints=KeypointOptions(**fields_from_params(KeypointOptions)),
                           **values)
