#!/usr/bin/env python3
"""Per-frame cost of the pointing stage (keypoints, hand choice, ray, floor) at
640x480 with one face and two hands sized as for a person 1.5 m away (face about
110 px, hands about 60 px), for each method. Prints median and p95 in ms.

Targets on a 2-core machine: CoBB p95 <= 3 ms, DBSCAN p95 <= 10 ms.
Run: make bench   (or: python3 bench/bench_pointing.py --frames 300)
"""
from __future__ import annotations

import argparse
import os
import sys
import time

import numpy as np

try:
    import pointing_gesture  # noqa: F401
except ImportError:
    sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "src"))

from pointing_gesture.camera import PinholeCamera
from pointing_gesture.boxes import FACE, HAND
from pointing_gesture.geometry import level_camera_to_ground
from pointing_gesture.gesture import GestureEstimator, PointingOptions
from pointing_gesture.keypoints import DepthImage, KeypointOptions
from pointing_gesture.sim.synthetic import Disc, disc_detections, render_depth_m, to_millimetres

TARGETS = {"cobb": 3.0, "dbscan": 10.0, "robust": 3.0}


def scene(camera, rng):
    # At 1.5 m: a 0.135 m face disc is ~110 px across in its box, a 0.07 m hand ~60 px.
    discs = [Disc((0.0, -0.35, 1.5), 0.115, FACE, 1),
             Disc((0.45, -0.1, 1.35), 0.06, HAND, 2),
             Disc((-0.2, 0.35, 1.45), 0.06, HAND, 3)]
    depth = render_depth_m(camera, discs, background=3.0, noise_std=0.01, rng=rng)
    dets = disc_detections(camera, discs, margin=1.2)
    return DepthImage.from_array(to_millimetres(depth), "16UC1"), dets


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--frames", type=int, default=300)
    args = parser.parse_args()
    camera = PinholeCamera(615.0, 615.0, 319.5, 239.5, 640, 480)
    rng = np.random.default_rng(0)
    frames = [scene(camera, rng) for _ in range(10)]
    sizes = ", ".join("%s %.0f px" % ("face" if d.label == FACE else "hand", d.box.width)
                      for d in frames[0][1])
    to_ground = level_camera_to_ground(1.0)
    print("pointing stage, 640x480, %s; %d frames per method, %d CPU(s)"
          % (sizes, args.frames, os.cpu_count()))
    print()
    print("| method           | median ms | p95 ms | target p95 ms | met |")
    print("|------------------|----------:|-------:|--------------:|:---:|")
    variants = [("%s/%s" % (m, st), PointingOptions(keypoints=KeypointOptions(
        outlier_rejection=m, depth_statistic=st), smoothing_window=0.0), False)
        for m in ("cobb", "dbscan") for st in ("mean", "median", "closest")]
    variants += [("robust/median", PointingOptions(keypoints=KeypointOptions(
        outlier_rejection="robust", depth_statistic="median"), smoothing_window=0.0), False),
                 ("default+smoothed", PointingOptions(), True)]
    for name, options, stamped in variants:
        estimator = GestureEstimator(options)
        for j, (depth, dets) in enumerate(frames[:3]):  # warm-up
            estimator.estimate(depth, camera, dets, to_ground, j / 30.0 if stamped else None)
        times = []
        for i in range(args.frames):
            depth, dets = frames[i % len(frames)]
            stamp = (3 + i) / 30.0 if stamped else None
            t0 = time.perf_counter()
            result = estimator.estimate(depth, camera, dets, to_ground, stamp)
            times.append((time.perf_counter() - t0) * 1000.0)
            assert len(result.gestures) == 1
        median, p95 = np.percentile(times, [50, 95])
        target = TARGETS[name.split("/")[0]] if "/" in name else TARGETS["cobb"]
        print("| %-16s | %9.2f | %6.2f | %13.1f | %s |"
              % (name, median, p95, target, "yes" if p95 <= target else "NO"))

if __name__ == "__main__":
    main()
