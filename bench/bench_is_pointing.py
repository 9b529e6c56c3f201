#!/usr/bin/env python3
"""is_pointing tuned on one half of the labelled real frames, reported on the other
half, and the reverse (pointing_gesture.tuning). Each labelled d435_pointing frame is
held 2.5 s as a 30 Hz stream through the default detector and tracker; the pointing
core's decisions on 12 of its frames (after the first 0.5 s) decide the frame.

Targets (issue 8): on each held-out half, no rest, hands-at-chest or both-arms-out
frame called pointing, and >= 90 % of pointing frames called pointing, with the
defaults. d435_two_people has no pointing labels, so it is not scored here.
Run: make bench (needs `make models` and ../shared/testdata)."""
from __future__ import annotations

import argparse
import json
import math
import os
import sys

try:
    import pointing_gesture  # noqa: F401
except ImportError:
    sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "src"))

import cv2  # noqa: E402

from pointing_gesture.datasets import d435_camera  # noqa: E402
from pointing_gesture.detection.mediapipe import MediapipeDetector, MediapipeOptions  # noqa: E402
from pointing_gesture.detection.body import BodyOptions, BodyTracker  # noqa: E402
from pointing_gesture.detection.evaluation import play  # noqa: E402
from pointing_gesture.geometry import level_camera_to_ground  # noqa: E402
from pointing_gesture.gesture import GestureEstimator, PointingOptions  # noqa: E402
from pointing_gesture.keypoints import DepthImage  # noqa: E402
from pointing_gesture.threads import limit_library_threads  # noqa: E402
from pointing_gesture.tuning import (  # noqa: E402
    GRID, TORSO_GRID, StreamFrame, candidates, pointing_fraction, score, split_episodes, tune)

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))


def streams(folder, names, models, body):
    """The detector's boxes (and the body stage's landmarks) over a 2.5 s hold of each
    frame: 12 frames after 0.5 s."""
    detector = MediapipeDetector(MediapipeOptions(models_dir=models))
    tracker = BodyTracker(BodyOptions(), models) if body else None
    out = {}
    for name in names:
        image = cv2.imread(os.path.join(folder, "color", name + ".png"))
        depth = DepthImage.from_array(cv2.imread(os.path.join(folder, "depth", name + ".png"),
                                                 cv2.IMREAD_UNCHANGED), "16UC1")
        out[name] = [StreamFrame(depth, detections, bodies)
                     for i, (detections, bodies) in enumerate(play(detector, image, 75, tracker))
                     if i >= 15 and i % 5 == 0]
    return out


def describe(options: PointingOptions, body: bool) -> str:
    if body:
        return "torso reach %.2f, behind %.2f" % (options.min_torso_reach,
                                                   options.torso_background_behind)
    return "ext %.2f, reach %.2f, depression %.0f deg, behind %.1f" % (
        options.min_extension, options.min_reach, math.degrees(options.max_depression),
        options.min_background_behind)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--models", default=os.path.join(REPO, ".models"))
    parser.add_argument("--testdata", default=os.path.join(REPO, "..", "shared", "testdata"))
    parser.add_argument("--no-body", action="store_true",
                        help="without the detector's body stage (the face-based rule)")
    args = parser.parse_args()
    body = not args.no_body
    limit_library_threads()
    folder = os.path.join(args.testdata, "d435_pointing")
    if not os.path.isdir(folder):
        print("no test frames at %s" % folder)
        return 1
    with open(os.path.join(folder, "labels.json")) as f:
        labels = json.load(f)["frames"]
    halves = split_episodes(labels)
    data = streams(folder, halves[0] + halves[1], args.models, body)
    camera, to_ground = d435_camera(folder), level_camera_to_ground(1.0)

    def fractions(options):
        estimator = GestureEstimator(options)
        return {n: pointing_fraction(s, camera, to_ground, estimator) for n, s in data.items()}

    default = PointingOptions()
    grid = candidates(default, TORSO_GRID if body else GRID)
    all_fractions = [fractions(o) for o in grid]
    default_fractions = fractions(default)
    print("is_pointing on d435_pointing (detector boxes, body stage %s, each frame held "
          "2.5 s), halves = first / second part of every episode:\n  A = %s\n  B = %s\n"
          % ("on" if body else "off", " ".join(halves[0]), " ".join(halves[1])))
    print("| tuned on | thresholds chosen | on the tuning half | on the held-out half |")
    print("|---|---|---|---|")
    for tuned, held in ((0, 1), (1, 0)):
        scores = [score(f, labels, halves[tuned]) for f in all_fractions]
        best = tune(grid, scores)
        print("| %s | %s | %s | %s |" % (
            "AB"[tuned], describe(grid[best], body), scores[best].text(),
            score(all_fractions[best], labels, halves[held]).text()))
    print("| (defaults) | %s | A: %s | B: %s |\n" % (
        describe(default, body), score(default_fractions, labels, halves[0]).text(),
        score(default_fractions, labels, halves[1]).text()))
    print("per frame with the defaults (fraction of the stream pointing):")
    print("  " + ", ".join("%s %s %.2f" % (n, labels[n]["state"][:5], default_fractions[n])
                           for n in sorted(default_fractions)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
