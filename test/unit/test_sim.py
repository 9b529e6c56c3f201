import dataclasses
import math
import os

import numpy as np
import pytest
import yaml

from conftest import REPO
from pointing_gesture.boxes import FACE, HAND
from pointing_gesture.geometry import RigidTransform
from pointing_gesture.gesture import GestureEstimator
from pointing_gesture.keypoints import DepthImage
from pointing_gesture.sim.scenario import Scenario, SimulatedCamera
from pointing_gesture.sim.scene import (CameraMount, Surface,
                                        Person, Renderer)
from pointing_gesture.sim.sensor import DepthNoise, DetectorModel
from pointing_gesture.sim.shapes import Capsule, Plane, Sphere


def test_noise_file_and_defaults_agree():
    path = os.path.join(REPO, "config", "sim_depth_noise.yaml")
    assert DepthNoise.from_file(path) == DepthNoise()
    with open(path) as f:
        assert set(yaml.safe_load(f)) == {f.name for f in dataclasses.fields(DepthNoise)}


def test_shapes_against_hand_computed_hits():
    rays = np.array([[0.0, 0.0, 1.0], [0.4, 0.0, math.sqrt(0.84)], [0.0, 1.0, 0.0]])
    t = Sphere(np.array([0.0, 0.0, 3.0]), 0.5).intersect(rays)
    assert t[0] == pytest.approx(2.5) and np.isinf(t[2])
    cap = Capsule(np.array([-1.0, 0.0, 2.0]), np.array([1.0, 0.0, 2.0]), 0.2)
    t = cap.intersect(rays)
    assert t[0] == pytest.approx(1.8)
    assert t[1] == pytest.approx(1.8 / math.sqrt(0.84))  # the side, at x = 0.79
    end = Capsule(np.array([0.0, 0.0, 2.0]), np.array([0.0, 0.0, 4.0]), 0.3)
    assert end.intersect(rays[:1])[0] == pytest.approx(1.7)  # the near cap
    floor = Plane(np.array([0.0, -1.0, 0.0]), -1.0)  # y = 1 (1 m below, optical y down)
    assert floor.intersect(rays)[2] == pytest.approx(1.0)
    assert np.isinf(floor.intersect(rays)[0])


def test_rendered_depth_of_head_and_floor():
    mount = CameraMount(pitch_deg=0.0, camera_height=1.0)
    renderer = Renderer(mount)
    out = renderer.render([Person((3.0, 0.0), 1.75)])
    truth = out.truths[0]
    u, v = renderer.camera.project(truth.head.centre)
    z = out.depth[int(round(v)), int(round(u))]
    assert out.labels[int(round(v)), int(round(u))] == Surface.HEAD
    assert z == pytest.approx(truth.head.centre[2] - truth.head.radius, abs=0.01)
    # Floor: a level camera 1 m up sees the floor at depth fy * h / (v - cy).
    row = 470
    assert out.labels[row, 5] == Surface.FLOOR
    assert out.depth[row, 5] == pytest.approx(mount.fy * 1.0 / (row - mount.cy), rel=1e-3)
    assert out.labels[100, 5] == Surface.WALL


def test_pointing_line_meets_the_target():
    person = Person((3.0, 0.5), 1.8, target=(1.8, -0.6))
    body = person.body(np.array([0.0, 0.0, 1.1]))
    ray = body.fist_front - body.eye
    t = -body.eye[2] / ray[2]
    assert np.allclose((body.eye + t * ray)[:2], [1.8, -0.6])
    assert np.linalg.norm(ray) == pytest.approx(person.eye_hand)
    assert sum(p for _, p in body.hands) == 1


def test_noise_grows_with_distance_and_range():
    noise = DepthNoise(missing_base=0.0, flying_probability=0.0, quantisation=0.0)
    rng = np.random.default_rng(0)
    spreads, missing = [], []
    for z in (1.0, 2.0, 4.0, 6.0):
        depth = np.full((100, 100), z, np.float32)
        noisy = noise.apply(depth, rng)
        spreads.append(np.nanstd(noisy))
        missing.append(np.mean(np.isnan(noisy)))
    assert spreads[1] / spreads[0] == pytest.approx(4.0, rel=0.15)   # z^2
    assert spreads[3] == pytest.approx(noise.axial_coefficient * 36, rel=0.15)
    assert missing[0] == 0.0 and missing[1] == 0.0  # inside the rated range
    assert 0.1 < missing[2] < missing[3] < 1.0


def test_flying_pixels_only_at_edges():
    noise = DepthNoise(axial_coefficient=0.0, missing_base=0.0, rated_range=10.0,
                       max_range=11.0, flying_probability=1.0, quantisation=0.0)
    depth = np.full((50, 50), 4.0, np.float32)
    depth[:, :25] = 2.0
    noisy = noise.apply(depth, np.random.default_rng(1))
    changed = np.argwhere(noisy != depth)
    assert changed.size and set(changed[:, 1]) <= {24, 25}
    assert np.all((noisy >= 2.0) & (noisy <= 4.0))


def test_detector_boxes_cover_head_and_fists():
    renderer = Renderer()
    out = renderer.render([Person((2.5, 0.0), 1.75, target=(1.5, -0.6))])
    dets = DetectorModel.perfect().detect(out, renderer.camera, np.random.default_rng(0))
    assert sorted(d.label for d in dets) == [HAND, HAND, FACE]
    face = next(d for d in dets if d.label == FACE)
    u, v = renderer.camera.project(out.truths[0].head.centre)
    assert (face.box.cx, face.box.cy) == pytest.approx((u, v))
    missed = DetectorModel(miss_rate=1.0).detect(out, renderer.camera, np.random.default_rng(0))
    assert missed == []


def test_noise_free_scene_gives_the_true_target():
    scenario = Scenario.from_file(os.path.join(REPO, "config", "scenarios", "demo.yaml"))
    scenario = scenario.replace(noise=DepthNoise.none(), detector=DetectorModel.perfect())
    sim = SimulatedCamera(scenario)
    frame = sim.frame(4.0)  # pointing
    result = GestureEstimator().estimate(DepthImage.from_array(frame.depth_mm, "16UC1"),
                                         sim.camera, frame.detections,
                                         scenario.mount.optical_to_base)
    g = result.gestures[0]
    assert g.is_pointing and g.target_valid
    assert np.linalg.norm(g.target[:2] - np.array([1.5, -0.8])) < 0.05
    rest = sim.frame(1.0)
    result = GestureEstimator().estimate(DepthImage.from_array(rest.depth_mm, "16UC1"),
                                         sim.camera, rest.detections,
                                         scenario.mount.optical_to_base)
    assert not result.gestures[0].is_pointing


def test_people_stand_in_the_world_while_the_robot_moves():
    renderer = Renderer(CameraMount(pitch_deg=0.0))
    person = Person((3.0, 0.0), 1.75)
    still = renderer.render([person])
    moved = renderer.render([person], RigidTransform(np.eye(3), np.array([1.0, 0.0, 0.0])))
    assert moved.truths[0].head.centre[2] == pytest.approx(
        still.truths[0].head.centre[2] - 1.0, abs=1e-6)


def test_scenario_file_errors():
    with pytest.raises(ValueError):
        Scenario.from_dict({"people": [{"position": [2, 0], "timeline": [{"state": "point",
                                                                            "duration": 1}]}]})
    s = Scenario.from_dict({"people": [{"position": [2, 0], "timeline": [
        {"state": "rest", "duration": 1.0}, {"state": "point", "target": [1, 1],
                                              "duration": 2.0}]}]})
    assert s.actors[0].at(0.5).target is None
    assert s.actors[0].at(1.5).target == (1, 1)
    assert s.actors[0].at(99.0).target == (1, 1)  # the last phase holds


def test_random_pools_stay_bounded_over_many_generators():
    """One generator per trial (as scripts/evaluate runs them): memory stays flat."""
    import gc
    import tracemalloc

    from pointing_gesture.sim.sensor import _RandomPool

    depth = np.full((480, 640), 2.0, np.float32)
    noise = DepthNoise()
    noise.apply(depth, np.random.default_rng(0))
    gc.collect()
    tracemalloc.start()
    base, _ = tracemalloc.get_traced_memory()
    for seed in range(40):
        noise.apply(depth, np.random.default_rng(seed))
    gc.collect()
    grown = tracemalloc.get_traced_memory()[0] - base
    tracemalloc.stop()
    assert len(_RandomPool._pools) <= _RandomPool.KEEP
    # 40 unbounded pools would keep ~390 MB; a bounded set keeps at most KEEP of ~10 MB.
    assert grown < (_RandomPool.KEEP + 1) * 10e6, grown
