#!/usr/bin/env python3
"""The detector node's work per 640x480 frame (mediapipe backend + Kalman bank) with one
person in view, and its recall against simulated distance on the real D435 frames.

Targets on a 2-core machine: >= 1.3x mediapipe's own pipeline (run on the same
varied frames in the same run) at the median and at p95; face recall >= 95 % and
pointing-hand recall >= 85 % at every simulated distance up to 5.4 m. With the other
nodes running, see bench/bench_system.py. Run: make bench (needs `make models` and
../shared/testdata).
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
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
from pointing_gesture.threads import limit_library_threads  # noqa: E402
from pointing_gesture.tracking import TrackerBank  # noqa: E402

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))


MEDIAPIPE_PYTHON = os.path.join(REPO, ".bench-venv", "bin", "python")


def varied_stream(testdata: str):
    """Every d435_pointing frame in order and back (a person moving from pose to pose),
    not one frame repeated."""
    folder = os.path.join(testdata, "d435_pointing", "color")
    paths = sorted(os.path.join(folder, n) for n in os.listdir(folder) if n.endswith(".png"))
    return paths + paths[-2:0:-1]


def mediapipe_times(paths, frames):
    """mediapipe's own pipeline on the same frames, in .bench-venv (`make bench`)."""
    if not os.path.exists(MEDIAPIPE_PYTHON):
        return None
    out = subprocess.run([MEDIAPIPE_PYTHON, os.path.join(REPO, "bench", "mediapipe_pipeline.py"),
                          str(frames)] + paths, stdout=subprocess.PIPE,
                         stderr=subprocess.DEVNULL, check=True, universal_newlines=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--frames", type=int, default=600)
    parser.add_argument("--models", default=os.path.join(REPO, ".models"))
    parser.add_argument("--testdata", default=os.path.join(REPO, "..", "shared", "testdata"))
    parser.add_argument("--no-recall", action="store_true", help="speed table only")
    args = parser.parse_args()
    limit_library_threads()  # as the nodes do
    detector = MediapipeDetector(MediapipeOptions(models_dir=args.models))
    paths = varied_stream(args.testdata)
    images = [cv2.imread(p) for p in paths]
    if not images or any(i is None for i in images):
        print("no test frames under %s" % args.testdata)
        return 1
    pipeline = DetectionPipeline(detector, TrackerBank())
    warm = 30  # both pipelines: the first second finds the person, not timed
    ours = []
    start = time.perf_counter()
    for i in range(args.frames + warm):
        t0 = time.perf_counter()
        pipeline.process(images[i % len(images)], i / 30.0)
        ours.append((time.perf_counter() - t0) * 1000.0)
    sustained = (args.frames + warm) / (time.perf_counter() - start)
    theirs = mediapipe_times(paths, args.frames + warm)
    ours = np.array(ours[warm:])
    print("detector alone, 640x480, one person, d435_pointing forth and back (%d frames, "
          "varied), %d CPU(s); ours: mediapipe face full-range + palm full as ONNX, "
          "tracked; theirs: mediapipe 0.10.21 FaceDetection(model_selection=1) + "
          "Hands(model_complexity=1)\n" % (args.frames, os.cpu_count()))
    print("| pipeline | median ms | p95 ms | sustained fps |")
    print("|---|---:|---:|---:|")
    print("| ours | %.1f | %.1f | %.1f |" % (np.median(ours), np.percentile(ours, 95), sustained))
    if theirs is None:
        print("| mediapipe | (no .bench-venv: run `make bench`) | | |\n")
    else:
        theirs = np.array(theirs[warm:])
        print("| mediapipe | %.1f | %.1f | %.1f |" % (np.median(theirs), np.percentile(theirs, 95),
                                                     1000.0 / np.mean(theirs)))
        ratio_median = np.median(theirs) / np.median(ours)
        ratio_p95 = np.percentile(theirs, 95) / np.percentile(ours, 95)
        print("| ratio (mediapipe / ours; target >= 1.3) | %.2fx | %.2fx | %s |\n" % (
            ratio_median, ratio_p95, "met" if min(ratio_median, ratio_p95) >= 1.3 else "NOT MET"))
    if args.no_recall:
        return 0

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
