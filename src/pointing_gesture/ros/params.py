"""Private parameters (~name) into typed, validated options: one reader for every node.

A node makes a `ParamReader`, which holds its whole private namespace; each value it
asks for is cast to its default's type (an int where a float is meant is fine, a
string where a number is meant is not) and a dataclass of options is built and
validated in one go. What no option asked for is reported, so a misspelt parameter
is never silently ignored. Every bad value raises `ParamError` with the same wording.
"""
from __future__ import annotations

import dataclasses
import difflib
import math
from typing import Any, Dict, Iterable, List, Optional

import rospy

from ..gesture import PointingOptions
from ..keypoints import KeypointOptions

REQUIRED = object()   # a parameter without a default
# Private parameters that libraries read for themselves.
LIBRARY_PARAMS = ("diagnostic_period",)


class ParamError(ValueError):
    """A private parameter with a value its node cannot use."""

    def __init__(self, name: str, problem: str):
        super().__init__("bad parameter ~%s: %s" % (name, problem) if name else
                         "bad parameters: %s" % problem)
        self.name = name


def _kind(default: Any) -> str:
    return {bool: "true or false", int: "an integer", float: "a number", str: "a string",
            tuple: "a list"}.get(type(default), type(default).__name__)


def coerce(name: str, value: Any, default: Any) -> Any:
    """`value` as the type of `default`, or ParamError."""
    problem = "must be %s, not %r" % (_kind(default), value)
    if isinstance(default, bool):
        if not isinstance(value, bool):
            raise ParamError(name, problem)
        return value
    if isinstance(default, (int, float)):
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ParamError(name, problem)
        if isinstance(default, int) and float(value) != int(value):
            raise ParamError(name, problem)
        cast = type(default)(value)
        if not math.isfinite(cast):
            raise ParamError(name, "must be finite, not %r" % value)
        return cast
    if isinstance(default, str):
        if not isinstance(value, str):
            raise ParamError(name, problem)
        return value
    if isinstance(default, tuple):
        if not isinstance(value, (list, tuple)):
            raise ParamError(name, problem)
        if default:
            return tuple(coerce(name, v, default[0]) for v in value)
        return tuple(value)
    return value


class ParamReader:
    def __init__(self, values: Optional[Dict[str, Any]] = None):
        self.values = dict(rospy.get_param("~", {}) if values is None else values)
        self.used = set(LIBRARY_PARAMS)

    def get(self, name: str, default: Any = REQUIRED) -> Any:
        """~name cast to the type of `default`; `default` where it is not set."""
        self.used.add(name)
        if name not in self.values:
            if default is REQUIRED:
                raise ParamError(name, "must be set")
            return default
        if default is REQUIRED:
            return self.values[name]
        return coerce(name, self.values[name], default)

    def choice(self, name: str, default: str, allowed: Iterable[str]) -> str:
        value = self.get(name, default)
        allowed = tuple(allowed)
        if value not in allowed:
            raise ParamError(name, "must be one of %s, not %r" % (", ".join(allowed), value))
        return value

    def fields(self, cls, skip: Iterable[str] = ()) -> Dict[str, Any]:
        """~field for each field of dataclass `cls` with a plain default."""
        values = {}
        for f in dataclasses.fields(cls):
            if f.default is dataclasses.MISSING or f.name in skip:
                continue
            values[f.name] = self.get(f.name, f.default)
        return values

    def options(self, cls, skip: Iterable[str] = (), **values: Any):
        """An instance of option dataclass `cls` from ~fields (and `values`), with
        its own validation's complaint as a ParamError."""
        read = self.fields(cls, skip)
        read.update(values)
        try:
            return cls(**read)
        except (ValueError, TypeError) as why:
            if isinstance(why, ParamError):
                raise
            raise ParamError("", str(why)) from why

    def accept(self, cls) -> None:
        """Counts `cls`'s fields as this node's even where it does not read them
        now (the options of another detector backend, say); a value set for one must
        still be of its type, so a bad one stops the node whichever backend runs."""
        for f in dataclasses.fields(cls):
            self.used.add(f.name)
            if f.name in self.values and f.default is not dataclasses.MISSING:
                coerce(f.name, self.values[f.name], f.default)

    def unused(self) -> List[str]:
        return sorted(set(self.values) - self.used)

    def warn_unused(self, node: str) -> List[str]:
        """A warning for each private parameter no option used; their names."""
        unknown = self.unused()
        for name in unknown:
            close = difflib.get_close_matches(name, sorted(self.used), n=1)
            rospy.logwarn("%s: parameter ~%s is not used by this node and is ignored%s"
                          % (node, name, " (did you mean ~%s?)" % close[0] if close else ""))
        return unknown


def pointing_options(reader: ParamReader) -> PointingOptions:
    # Degrees on the parameter server, radians in the core.
    default = math.degrees(PointingOptions.max_depression)
    max_depression = math.radians(reader.get("max_depression_deg", default))
    keypoints = reader.options(KeypointOptions)
    return reader.options(PointingOptions, skip=("max_depression",), keypoints=keypoints,
                          max_depression=max_depression)
