"""Starting a node: init, build it, spin; a clear fatal line for what stops it."""
from __future__ import annotations

from typing import Callable, Tuple, Type

import rospy

from ..threads import limit_library_threads
from .params import ParamError

# rospy's recv size on an image subscription. Its default (64 KiB) is the usual advice
# to raise past a whole image, so a slow callback's backlog is read and dropped in one
# recv; but each recv allocates the whole size, and at 16 MiB receiving a 1280x720
# image cost 3.6 ms of CPU against 1.1 ms at 1 MiB (a socketpair fed in 64 KiB pieces).
# These nodes' callbacks only hand the message on, so no backlog builds.
IMAGE_BUFF_SIZE = 2 ** 20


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
