"""The picture a user sees: rviz under Xvfb on the running demo shows the blue and
red ROI clusters, the arm, the ray to the floor, the target and the goal."""
import os
import shutil
import subprocess

import numpy as np
import pytest

cv2 = pytest.importorskip("cv2")
REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
needed = [t for t in ("rviz", "Xvfb", "xwd", "roslaunch") if shutil.which(t) is None]
pytestmark = pytest.mark.skipif(bool(needed) or not os.path.exists("/usr/bin/convert"),
                                reason="needs rviz, Xvfb, xwd, ImageMagick: %s" % needed)


def colour_count(view, rgb, tolerance):
    return int((np.abs(view - np.array(rgb)).max(axis=-1) <= tolerance).sum())


def test_screenshot_shows_clusters_and_markers(tmp_path):
    png = str(tmp_path / "rviz.png")
    done = subprocess.run([os.path.join(REPO, "scripts", "rviz_screenshot"), png],
                          capture_output=True, text=True, timeout=240)
    assert done.returncode == 0, done.stdout + done.stderr
    image = cv2.imread(png)
    assert image is not None and image.shape[:2] == (800, 1280)
    view = image[62:770, 364:1264, ::-1].astype(int)  # the 3D view, RGB
    # Flat-shaded cloud points keep their exact colours; lit markers vary, so a wider
    # tolerance for them.
    assert colour_count(view, (0, 0, 255), 30) > 100, "no blue (kept) cluster points"
    assert colour_count(view, (255, 0, 0), 30) > 100, "no red (rejected) cluster points"
    assert colour_count(view, (255, 204, 0), 40) > 40, "no yellow ray to the floor"
    assert colour_count(view, (25, 230, 25), 60) > 20, "no green arm arrow"
    assert colour_count(view, (25, 102, 255), 60) > 20, "no blue goal arrow"
    assert colour_count(view, (255, 77, 0), 90) > 20, "no orange target"
