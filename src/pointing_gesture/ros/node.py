"""Starting a node: init, build it, spin; a clear fatal line for what stops it."""
from __future__ import annotations

from typing import Callable, Tuple, Type

import rospy

from ..threads import limit_library_threads
from .params import ParamError


def run(name: str, make: Callable[[], object],
        fatal: Tuple[Type[BaseException], ...] = (ValueError, TypeError),
        reason: str = "bad parameter") -> None:
    rospy.init_node(name)
    limit_library_threads()
    try:
        make()
    except ParamError as why:
        rospy.logfatal("%s: %s" % (name, why))
        raise SystemExit(2) from None
    except fatal as why:
        rospy.logfatal("%s: %s: %s" % (name, reason, why))
        raise SystemExit(2) from None
    rospy.spin()
