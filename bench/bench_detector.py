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
import dataclasses
import json
import os
import subprocess
import shutil
import sys
import tempfile
import time
from typing import Optional, Sequence

import numpy as np
import yaml

try:
    import pointing_gesture  # noqa: F401
except ImportError:
    sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "src"))

import cv2  # noqa: E402

from pointing_gesture.boxes import FACE, HAND  # noqa: E402
from pointing_gesture.detection.body import BodyOptions, BodyTracker  # noqa: E402
from pointing_gesture.detection.evaluation import (  # noqa: E402
    ARRIVAL_FRAMES, ARRIVE_FRAME, CANVASES, LARGEST_ENLARGEMENT, LOOKS, MISSES, NEAR,
    PEOPLE_DISTANCES, PEOPLE_SETS, REPORT_ONLY, SEATED_DISTANCE, SIDE_BY_SIDE, SPLITS,
    ArrivalRecall, NodeTiming, PeopleRecall, arrival_cells, arrival_counts, arrival_header,
    evaluate, evaluate_arrival, evaluate_people, evaluate_side_by_side, height_table,
    load_people, not_side_by_side, shrink)
from pointing_gesture.detection.mediapipe import MediapipeDetector, MediapipeOptions  # noqa: E402
from pointing_gesture.detection.pipeline import DetectionPipeline  # noqa: E402
from pointing_gesture.threads import limit_library_threads  # noqa: E402
from pointing_gesture.tracking import TrackerBank  # noqa: E402

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))


MEDIAPIPE_PYTHON = os.path.join(REPO, ".bench-venv", "bin", "python")


def varied_stream(testdata: str, recording: str = "d435_pointing"):
    """Every frame of a recording in order and back (a person moving from pose to
    pose), not one frame repeated."""
    folder = os.path.join(testdata, recording, "color")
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


def overrides(pairs, options_class, flag: str):
    """NAME=VALUE pairs, each VALUE read as YAML (true, 1000, 0.5), for options_class."""
    out = {}
    for pair in pairs:
        name, sep, value = pair.partition("=")
        if not sep or name not in options_class.__dataclass_fields__ or name == "models_dir":
            raise SystemExit("%s %s: not NAME=VALUE of a %s field" % (
                flag, pair, options_class.__name__))
        out[name] = yaml.safe_load(value)
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--frames", type=int, default=600)
    parser.add_argument("--models", default=os.path.join(REPO, ".models"))
    parser.add_argument("--testdata", default=os.path.join(REPO, "..", "shared", "testdata"))
    parser.add_argument("--no-recall", action="store_true", help="speed table only")
    parser.add_argument("--canvas", choices=sorted(CANVASES),
                        help="time on the frames put on this stream's canvas (the man as "
                             "far as recorded: 1280x720 is the stream whose person tiles "
                             "run), both pipelines; default: the frames as recorded")
    parser.add_argument("--people-only", action="store_true",
                        help="only the tables of other people (test/data/people, "
                             "test/data/hagrid, test/data/hagrid_samples, "
                             "test/data/hagrid_example)")
    parser.add_argument("--people-set", choices=sorted(PEOPLE_SETS), action="append",
                        help="of the other people, only this set (default: all)")
    parser.add_argument("--split", choices=SPLITS, action="append",
                        help="of the other people, only this split (default: both)")
    parser.add_argument("--people-canvas", choices=sorted(CANVASES), action="append",
                        help="of the other people, only this canvas (default: all three; "
                             "the 'all' rows then sum these)")
    parser.add_argument("--default-only", action="store_true",
                        help="of the other people, the default stages as photographed only "
                             "(no face + palm rows, no other looks: a judge's quick run)")
    parser.add_argument("--side-by-side", action="store_true",
                        help="of the other people, only the table of %d photos side by "
                             "side in one image (several people at once), default stages "
                             "as photographed" % SIDE_BY_SIDE)
    parser.add_argument("--arrival", action="store_true",
                        help="of the other people, only the table of someone arriving: "
                             "the middle of %d photos side by side comes in on frame %d "
                             "(evaluation.arrival)" % (SIDE_BY_SIDE, ARRIVE_FRAME + 1))
    parser.add_argument("--arrive-frame", type=int, action="append", metavar="N",
                        help="with --arrival: the newcomer comes in on frame N + 1 "
                             "(default %d); given more than once, the streams of each, "
                             "summed: the scan's rounds meet a newcomer at a phase set by "
                             "its frame, and one phase for every stream moves all their "
                             "counts together" % ARRIVE_FRAME)
    parser.add_argument("--node-timing", action="store_true",
                        help="with --arrival: the body stage's runs as the detector node "
                             "schedules them, each of use as late as its model calls take "
                             "through the nodes (evaluation.NodeTiming, a model of the "
                             "nodes' delays without their noise)")
    parser.add_argument("--body", action="append", default=[], metavar="NAME=VALUE",
                        help="a body stage option other than its default, as in "
                             "config/detector.yaml (e.g. hand_check=true)")
    parser.add_argument("--detector", action="append", default=[], metavar="NAME=VALUE",
                        help="a mediapipe backend option other than its default (e.g. "
                             "palm_check=false)")
    args = parser.parse_args()
    if (args.node_timing or args.arrive_frame) and not (args.people_only and args.arrival):
        parser.error("--node-timing and --arrive-frame are of the arrival streams: give "
                     "them with --people-only --arrival")
    if any(n < 1 for n in args.arrive_frame or ()):
        parser.error("--arrive-frame must be at least 1 (a frame before the newcomer)")
    people_sets = args.people_set or list(PEOPLE_SETS)
    if args.body or args.detector:   # an A/B run: the report-only sets are not for it
        asked = [s for s in people_sets if s in REPORT_ONLY]
        if args.people_set and asked:
            parser.error("test/data/%s is report only (evaluation.REPORT_ONLY): run it with "
                         "the defaults, without --body or --detector" % asked[0])
        if asked:
            print("left out, as options other than the defaults are set: %s (report only, "
                  "evaluation.REPORT_ONLY)" % ", ".join("test/data/" + s for s in asked))
        people_sets = [s for s in people_sets if s not in REPORT_ONLY]
    body_options = BodyOptions(**overrides(args.body, BodyOptions, "--body"))
    detector_options = overrides(args.detector, MediapipeOptions, "--detector")
    limit_library_threads()  # as the nodes do
    detector = MediapipeDetector(MediapipeOptions(models_dir=args.models, **detector_options))
    splits = args.split or list(SPLITS)
    if args.people_only:
        for people_set in people_sets:
            for split in splits:
                tracker = BodyTracker(body_options, args.models)
                if args.arrival:
                    arrival_table(detector, tracker, people_set, split, args.people_canvas,
                                  timing=NodeTiming() if args.node_timing else None,
                                  arrive_frames=args.arrive_frame or [ARRIVE_FRAME])
                    continue
                table = side_by_side_table if args.side_by_side else people_table
                table(detector, tracker, people_set, split, args.people_canvas,
                      args.default_only)
        return 0
    paths = varied_stream(args.testdata)
    images = [cv2.imread(p) for p in paths]
    if not images or any(i is None for i in images):
        print("no test frames under %s" % args.testdata)
        return 1
    size = "640x480"
    if args.canvas:
        size = args.canvas
        images = [shrink(i, 1.0, args.canvas)[0] for i in images]
        folder = tempfile.mkdtemp(prefix="bench_detector_")   # for mediapipe's run
        paths = [os.path.join(folder, "%04d.png" % k) for k in range(len(images))]
        for path, image in zip(paths, images):
            cv2.imwrite(path, image)
    body = BodyTracker(body_options, args.models)
    pipeline = DetectionPipeline(detector, TrackerBank(), body_options, body.hand_check)
    warm = 30  # both pipelines: the first second finds the person, not timed
    ours, body_ms, both = [], [], []
    every = int(round(30.0 / body_options.body_rate))
    bodies: list = []
    start = time.perf_counter()
    for i in range(args.frames + warm):
        t0 = time.perf_counter()
        detections = pipeline.process(images[i % len(images)], i / 30.0, bodies)
        ours.append((time.perf_counter() - t0) * 1000.0)
        both.append(ours[-1])
        if i % every == 0:   # the node runs this in its own thread, at body_rate
            t0 = time.perf_counter()
            bodies = body.update(images[i % len(images)], i / 30.0,   # as the node does
                                 [d.box for d in detections if d.label == FACE],
                                 [d.box for d in detections if d.label == HAND])
            body_ms.append((time.perf_counter() - t0) * 1000.0)
            both[-1] += body_ms[-1]   # the CPU both stages took for this frame
    sustained = (args.frames + warm) / (time.perf_counter() - start)
    body_ms = np.array(body_ms[warm // every:])
    both = np.array(both[warm:])
    theirs = mediapipe_times(paths, args.frames + warm)
    if args.canvas:
        shutil.rmtree(folder)
    ours = np.array(ours[warm:])
    print("detector alone, %s, one person, d435_pointing forth and back (%d frames, "
          "varied), %d CPU(s); ours: mediapipe face full-range + palm full as ONNX, "
          "tracked; theirs: mediapipe 0.10.21 FaceDetection(model_selection=1) + "
          "Hands(model_complexity=1)\n" % (size, args.frames, os.cpu_count()))
    print("| pipeline | median ms | p95 ms | sustained fps |")
    print("|---|---:|---:|---:|")
    print("| ours: detector pipeline, per frame | %.1f | %.1f | %.1f |" % (
        np.median(ours), np.percentile(ours, 95), sustained))
    print("| ours: body stage, per run (own thread, %.0f Hz) | %.1f | %.1f | |" % (
        body_options.body_rate, np.median(body_ms), np.percentile(body_ms, 95)))
    print("| ours: both, CPU per frame (a body run every %d frames) | %.1f | %.1f | |" % (
        every, np.mean(both), np.percentile(both, 95)))
    if theirs is None:
        print("| mediapipe | (no .bench-venv: run `make bench`) | | |\n")
    else:
        theirs = np.array(theirs[warm:])
        print("| mediapipe | %.1f | %.1f | %.1f |" % (np.median(theirs), np.percentile(theirs, 95),
                                                     1000.0 / np.mean(theirs)))
        ratio_median = np.median(theirs) / np.median(ours)
        ratio_p95 = np.percentile(theirs, 95) / np.percentile(ours, 95)
        print("| ratio (mediapipe / our pipeline; target >= 1.3) | %.2fx | %.2fx | %s |" % (
            ratio_median, ratio_p95, "met" if min(ratio_median, ratio_p95) >= 1.3 else "NOT MET"))
        print("| ratio (mediapipe / our CPU per frame, mean; p95) | %.2fx | %.2fx | |\n" % (
            np.mean(theirs) / np.mean(both), np.percentile(theirs, 95) / np.percentile(both, 95)))
    if args.no_recall:
        return 0

    print("recall on d435_pointing / d435_two_people (hand-drawn boxes), each frame a "
          "0.5 s stream from a cold start; shrunk onto 640x480 to stand for distance; "
          "'raised': the last resting frame before each pointing frame for 1 s (the man "
          "tracked), then the pointing frame\n")
    print("| simulated distance | stages | face recall | face within 10 frames | pointing hand, "
          "0.5 s | pointing hand within 6 frames | raised hand within 6 frames (median) "
          "| both faces | false hands / frame | targets (95, 85, 85 %, 0.2) |")
    print("|---:|---|---:|---:|---:|---:|---:|---:|---:|:---:|")
    boxes = os.path.join(REPO, "test", "fixtures", "d435_boxes.yaml")
    # Shrunk on 640x480, and on a 1280x720 stream (wider field, so smaller people:
    # where BlazePose's whole-image person detector stops finding them).
    for factor, canvas in ((1.0, None), (1.5, None), (2.0, None), (2.5, None),
                           (4.5 / SEATED_DISTANCE, "1280x720"),
                           (5.5 / SEATED_DISTANCE, "1280x720")):
        for stages, tracker in (("face + palm + body (default)", body), ("face + palm", None)):
            result = evaluate(lambda: detector, args.testdata, boxes, factor, frames=15,
                              body=tracker, canvas=canvas)
            row = result.row()
            after = [a for a in result.raised_after if a is not None]
            met = (row["face_recall"] >= 0.95 and row["fist_recall"] >= 0.85
                   and row["raised_within_6"] >= 0.85 and row["face_within_10"] >= 0.95
                   and row["false_hands_per_frame"] <= 0.2)
            print("| %.1f m%s | %s | %.0f %% | %.0f %% | %.0f %% | %.0f %% | %.0f %% (%s) | "
                  "%.0f %% | %.2f | %s |" % (
                      row["distance"], " (%s)" % canvas if canvas else "", stages,
                      100 * row["face_recall"], 100 * row["face_within_10"],
                      100 * row["fist_recall"], 100 * row["fist_within_6"],
                      100 * row["raised_within_6"],
                      "%.0f" % np.median(after) if after else "-",
                      100 * row["two_faces"], row["false_hands_per_frame"],
                      "yes" if met else "NO"))
    for people_set in people_sets:
        for split in splits:
            people_table(detector, body, people_set, split, args.people_canvas,
                         args.default_only)
    return 0


def counts_line(r: PeopleRecall) -> str:
    return ("faces %d of %d (%d within 10 frames), hands %d of %d (%d within 6 frames), "
            "false hands %d and false faces %d in %d frames" % (
                r.faces_found, r.faces, r.faces_quick, r.hands_found, r.hands, r.hands_quick,
                r.false_hands, r.false_faces, r.frames))


def composite_people(people_set: str, split: str):
    """One split of test/data/<people_set> and how many SIDE_BY_SIDE composites it
    makes (0, said so, where too few photos)."""
    people = load_people(os.path.join(REPO, "test", "data", people_set), split)
    images = len(people) // SIDE_BY_SIDE
    refused = not_side_by_side(people_set)
    if refused:
        print("\n" + refused)
        return people, 0
    if not images:
        print("\ntest/data/%s has too few %s photos to set %d side by side"
              % (people_set, split, SIDE_BY_SIDE))
    return people, images


def side_by_side_table(detector, body, people_set: str, split: str,
                       canvases: Optional[Sequence[str]] = None,
                       default_only: bool = True) -> None:
    """Issue 9's several people: the photos of one split of test/data/<people_set>,
    SIDE_BY_SIDE at a time side by side in one image (evaluation.side_by_side),
    mirrored and not, on three canvases (or `canvases`) at the face sizes of 1.5-5.5 m;
    the default stages as photographed (`default_only` is always so here)."""
    canvases = [c for c in CANVASES if not canvases or c in canvases]
    people, images = composite_people(people_set, split)
    if not images:
        return
    print("\n%s, %s (test/data/%s: %d photos), %d side by side in each of %d images "
          "(a composite, each photo the middle of its own placing: augmentation, not "
          "more people), mirrored and not, a 0.5 s stream; default stages as "
          "photographed; hands = every visible hand\n"
          % (PEOPLE_SETS[people_set], split, people_set, images * SIDE_BY_SIDE,
             SIDE_BY_SIDE, images))
    print("| canvas | distance | face recall | faces within 10 frames | hand recall "
          "| hands within 6 frames | false hands / frame | false faces / frame |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")

    def print_row(canvas, distance, r):
        row = r.row()
        print("| %s | %s | %.0f %% | %.0f %% | %.0f %% | %.0f %% | %.2f | %.2f |" % (
            canvas, distance, 100 * row["face_recall"], 100 * row["face_within_10"],
            100 * row["hand_recall"], 100 * row["hand_within_6"],
            row["false_hands_per_frame"], row["false_faces_per_frame"]))

    total = PeopleRecall()
    for canvas in canvases:
        for distance in PEOPLE_DISTANCES:
            r = evaluate_side_by_side(detector, body, people, canvas, distance)
            total.add(r)
            print_row(canvas, "%.1f m" % distance, r)
    print_row("all", "", total)
    print("\ncounts, all cells: %s" % counts_line(total))
    print("\nwhy each hand not reported after 0.5 s was missed (evaluation.MISSES), all "
          "cells: " + ", ".join("%s %d" % (m, total.missed.get(m, 0)) for m in MISSES))


def arrival_table(detector, body, people_set: str, split: str,
                  canvases: Optional[Sequence[str]] = None,
                  timing: Optional[NodeTiming] = None,
                  arrive_frames: Sequence[int] = (ARRIVE_FRAME,)) -> None:
    """Issue 9's newly arrived person: the composites of side_by_side_table, the middle
    photo's share black until its first frame (evaluation.arrival: three frames after
    the body stage's periodic search), then each of the newcomer's faces and hands
    first found by ARRIVAL_MARKS frames of it; the default stages as photographed;
    `timing`: the body stage on the node's clock (evaluation.NodeTiming);
    `arrive_frames`: the black frames before the newcomer, the streams of each summed."""
    canvases = [c for c in CANVASES if not canvases or c in canvases]
    people, images = composite_people(people_set, split)
    if not images:
        return
    print("\n%s, %s (test/data/%s: %d photos), someone arriving: %d side by side in each "
          "of %d images, the middle one black for %s (the others read), "
          "then there for %d; mirrored and not; default stages as photographed; hands = "
          "every visible hand of the newcomer; found by frame N of the arrival\n"
          % (PEOPLE_SETS[people_set], split, people_set, images * SIDE_BY_SIDE,
             SIDE_BY_SIDE, images, " or ".join("%d" % n for n in arrive_frames)
             + " frames" + (", the streams of each summed" if len(arrive_frames) > 1 else ""),
             ARRIVAL_FRAMES))
    if timing is not None:
        print("the body stage on the detector node's clock (evaluation.NodeTiming: %s)\n"
              % ", ".join("%s %.0f" % (f.name, getattr(timing, f.name))
                          for f in dataclasses.fields(timing)))
    print("\n".join(arrival_header()))

    def print_row(canvas, distance, r):
        print("| %s | %s | %s |" % (canvas, distance, arrival_cells(r)))

    total = ArrivalRecall()
    for canvas in canvases:
        for distance in PEOPLE_DISTANCES:
            r = ArrivalRecall()
            for arrive in arrive_frames:
                r.add(evaluate_arrival(detector, body, people, canvas, distance,
                                       arrive=arrive, timing=timing))
            total.add(r)
            print_row(canvas, "%.1f m" % distance, r)
    print_row("all", "", total)
    print("\ncounts, all cells: " + arrival_counts(total))


def people_table(detector, body, people_set: str, split: str,
                 canvases: Optional[Sequence[str]] = None, default_only: bool = False) -> None:
    """Issue 9's other people (test/data/<people_set>): the photos of one split, each
    mirrored and not, on three canvases (or `canvases`) at the face sizes of 1.5-5.5 m.
    `tuning` photos chose parameters; `held-out` ones were not looked at to choose
    anything."""
    canvases = [c for c in CANVASES if not canvases or c in canvases]
    people = load_people(os.path.join(REPO, "test", "data", people_set), split)
    if not people:
        print("\ntest/data/%s has no %s photos" % (people_set, split))
        return
    largest = LARGEST_ENLARGEMENT.get(people_set)
    print("\n%s, %s (test/data/%s: %d photos, %d faces), each placed mirrored and not%s, "
          "a 0.5 s stream; hands = every visible hand; streams: photos placed in the "
          "cell, times two\n"
          % (PEOPLE_SETS[people_set], split, people_set, len(people),
             sum(len(b["faces"]) for _, b in people.values()),
             "" if largest is None else " where enlarged at most %gx" % largest))
    print("| canvas | distance | stages | face recall | faces within 10 frames | hand recall "
          "| hands within 6 frames | false hands / frame | false faces / frame | streams |")
    print("|---|---:|---|---:|---:|---:|---:|---:|---:|---:|")
    totals = {}

    def print_row(canvas, distance, stages, r):
        row = r.row()
        print("| %s | %s | %s | %.0f %% | %.0f %% | %.0f %% | %.0f %% | %.2f | %.2f | %d |" % (
            canvas, distance, stages, 100 * row["face_recall"], 100 * row["face_within_10"],
            100 * row["hand_recall"], 100 * row["hand_within_6"],
            row["false_hands_per_frame"], row["false_faces_per_frame"], r.frames))

    by_canvas = {}   # the default stages' totals on each canvas, as photographed
    for canvas in canvases:
        for distance in PEOPLE_DISTANCES:
            for stages, tracker in (("face + palm + body (default)", body),
                                    ("face + palm", None))[:1 if default_only else 2]:
                r = evaluate_people(detector, tracker, people, canvas, distance,
                                    largest_enlargement=largest)
                totals.setdefault(stages, PeopleRecall()).add(r)
                if tracker is body:
                    by_canvas.setdefault(canvas, PeopleRecall()).add(r)
                print_row(canvas, "%.1f m" % distance, stages, r)
    for stages, r in totals.items():
        print_row("all", "", stages, r)
    print("\ncounts, all cells (for judges: percentages of hundreds of hands hide a few):")
    for stages, r in totals.items():
        print("- %s: %s" % (stages, counts_line(r)))

    print("\nthe same %s %s photos made to look otherwise (evaluation.LOOKS: dim, the "
          "camera's gain up 3x; motion blur, the camera turning 19 deg/s in a 33 ms "
          "exposure), default stages, each canvas over 1.5-5.5 m: augmentation, not more "
          "people\n" % (people_set, split))
    print("| canvas | look | stages | face recall | faces within 10 frames | hand recall "
          "| hands within 6 frames | false hands / frame | false faces / frame | streams |")
    print("|---|---|---|---:|---:|---:|---:|---:|---:|---:|")
    look_totals = {}
    for look in LOOKS[:1] if default_only else LOOKS:
        total = look_totals[look] = PeopleRecall()
        for canvas in canvases:
            if look == LOOKS[0]:
                r = by_canvas[canvas]
            else:
                r = PeopleRecall()
                for distance in PEOPLE_DISTANCES:
                    r.add(evaluate_people(detector, body, people, canvas, distance, look=look,
                                          largest_enlargement=largest))
            total.add(r)
            print_row(canvas, look, "default", r)
        print_row("all", look, "default", total)

    # Each canvas, then all of them: the rows of the last two tables.
    photographed = list(by_canvas.items()) + [("all", look_totals[LOOKS[0]])]
    print("\nthe same %s %s photos as photographed, default stages, by where the hand "
          "is (evaluation.HAND_HEIGHTS, face heights below the nearest face's centre)\n"
          % (people_set, split))
    print("\n".join(height_table(photographed)))

    print("\nthe same %s %s photos as photographed, default stages: why each hand not "
          "reported after 0.5 s was missed (evaluation.MISSES, on the last frame: a hand "
          "box within %.2f hand sizes, a visible wrist's hand there, the body of the person "
          "whose drawn face is nearest read, others' bodies read, none)\n"
          % (people_set, split, NEAR))
    print("| canvas | hands missed | " + " | ".join(MISSES) + " |")
    print("|---|---:|" + "---:|" * len(MISSES))
    for canvas, r in photographed:
        print("| %s | %d | %s |" % (canvas, r.hands - r.hands_found,
                                    " | ".join(str(r.missed.get(m, 0)) for m in MISSES)))


if __name__ == "__main__":
    sys.exit(main())
