#!/usr/bin/env python3
"""Where the detector node's frame time goes, in-process: the pipeline on a recording's
frames forth and back at 30 Hz stamps, the body stage run between frames when
RunSchedule says (as the node's own thread would; not timed, its landmarks handed to
the next frames), each model's runs and the tracker timed inside each frame.

Profile before optimising: the table says how many runs of each model a frame takes and
what they cost, and the slowest tenth of the frames says which runs make the p95. The
machine is shared and its speed drifts, so read the shares and the runs a frame, and
compare times only with a run in the same minutes (the host reference line). Run:
bench/bench_detector_parts.py --recording d435_two_people [--detector NAME=VALUE]
(needs `make models` and ../shared/testdata). With --arrivals SET, instead of a
recording: test/data/SET's arrival streams of one split (evaluation.arrival; tuning
unless --split says), each after 10 black frames as bench_people_topics.py plays them,
and the body stage's runs timed too (in the node they take the other core).
"""
from __future__ import annotations

import argparse
import os
import sys
import time
from typing import Callable, Dict, Iterable, Iterator, List, Optional, Sequence

import numpy as np

try:
    import pointing_gesture  # noqa: F401
except ImportError:
    sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "src"))

import cv2  # noqa: E402

from pointing_gesture.boxes import HAND  # noqa: E402
from pointing_gesture.detection.body import BodyOptions, BodyTracker, RunSchedule  # noqa: E402
from pointing_gesture.detection.evaluation import (CANVASES, PEOPLE_DISTANCES,  # noqa: E402
                                                   SPLITS, arrival_streams, load_people)
from pointing_gesture.detection.mediapipe import MediapipeDetector, MediapipeOptions  # noqa: E402
from pointing_gesture.detection.pipeline import DetectionPipeline  # noqa: E402
from pointing_gesture.threads import limit_library_threads  # noqa: E402
from pointing_gesture.tracking import TrackerBank, TrackerOptions  # noqa: E402

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
sys.path.insert(0, os.path.join(REPO, "bench"))
from bench_detector import overrides, varied_stream  # noqa: E402
from private_ros import host_reference_ms  # noqa: E402

FRAME = "whole frame"   # the part that is the pipeline's whole frame
BLACK = 10              # black frames before each arrival stream, as bench_people_topics


class PartTimer:
    """Calls and seconds of wrapped methods, counted only inside `frame()`, per frame."""

    def __init__(self):
        self.frames: List[Dict[str, List[float]]] = []   # per frame: part -> call times
        self.inside = False

    def wrap(self, obj, name: str, part: str) -> None:
        """`obj.name` timed as `part` from now on (a stand-in over the bound method)."""
        method = getattr(obj, name)

        def timed(*args, **kwargs):
            start = time.perf_counter()
            try:
                return method(*args, **kwargs)
            finally:
                if self.inside:
                    self.frames[-1].setdefault(part, []).append(time.perf_counter() - start)
        setattr(obj, name, timed)

    def frame(self, work: Callable[..., object], *args):
        """Runs `work(*args)` as one frame, its time the FRAME part; returns what it
        returns."""
        self.frames.append({})
        self.inside = True
        start = time.perf_counter()
        try:
            return work(*args)
        finally:
            self.frames[-1][FRAME] = [time.perf_counter() - start]
            self.inside = False


def parts_table(frames: Sequence[Dict[str, List[float]]], slowest: float = 0.1) -> List[str]:
    """Markdown rows: each part's runs a frame, median ms a run, ms a frame (mean) and
    share of the frame's time, and its runs a frame in the slowest `slowest` of the
    frames (those that make the p95)."""
    totals = np.array([f[FRAME][0] for f in frames]) * 1000.0
    cut = np.quantile(totals, 1.0 - slowest) if len(totals) else 0.0
    slow = [f for f, t in zip(frames, totals) if t >= cut]
    parts = sorted({p for f in frames for p in f if p != FRAME})
    rows = ["| part | runs a frame | ms a run, median | ms a frame, mean | share | runs a "
            "frame, slowest %d %% |" % round(100 * slowest), "|---|---:|---:|---:|---:|---:|"]
    for part in parts:
        calls = [t for f in frames for t in f.get(part, [])]
        per_frame = sum(calls) * 1000.0 / len(frames)
        rows.append("| %s | %.2f | %.2f | %.2f | %.0f %% | %.2f |" % (
            part, len(calls) / len(frames), 1000.0 * float(np.median(calls)), per_frame,
            100.0 * per_frame / max(float(totals.mean()), 1e-9),
            sum(len(f.get(part, [])) for f in slow) / max(len(slow), 1)))
    return rows


def arrival_frames(people_set: str, split: str, canvases: Optional[Sequence[str]] = None
                   ) -> Iterator[np.ndarray]:
    """test/data/`people_set`'s `split` arrival streams on each of `canvases` (default:
    all) and every distance, each after BLACK black frames (the people gone: the tracks
    die), made as played."""
    people = load_people(os.path.join(REPO, "test", "data", people_set), split)
    for canvas in canvases or sorted(CANVASES):
        for distance in PEOPLE_DISTANCES:
            for stream, _ in arrival_streams(people, canvas, distance):
                yield from [np.zeros_like(stream[0])] * BLACK + stream


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--recording", default="d435_two_people",
                        choices=("d435_pointing", "d435_two_people"))
    parser.add_argument("--arrivals", choices=("people", "hagrid"),
                        help="test/data/<set>'s arrival streams instead of a recording")
    parser.add_argument("--split", default="tuning", choices=SPLITS,
                        help="with --arrivals: which half")
    parser.add_argument("--canvas", action="append", choices=sorted(CANVASES),
                        help="with --arrivals: the canvases to play (default: all three)")
    parser.add_argument("--testdata", default=os.path.join(REPO, "..", "shared", "testdata"))
    parser.add_argument("--models", default=os.path.join(REPO, ".models"))
    parser.add_argument("--laps", type=int, default=8, help="passes forth and back")
    parser.add_argument("--warmup", type=int, default=30, help="frames left out first")
    parser.add_argument("--detector", action="append", default=[], metavar="NAME=VALUE",
                        help="a mediapipe backend option other than its default")
    parser.add_argument("--body", action="append", default=[], metavar="NAME=VALUE",
                        help="a body stage option other than its default")
    args = parser.parse_args()
    stream: Iterable[np.ndarray]
    if args.arrivals:
        stream = arrival_frames(args.arrivals, args.split, args.canvas)
        played = "test/data/%s's %s arrival streams (%s)" % (
            args.arrivals, args.split, ", ".join(args.canvas or sorted(CANVASES)))
    else:
        folder = os.path.join(args.testdata, args.recording, "color")
        if not os.path.isdir(folder):
            print("no frames under %s" % folder)
            return 1
        images = [cv2.imread(p) for p in varied_stream(args.testdata, args.recording)]
        if not images or any(i is None for i in images):
            print("cannot read the frames under %s" % folder)
            return 1
        stream = images * args.laps   # forth and back, each lap
        played = "%s forth and back" % args.recording
    limit_library_threads()   # as the nodes do
    detector = MediapipeDetector(MediapipeOptions(
        models_dir=args.models, **overrides(args.detector, MediapipeOptions, "--detector")))
    body = BodyTracker(BodyOptions(**overrides(args.body, BodyOptions, "--body")), args.models)
    pipeline = DetectionPipeline(detector, TrackerBank(TrackerOptions()), body.options,
                                 body.hand_check)
    timer = PartTimer()
    one_face_model = detector.face is detector.face_crop   # face_crop_model empty
    timer.wrap(detector.face.session, "run",
               "face model" if one_face_model else "face model (scan)")
    if not one_face_model:
        timer.wrap(detector.face_crop.session, "run", "face model (crops)")
    timer.wrap(detector.palm.session, "run", "palm model")
    if detector.palm_checker is not None:
        timer.wrap(detector.palm_checker, "landmarks", "palm check")
    if body.hand_check is not None:
        timer.wrap(body.hand_check, "presence", "hand check (in the frame)")
    timer.wrap(pipeline.tracker, "update", "tracker bank")
    timer.wrap(detector, "detect", "detect, all")
    schedule = RunSchedule(body.options.body_rate)
    result = (None, [])
    body_timer = PartTimer()
    for model, name, part in ((body.detector, "detect", "person detector"),
                              (body.landmarker, "landmarks", "pose landmarks")):
        body_timer.wrap(model, name, part)
    if body.hand_check is not None:
        body_timer.wrap(body.hand_check.model, "landmarks", "hand check")
    host_before = host_reference_ms(args.models)
    for i, image in enumerate(stream):
        stamp = i / 30.0
        body_stamp, bodies = result
        fresh = body_stamp is not None and 0 <= stamp - body_stamp <= body.options.body_max_age
        found = timer.frame(pipeline.process, image, stamp, bodies if fresh else [])
        faces = pipeline.faces_seen()
        if schedule.due(stamp, faces, bodies):
            result = (stamp, body_timer.frame(body.update, image, stamp, faces,
                                              [d.box for d in found if d.label == HAND]))
    host_after = host_reference_ms(args.models)
    frames = timer.frames[args.warmup:]
    totals = np.array([f[FRAME][0] for f in frames]) * 1000.0
    print("the detector pipeline in-process on %s (%d frames, %d left out "
          "first), body stage between frames at its schedule, timed apart; %s" % (
              played, len(frames), args.warmup,
              "defaults" if not args.detector + args.body else
              "defaults but " + ", ".join(args.detector + args.body)))
    print()
    print("whole frame: median %.1f ms, p95 %.1f ms" % (np.median(totals),
                                                       np.percentile(totals, 95)))
    print()
    print("\n".join(parts_table(frames)))
    print()
    print("(model parts are onnxruntime's run alone; `detect, all` holds them and the "
          "crops, decoding and NMS)")
    runs = body_timer.frames
    if runs:
        run_ms = np.array([f[FRAME][0] for f in runs]) * 1000.0
        print()
        print("body stage: %d runs (%.2f a frame), median %.1f ms, p95 %.1f ms, max %.0f"
              % (len(runs), len(runs) / len(timer.frames), np.median(run_ms),
                 np.percentile(run_ms, 95), run_ms.max()))
        print()
        print("\n".join(parts_table(runs)))
    print("host reference (palm model, one thread): %.1f ms before, %.1f ms after"
          % (host_before, host_after))
    return 0


if __name__ == "__main__":
    sys.exit(main())
