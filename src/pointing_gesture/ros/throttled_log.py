"""Throttled logging per kind of message, so one recurring problem does not hide
another (rospy's *_throttle throttles per call site, whatever the text)."""
from __future__ import annotations

import re
import time

import rospy

_NUMBERS = re.compile(r"[-+]?\d[\d.e+-]*")


class ThrottledLog:
    def __init__(self, prefix: str, period: float = 5.0):
        self.prefix = prefix
        self.period = period
        self.last = {}

    def _emit(self, log, text: str) -> None:
        key = (log, _NUMBERS.sub("#", text))  # same wording, other numbers: same kind
        now = time.monotonic()
        if now - self.last.get(key, -float("inf")) >= self.period:
            self.last[key] = now
            log("%s: %s" % (self.prefix, text))

    def info(self, text: str) -> None:
        self._emit(rospy.loginfo, text)

    def warn(self, text: str) -> None:
        self._emit(rospy.logwarn, text)

    def error(self, text: str) -> None:
        self._emit(rospy.logerr, text)
