"""Starting a node: init, build it, spin; a clear fatal line for what stops it."""
from __future__ import annotations

from typing import Callable, Tuple, Type

import rospy

from ..threads import limit_library_threads
from .params import ParamError

# rospy's recv size for an image subscription. The usual advice is more than a whole
# image (rospy's default is 64 KiB), so that a backlog behind a slow callback is read,
# and dropped, in one recv; but rospy allocates the whole size for every recv: at 16 MiB
# a 1280x720 image took 5.6 ms of CPU to receive, at 1 MiB 3.7 (bench/bench_receive.py).
# These nodes' callbacks only hand each message to a worker, so no backlog builds.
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
