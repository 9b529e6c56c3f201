"""Unit tests run against the catkin devel space when it is sourced (so the
generated messages import), else straight from src/ for the pure-Python core."""
import os
import sys

try:
    import pointing_gesture  # noqa: F401
except ImportError:
    sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "src"))

import numpy as np
import pytest

from pointing_gesture.camera import PinholeCamera

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
TESTDATA = os.path.abspath(os.path.join(REPO, "..", "shared", "testdata"))


@pytest.fixture
def camera():
    """A D435-like colour camera at 640x480."""
    return PinholeCamera(615.0, 615.0, 320.0, 240.0, 640, 480)


@pytest.fixture
def rng():
    return np.random.default_rng(7)
