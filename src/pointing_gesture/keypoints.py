"""3D keypoints from the registered depth inside a detection box.

The paper's two outlier filters: CoBB keeps the pixels in a circle of radius
``cobb_radius * min(w, h)`` at the box centre; DBSCAN clusters the ROI's depths and
keeps one cluster. The keypoint is the inliers' mean pixel with their mean, median or
closest depth, deprojected through the camera.

Ours, ``robust``, knows what it looks for. A pointing hand is the nearest compact
thing in its box: start from a low percentile of the box's depths, keep the depths
within a band around it, and move to their median until it settles. A face is read
from its inner part (a circle of ``face_radius`` of the box), whose depths' median,
refined the same way, ignores the background a jittered box takes in. Either way the
keypoint's pixel is the kept pixels' mean, not the box centre, so box jitter does not
move it.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Tuple

import numpy as np

from .camera import PinholeCamera
from .boxes import Box

OUTLIER_METHODS = ("cobb", "dbscan", "robust")
DEPTH_STATISTICS = ("mean", "median", "closest")
CLUSTER_CHOICES = ("largest", "closest")

# Depth encodings of sensor_msgs/Image a registered depth image comes in, and the
# metres per stored unit. 0 (and NaN for floats) means no data.
DEPTH_SCALES = {"16UC1": 0.001, "mono16": 0.001, "32FC1": 1.0}


class UnsupportedEncoding(ValueError):
    pass


class NoKeypoint(Exception):
    """No keypoint could be found in a box; the message says why."""


@dataclass(frozen=True)
class DepthImage:
    """A registered depth image in its sensor units (uint16 mm or float32 m)."""

    data: np.ndarray
    scale: float  # metres per unit

    @classmethod
    def from_array(cls, data: np.ndarray, encoding: str) -> "DepthImage":
        if encoding not in DEPTH_SCALES:
            raise UnsupportedEncoding(
                "depth encoding %r is not supported (use one of %s)"
                % (encoding, ", ".join(sorted(DEPTH_SCALES))))
        data = np.asarray(data)
        if data.ndim != 2 or data.size == 0:
            raise ValueError("depth image must be a non-empty single-channel 2-D array, "
                             "got shape %s"
                             % (data.shape,))
        return cls(data, DEPTH_SCALES[encoding])

    @property
    def width(self) -> int:
        return int(self.data.shape[1])

    @property
    def height(self) -> int:
        return int(self.data.shape[0])

    def metres(self, u0: int, u1: int, v0: int, v1: int) -> np.ndarray:
        """The window [v0:v1, u0:u1] in metres, NaN where there is no data."""
        window = self.data[v0:v1, u0:u1].astype(np.float32) * np.float32(self.scale)
        window[~(window > 0)] = np.nan  # 0, negative and NaN are all "no data"
        return window


@dataclass(frozen=True)
class KeypointOptions:
    outlier_rejection: str = "cobb"
    depth_statistic: str = "median"
    cobb_radius: float = 0.35        # fraction of min(box width, height)
    dbscan_eps: float = 0.05         # metres
    dbscan_min_samples: int = 10
    dbscan_cluster: str = "largest"  # or "closest"
    min_points: int = 5              # fewer inliers than this: no keypoint
    min_depth: float = 0.2           # metres; depths outside [min, max] are no data
    max_depth: float = 10.0
    # robust only
    hand_percentile: float = 20.0    # where the nearest compact thing starts
    band: float = 0.08               # metres either side of the kept depths' median
    face_radius: float = 0.25        # fraction of min(box width, height)

    def __post_init__(self):
        if self.outlier_rejection not in OUTLIER_METHODS:
            raise ValueError("outlier_rejection must be one of %s, not %r"
                             % (OUTLIER_METHODS, self.outlier_rejection))
        if self.depth_statistic not in DEPTH_STATISTICS:
            raise ValueError("depth_statistic must be one of %s, not %r"
                             % (DEPTH_STATISTICS, self.depth_statistic))
        if self.dbscan_cluster not in CLUSTER_CHOICES:
            raise ValueError("dbscan_cluster must be one of %s, not %r"
                             % (CLUSTER_CHOICES, self.dbscan_cluster))
        if not (0.0 < self.cobb_radius <= 1.0 and 0.0 < self.face_radius <= 1.0):
            raise ValueError("cobb_radius and face_radius must be in (0, 1]")
        if not (0.0 <= self.hand_percentile <= 100.0 and self.band > 0):
            raise ValueError("hand_percentile must be in [0, 100] and band positive")
        if self.dbscan_eps <= 0 or self.dbscan_min_samples < 1 or self.min_points < 1:
            raise ValueError("dbscan_eps, dbscan_min_samples and min_points must be positive")
        if not 0.0 <= self.min_depth < self.max_depth:
            raise ValueError("need 0 <= min_depth < max_depth")

    @property
    def method(self) -> str:
        return "%s/%s" % (self.outlier_rejection, self.depth_statistic)


@dataclass(frozen=True)
class RoiPoints:
    """The valid depth pixels of one box, and which of them the filter kept."""

    u: np.ndarray        # pixel columns (depth image)
    v: np.ndarray        # pixel rows
    z: np.ndarray        # depth, metres
    inliers: np.ndarray  # bool mask


@dataclass(frozen=True)
class Keypoint:
    position: np.ndarray  # optical frame, metres
    pixel: Tuple[float, float]
    n_inliers: int
    roi: RoiPoints


def roi_points(depth: DepthImage, box: Box, options: KeypointOptions) -> RoiPoints:
    """Valid depth pixels inside `box` (depth-image pixels), none marked inlier yet."""
    if not box.is_valid():
        raise NoKeypoint("box has zero size or non-finite values")
    bounds = box.pixel_bounds(depth.width, depth.height)
    if bounds is None:
        raise NoKeypoint("box lies outside the image")
    u0, u1, v0, v1 = bounds
    window = depth.metres(u0, u1, v0, v1)
    valid = (window >= options.min_depth) & (window <= options.max_depth)  # NaN is False
    rows, cols = np.nonzero(valid)
    if rows.size == 0:
        raise NoKeypoint("no depth data in the box")
    return RoiPoints(cols + u0, rows + v0, window[rows, cols],
                     np.zeros(rows.size, dtype=bool))


def cobb_inliers(u: np.ndarray, v: np.ndarray, box: Box, radius_fraction: float) -> np.ndarray:
    """Centre of Bounding Box: pixels within radius_fraction * min(w, h) of the centre."""
    radius = radius_fraction * min(box.width, box.height)
    return (u - box.cx) ** 2 + (v - box.cy) ** 2 <= radius * radius


def dbscan_1d(values: np.ndarray, weights: np.ndarray, eps: float,
              min_samples: float) -> np.ndarray:
    """DBSCAN labels (-1 = noise) of sorted distinct 1-D `values` with point counts
    `weights`, vectorised. Identical to scikit-learn's DBSCAN fit on the same sorted
    values with sample_weight (tests check this): in one dimension a cluster is a run of
    core values no more than eps apart, and scikit-learn, expanding clusters in index
    order, gives a border value to the cluster below it when two could claim it."""
    lo = np.searchsorted(values, values - eps, side="left")
    hi = np.searchsorted(values, values + eps, side="right")
    cumulative = np.concatenate(([0.0], np.cumsum(weights, dtype=np.float64)))
    core = np.flatnonzero(cumulative[hi] - cumulative[lo] >= min_samples)
    labels = np.full(values.shape, -1, dtype=np.int64)
    if core.size == 0:
        return labels
    core_values = values[core]
    core_labels = np.concatenate(([0], np.cumsum(np.diff(core_values) > eps)))
    # Nearest core value below (or equal) and above each value.
    above = np.searchsorted(core_values, values, side="left")
    below = above - 1
    has_below = below >= 0
    near_below = has_below & (values - core_values[np.maximum(below, 0)] <= eps)
    has_above = above < core.size
    near_above = has_above & (core_values[np.minimum(above, core.size - 1)] - values <= eps)
    labels[near_above] = core_labels[above[near_above]]
    labels[near_below] = core_labels[below[near_below]]  # the lower cluster wins
    labels[core] = core_labels
    return labels


def dbscan_inliers(z: np.ndarray, eps: float, min_samples: int, choose: str) -> np.ndarray:
    """DBSCAN on depth alone; keep the largest (or the closest) cluster.

    Depth sensors quantise to about a millimetre, so the ROI holds few distinct depths:
    clustering the distinct millimetre values, each weighted by its pixel count, gives
    the same clusters as clustering every pixel, at a fraction of the cost.
    """
    mm = np.rint(z * 1000.0).astype(np.int64)
    values, inverse, counts = np.unique(mm, return_inverse=True, return_counts=True)
    labels = dbscan_1d(values.astype(np.float64), counts, eps * 1000.0, min_samples)
    clustered = labels >= 0
    if not np.any(clustered):
        return np.zeros(z.shape, dtype=bool)
    ids = labels[clustered]
    sizes = np.bincount(ids, weights=counts[clustered])
    if choose == "largest":
        best = int(np.argmax(sizes))
    else:  # closest: values are sorted, so cluster 0 is the nearest
        best = 0
    return (labels == best)[inverse.reshape(-1)]


def depth_statistic(z: np.ndarray, statistic: str) -> float:
    if statistic == "mean":
        return float(np.mean(z))
    if statistic == "median":
        return float(np.median(z))
    return float(np.min(z))  # closest


def settle(z: np.ndarray, start: float, band: float, rounds: int = 4) -> np.ndarray:
    """The depths within `band` of a centre that starts at `start` and moves to their
    median until it stops moving (mean-shift with a flat kernel)."""
    centre = start
    keep = np.abs(z - centre) <= band
    for _ in range(rounds):
        if not np.any(keep):
            break
        new = float(np.median(z[keep]))
        if abs(new - centre) < 1e-3:
            break
        centre = new
        keep = np.abs(z - centre) <= band
    return keep


def robust_inliers(roi: RoiPoints, box: Box, options: KeypointOptions,
                   is_hand: bool) -> np.ndarray:
    if is_hand:
        start = float(np.percentile(roi.z, options.hand_percentile))
        return settle(roi.z, start, options.band)
    inner = cobb_inliers(roi.u, roi.v, box, options.face_radius)
    if not np.any(inner):
        return inner
    keep = settle(roi.z[inner], float(np.median(roi.z[inner])), options.band)
    out = np.zeros(roi.z.shape, dtype=bool)
    out[np.flatnonzero(inner)[keep]] = True
    return out


def estimate_keypoint(depth: DepthImage, box: Box, camera: PinholeCamera,
                      options: KeypointOptions, is_hand: bool = False) -> Keypoint:
    """The 3D keypoint behind `box` (given in depth-image pixels; `camera` is the
    depth image's); `is_hand` says what is in the box, for the robust method. Raises
    NoKeypoint with the reason when there is none."""
    roi = roi_points(depth, box, options)
    if options.outlier_rejection == "robust":
        inliers = robust_inliers(roi, box, options, is_hand)
    elif options.outlier_rejection == "cobb":
        inliers = cobb_inliers(roi.u, roi.v, box, options.cobb_radius)
    else:
        inliers = dbscan_inliers(roi.z, options.dbscan_eps, options.dbscan_min_samples,
                                 options.dbscan_cluster)
    roi = RoiPoints(roi.u, roi.v, roi.z, inliers)
    count = int(np.count_nonzero(inliers))
    if count < options.min_points:
        raise NoKeypoint("%d inlier depth points, fewer than min_points=%d"
                         % (count, options.min_points))
    p = float(np.mean(roi.u[inliers]))
    q = float(np.mean(roi.v[inliers]))
    z = depth_statistic(roi.z[inliers], options.depth_statistic)
    return Keypoint(camera.deproject(p, q, z), (p, q), count, roi)


def background_behind(depth: DepthImage, box: Box, z: float, gap: float = 0.25,
                      ring: float = 2.2, min_pixels: int = 10) -> float:
    """Fraction of the valid depth pixels around `box` (a square ring out to `ring`
    times its size) that lie more than `gap` metres behind depth `z`: high for a hand
    held out in the air, low for one resting on a knee or at the chest, where the
    body is right behind it. NaN when the ring has fewer than `min_pixels` depths."""
    outer = Box(box.cx, box.cy, box.width * ring, box.height * ring)
    bounds = outer.pixel_bounds(depth.width, depth.height)
    if bounds is None:
        return float("nan")
    u0, u1, v0, v1 = bounds
    window = depth.metres(u0, u1, v0, v1)
    us = np.arange(u0, u1)
    vs = np.arange(v0, v1)
    inside = ((np.abs(vs - box.cy) <= box.height / 2)[:, None]
              & (np.abs(us - box.cx) <= box.width / 2)[None, :])
    around = window[~inside]
    around = around[np.isfinite(around)]
    if around.size < min_pixels:
        return float("nan")
    return float(np.count_nonzero(around > z + gap)) / around.size
