import numpy as np
import pytest
from sklearn.cluster import DBSCAN

from pointing_gesture.camera import PinholeCamera
from pointing_gesture.boxes import FACE, HAND, Box
from pointing_gesture.keypoints import (DepthImage, KeypointOptions, NoKeypoint,
                                        UnsupportedEncoding, dbscan_1d, dbscan_inliers,
                                        estimate_keypoint)
from pointing_gesture.sim.synthetic import Disc, disc_box, render_depth_m, to_millimetres

ALL_METHODS = [("cobb", s) for s in ("mean", "median", "closest")] + \
              [("dbscan", s) for s in ("mean", "median", "closest")]


def keypoint(depth_m, box, camera, method="cobb", statistic="mean", **kw):
    options = KeypointOptions(outlier_rejection=method, depth_statistic=statistic, **kw)
    return estimate_keypoint(DepthImage.from_array(to_millimetres(depth_m), "16UC1"), box,
                             camera, options)


@pytest.mark.parametrize("method,statistic", ALL_METHODS)
@pytest.mark.parametrize("centre", [(0.0, 0.0, 1.5), (-0.4, 0.2, 3.0), (0.6, -0.3, 5.0)])
def test_clean_disc_keypoint_within_1cm(camera, method, statistic, centre):
    disc = Disc(centre, 0.06, HAND)
    depth = render_depth_m(camera, [disc], background=6.0)
    kp = keypoint(depth, disc_box(camera, disc), camera, method, statistic)
    assert np.linalg.norm(kp.position - np.array(centre)) < 0.01
    assert kp.n_inliers > 5


def test_cobb_keeps_only_the_central_circle(camera):
    disc = Disc((0.0, 0.0, 2.0), 0.05, HAND)
    depth = render_depth_m(camera, [disc], background=4.0)
    # A box 1.4x the hand: its corners are wall, the 35% circle is all hand.
    box = disc_box(camera, disc, margin=1.4)
    kp = keypoint(depth, box, camera, "cobb")
    roi = kp.roi
    radius = 0.35 * min(box.width, box.height)
    kept_distance = np.hypot(roi.u[roi.inliers] - box.cx, roi.v[roi.inliers] - box.cy)
    assert kept_distance.max() <= radius
    assert np.all(np.hypot(roi.u[~roi.inliers] - box.cx, roi.v[~roi.inliers] - box.cy) > radius)
    assert abs(kp.position[2] - 2.0) < 0.005
    # Without the filter the wall drags the depth far back: the filter matters.
    assert np.mean(roi.z) > 2.5


def test_dbscan_rejects_background_and_noise(camera, rng):
    disc = Disc((0.1, 0.05, 2.5), 0.08, HAND)
    depth = render_depth_m(camera, [disc], background=3.5, noise_std=0.004, rng=rng)
    box = disc_box(camera, disc, margin=1.15)  # hand still the largest depth cluster
    # Sprinkle flying pixels between hand and wall.
    flying = rng.random(depth.shape) < 0.02
    depth[flying] = rng.uniform(2.6, 3.4, np.count_nonzero(flying))
    kp = keypoint(depth, box, camera, "dbscan", "mean", dbscan_eps=0.02)
    assert np.linalg.norm(kp.position - np.array(disc.centre)) < 0.01
    assert np.all(np.abs(kp.roi.z[kp.roi.inliers] - 2.5) < 0.05)
    assert np.count_nonzero(~kp.roi.inliers) > 0


def test_dbscan_largest_or_closest_cluster(camera):
    hand = Disc((0.0, 0.0, 2.0), 0.07, HAND)
    occluder = Disc((0.02, 0.02, 1.4), 0.015, HAND)  # small thing in front of the hand
    depth = render_depth_m(camera, [hand, occluder], background=4.0)
    box = disc_box(camera, hand)
    largest = keypoint(depth, box, camera, "dbscan", "median", dbscan_cluster="largest")
    closest = keypoint(depth, box, camera, "dbscan", "median", dbscan_cluster="closest")
    assert abs(largest.position[2] - 2.0) < 0.005
    assert abs(closest.position[2] - 1.4) < 0.005


def test_median_and_closest_differ_on_noise(camera, rng):
    disc = Disc((0.0, 0.0, 3.0), 0.1, FACE)
    depth = render_depth_m(camera, [disc], background=5.0, noise_std=0.02, rng=rng)
    box = disc_box(camera, disc)
    mean = keypoint(depth, box, camera, "cobb", "mean").position[2]
    median = keypoint(depth, box, camera, "cobb", "median").position[2]
    closest = keypoint(depth, box, camera, "cobb", "closest").position[2]
    assert abs(mean - 3.0) < 0.01 and abs(median - 3.0) < 0.01
    assert closest < 2.97  # the nearest noisy pixel, well in front of the surface


def test_weighted_unique_dbscan_matches_sklearn_on_every_pixel(rng):
    z = np.concatenate([rng.normal(1.5, 0.01, 400), rng.normal(2.2, 0.02, 900),
                        rng.uniform(1.0, 4.0, 60)])
    z = np.rint(z * 1000) / 1000  # millimetre data, as the sensor gives it
    ours = dbscan_inliers(z, eps=0.03, min_samples=10, choose="largest")
    labels = DBSCAN(eps=0.03 + 1e-9, min_samples=10).fit(z.reshape(-1, 1)).labels_
    biggest = np.bincount(labels[labels >= 0]).argmax()
    assert np.array_equal(ours, labels == biggest)


@pytest.mark.parametrize("seed", range(40))
def test_vectorised_dbscan_labels_equal_sklearn(seed):
    rng = np.random.default_rng(seed)
    # Clumps, bridges and stragglers, so cores, borders shared by two clusters and
    # noise all occur.
    values = np.unique(np.concatenate([rng.integers(0, 60, 30), rng.integers(80, 90, 20),
                                       rng.integers(95, 200, 15)])).astype(float)
    weights = rng.integers(1, 6, values.size)
    eps, min_samples = float(rng.integers(2, 8)), int(rng.integers(3, 15))
    ours = dbscan_1d(values, weights, eps, min_samples)
    reference = DBSCAN(eps=eps, min_samples=min_samples).fit(
        values.reshape(-1, 1), sample_weight=weights).labels_
    assert np.array_equal(ours, reference)


def test_float_metres_with_nan_equal_millimetres(camera):
    disc = Disc((0.2, -0.1, 2.2), 0.06, HAND)
    depth = render_depth_m(camera, [disc], background=4.0)
    depth[::7, ::5] = np.nan  # holes
    box = disc_box(camera, disc)
    options = KeypointOptions()
    from_float = estimate_keypoint(DepthImage.from_array(depth, "32FC1"), box, camera, options)
    from_mm = estimate_keypoint(DepthImage.from_array(to_millimetres(depth), "16UC1"), box,
                                camera, options)
    assert from_float.n_inliers == from_mm.n_inliers
    assert np.allclose(from_float.position, from_mm.position, atol=1e-3)


def test_depth_at_other_resolution_uses_scaled_camera(camera):
    small = camera.scaled_to(320, 240)
    disc = Disc((0.3, 0.1, 2.0), 0.08, HAND)
    depth = render_depth_m(small, [disc], background=4.0)
    box = disc_box(camera, disc).scaled(0.5, 0.5)  # RGB box in depth pixels
    kp = keypoint(depth, box, small)
    assert np.linalg.norm(kp.position - np.array(disc.centre)) < 0.01


@pytest.mark.parametrize("box", [
    Box(-100.0, -100.0, 20.0, 20.0),          # wholly outside
    Box(320.0, 240.0, 0.0, 10.0),             # zero size
    Box(float("nan"), 240.0, 10.0, 10.0),     # NaN
])
def test_unusable_boxes_give_no_keypoint(camera, box):
    depth = render_depth_m(camera, [], background=2.0)
    with pytest.raises(NoKeypoint):
        keypoint(depth, box, camera)


def test_box_partly_outside_uses_the_inside_part(camera):
    disc = Disc((-1.05, 0.0, 2.0), 0.08, HAND)  # projects near the left edge
    depth = render_depth_m(camera, [disc], background=4.0)
    box = disc_box(camera, disc, margin=1.15)
    assert box.cx - box.width / 2 < 0
    kp = keypoint(depth, box, camera, "dbscan")
    assert abs(kp.position[2] - 2.0) < 0.005


def test_no_depth_in_box_gives_no_keypoint(camera):
    depth = np.zeros((480, 640), dtype=np.float32)
    with pytest.raises(NoKeypoint, match="no depth"):
        keypoint(depth, Box(320.0, 240.0, 40.0, 40.0), camera)


def test_too_few_inliers_gives_no_keypoint(camera):
    depth = np.full((480, 640), np.nan, dtype=np.float32)
    depth[240, 320] = 2.0
    options = KeypointOptions(min_points=5)
    with pytest.raises(NoKeypoint, match="min_points"):
        estimate_keypoint(DepthImage.from_array(depth, "32FC1"), Box(320.0, 240.0, 20.0, 20.0),
                          camera, options)


def test_unsupported_encoding_and_bad_options():
    with pytest.raises(UnsupportedEncoding):
        DepthImage.from_array(np.zeros((4, 4), np.uint8), "rgb8")
    with pytest.raises(ValueError):
        DepthImage.from_array(np.zeros((4, 4, 3), np.uint16), "16UC1")
    with pytest.raises(ValueError):
        KeypointOptions(outlier_rejection="ransac")
    with pytest.raises(ValueError):
        KeypointOptions(depth_statistic="mode")


def test_camera_from_matrices_prefers_p_then_k():
    k = [500.0, 0, 310.0, 0, 505.0, 230.0, 0, 0, 1]
    p = [600.0, 0, 320.0, 0, 0, 601.0, 240.0, 0, 0, 0, 1, 0]
    assert PinholeCamera.from_matrices(k, p, 640, 480).fx == 600.0
    assert PinholeCamera.from_matrices(k, [0.0] * 12, 640, 480).fy == 505.0
    with pytest.raises(ValueError):
        PinholeCamera.from_matrices([0.0] * 9, [0.0] * 12, 640, 480)


def test_background_behind_a_hand_in_the_air_and_on_the_body():
    """A 40 px hand at 2 m with the wall at 4 m around it: all background behind;
    with the body 5 cm behind it: none; no depth around it: no say (NaN)."""
    from pointing_gesture.keypoints import background_behind

    box = Box(320.0, 240.0, 40.0, 40.0)
    mm = np.full((480, 640), 4000, np.uint16)
    mm[220:261, 300:341] = 2000
    assert background_behind(DepthImage.from_array(mm, "16UC1"), box, 2.0) == 1.0
    mm[mm == 4000] = 2050
    assert background_behind(DepthImage.from_array(mm, "16UC1"), box, 2.0) == 0.0
    mm[mm == 2050] = 0
    assert np.isnan(background_behind(DepthImage.from_array(mm, "16UC1"), box, 2.0))
