#!/usr/bin/env python3
"""The detector node's work per 640x480 frame (mediapipe backend + Kalman bank) with one
person in view, and its recall against simulated distance on the real D435 frames.

Targets on a 2-core machine: >= 30 frames per second sustained with one person;
face recall >= 95 % and pointing-hand recall >= 85 % at every simulated distance up
to 5.4 m. Run: make bench   (needs `make models` and ../shared/testdata)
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

import cv2  # noqa: E402

from pointing_gesture.detection.evaluation import evaluate  # noqa: E402
from pointing_gesture.detection.mediapipe import MediapipeDetector, MediapipeOptions  # noqa: E402
from pointing_gesture.detection.pipeline import DetectionPipeline  # noqa: E402
from pointing_gesture.tracking import TrackerBank  # noqa: E402

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--frames", type=int, default=300)
    parser.add_argument("--models", default=os.path.join(REPO, ".models"))
    parser.add_argument("--testdata", default=os.path.join(REPO, "..", "shared", "testdata"))
    args = parser.parse_args()
    detector = MediapipeDetector(MediapipeOptions(models_dir=args.models))
    image_path = os.path.join(args.testdata, "d435_pointing", "color", "00036.png")
    image = cv2.imread(image_path)
    if image is None:
        print("no test frame at %s" % image_path)
        return 1
    pipeline = DetectionPipeline(detector, TrackerBank())
    for i in range(30):  # warm-up: the person is found and tracked
        pipeline.process(image, i / 30.0)
    times = []
    start = time.perf_counter()
    for i in range(args.frames):
        t0 = time.perf_counter()
        pipeline.process(image, 1.0 + i / 30.0)
        times.append((time.perf_counter() - t0) * 1000.0)
    sustained = args.frames / (time.perf_counter() - start)
    median, p95 = np.percentile(times, [50, 95])
    print("detector (mediapipe face full-range + palm full, tracked), 640x480, one person, "
          "%d frames, %d CPU(s)\n" % (args.frames, os.cpu_count()))
    print("| median ms | p95 ms | sustained fps | target fps | met |")
    print("|---:|---:|---:|---:|:---:|")
    print("| %.1f | %.1f | %.1f | 30 | %s |\n" % (median, p95, sustained,
                                                "yes" if sustained >= 30 else "NO"))

    print("recall on d435_pointing / d435_two_people (hand-drawn boxes), each frame a "
          "0.5 s stream; shrunk onto 640x480 to stand for distance\n")
    print("| simulated distance | face recall | pointing-hand recall | both faces | "
          "false hands / frame | targets (95 %, 85 %) met |")
    print("|---:|---:|---:|---:|---:|:---:|")
    boxes = os.path.join(REPO, "test", "fixtures", "d435_boxes.yaml")
    for factor in (1.0, 1.5, 2.0, 2.5):
        row = evaluate(lambda: detector, args.testdata, boxes, factor, frames=15).row()
        met = row["face_recall"] >= 0.95 and row["fist_recall"] >= 0.85
        print("| %.1f m | %.0f %% | %.0f %% | %.0f %% | %.2f | %s |" % (
            row["distance"], 100 * row["face_recall"], 100 * row["fist_recall"],
            100 * row["two_faces"], row["false_hands_per_frame"], "yes" if met else "NO"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
