#!/usr/bin/env python3
"""The whole chain on two cores: roscore, a publisher playing real D435 frames at 30 Hz
(d435_pointing forth and back: varied frames), detector_node, pointing_node and
behaviour_node, all with their defaults, on a private ROS master. Measures, after a
warm-up, what comes out: detections and gestures per second, the latency from the
image's stamp to its detections and to its gesture, and the detector's own time per
frame and drops (from /diagnostics).

Targets: detector >= 29.5 Hz out of 30, image-to-detections p95 <= 40 ms,
image-to-pointing p95 <= 60 ms, detector pipeline p95 <= 25 ms.
Run: make bench (needs `make models` and ../shared/testdata)."""
from __future__ import annotations

import argparse
import json
import os
import sys
import threading
import time

import numpy as np

from private_ros import (CpuMeter, LaunchFailed, host_reference_line, host_reference_ms,
                         launch_file, launched)

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))


class Meter:
    def __init__(self):
        import rospy
        from diagnostic_msgs.msg import DiagnosticArray

        from pointing_gesture.msg import DetectionArray, PointingGesture

        self.rospy = rospy
        self.lock = threading.Lock()
        self.recording = False
        self.detections, self.gestures, self.stats = [], [], {}
        rospy.Subscriber("/detections", DetectionArray, self.on_detections, queue_size=100)
        rospy.Subscriber("/pointing", PointingGesture, self.on_gesture, queue_size=100)
        rospy.Subscriber("/diagnostics", DiagnosticArray, self.on_diagnostics, queue_size=10)

    def on_detections(self, msg):
        now = self.rospy.get_time()
        with self.lock:
            if self.recording:
                self.detections.append((now, now - msg.header.stamp.to_sec()))

    def on_gesture(self, msg):
        now = self.rospy.get_time()
        with self.lock:
            if self.recording:
                self.gestures.append((msg.header.stamp.to_sec(), now - msg.header.stamp.to_sec()))

    def on_diagnostics(self, msg):
        with self.lock:
            if not self.recording:
                return
            for status in msg.status:
                values = {kv.key: kv.value for kv in status.values}
                self.stats.setdefault(status.name, []).append(values)


def column(rows, key):
    return np.array([float(r[key]) for r in rows if key in r])


def hand_models():
    """The hand landmark models `make models` converted (its manifest's), or the default
    alone where there is no manifest yet (`make models` has not run)."""
    try:
        with open(os.path.join(REPO, ".models", "manifest.json")) as f:
            models = json.load(f)["models"]
    except (OSError, ValueError, KeyError):
        return ["hand_landmark_lite"]
    return sorted(name for name in models if name.startswith("hand_landmark")) or [
        "hand_landmark_lite"]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--seconds", type=float, default=40.0)
    parser.add_argument("--warmup", type=float, default=8.0)
    parser.add_argument("--testdata", default=os.path.join(REPO, "..", "shared", "testdata"))
    parser.add_argument("--recording", default="d435_pointing",
                        choices=("d435_pointing", "d435_two_people"),
                        help="the folder of real frames played (d435_two_people: two "
                             "people in every frame; default: the pointing man)")
    parser.add_argument("--body", default="true", choices=("true", "false"),
                        help="the detector's body stage (default: on, as the node's default)")
    parser.add_argument("--hand-check", default="true", choices=("true", "false"),
                        help="the hand check and the person squares (person_tiles_from "
                             "1000, person_tiles_aspect 1.3; default: on, as the node's "
                             "defaults; false: all off)")
    parser.add_argument("--palm-check", default="true", choices=("true", "false"),
                        help="the detector's palm check (default: on, as the node's default)")
    parser.add_argument("--hand-model", default="hand_landmark_lite", choices=hand_models(),
                        help="the hand check's model (default: lite, as the node's default)")
    parser.add_argument("--canvas", default="", choices=("", "1280x720", "640x480", "640x360"),
                        help="the D435 stream the frames are played as (frame_player_node's "
                             "~canvas; default: as recorded, 640x480)")
    parser.add_argument("--detector", action="append", default=[], metavar="NAME=VALUE",
                        help="a detector_node parameter set over config/detector.yaml's "
                             "(an A/B run; e.g. palm_check=false)")
    args = parser.parse_args()
    folder = os.path.abspath(os.path.join(args.testdata, args.recording))
    if not os.path.isdir(folder):
        print("no test frames at %s" % folder)
        return 1
    # Off for --hand-check false, set over config/detector.yaml as --detector pairs are.
    squares_off = ([] if args.hand_check == "true"
                   else ["person_tiles_from=0", "person_tiles_aspect=0"])
    reference_before = host_reference_ms(os.path.join(REPO, ".models"))
    launch_path = launch_file(
        os.path.join(REPO, "bench", "system.launch"), args.detector + squares_off,
        {"folder": folder, "body": args.body, "hand_check": args.hand_check,
         "palm_check": args.palm_check, "canvas": args.canvas,
         "hand_landmark_model": args.hand_model}, prefix="bench_system_")
    try:
        with launched([launch_path], "pointing_gesture_bench_system.log") as log_path:
            import rospy

            rospy.init_node("bench_system", disable_signals=True)
            meter = Meter()
            start = time.monotonic()
            while not meter.detections and time.monotonic() - start < 60:  # models loading
                with meter.lock:
                    meter.recording = True
                time.sleep(0.2)
            time.sleep(args.warmup)
            with meter.lock:
                meter.detections, meter.gestures, meter.stats = [], [], {}
            cpu = CpuMeter("this bench (subscriber)")
            time.sleep(args.seconds)
            with meter.lock:
                meter.recording = False
                detections, gestures, stats = meter.detections, meter.gestures, meter.stats
            cores = cpu.cores()
    except LaunchFailed as why:
        print(why)
        return 1
    finally:
        os.remove(launch_path)
    reference_after = host_reference_ms(os.path.join(REPO, ".models"))
    if len(detections) < 2:
        print("no detections arrived: see %s" % log_path)
        return 1
    det = next((v for k, v in stats.items() if k.endswith("detector_node: frames")), [])
    body = next((v for k, v in stats.items() if k.endswith("detector_node body: frames")), [])
    hz = (len(detections) - 1) / (detections[-1][0] - detections[0][0])
    det_latency = np.array([d[1] for d in detections]) * 1000.0
    gesture_latency = np.array([g[1] for g in gestures]) * 1000.0
    processing_p95 = column(det, "processing ms p95")
    processing_median = column(det, "processing ms median")
    dropped = column(det, "frames dropped per second")
    print("whole chain on %d CPU(s): roscore, 30 Hz real frames (%s, varied, %s), detector "
          "(body stage %s%s, palm check %s), pointing and behaviour nodes, %s; %.0f s "
          "after %.0f s warm-up\n"
          % (os.cpu_count(), args.recording, args.canvas or "as recorded",
             "on" if args.body == "true" else "off",
             ", hand check (%s) and person tiles %s"
             % (args.hand_model, "on" if args.hand_check == "true" else "off"),
             "on" if args.palm_check == "true" else "off",
             "defaults" if not args.detector else "defaults but " + ", ".join(args.detector),
             args.seconds, args.warmup))
    print("| measure | median | p95 | target | met |")
    print("|---|---:|---:|---:|:---:|")

    def row(name, median, p95, target, ok):
        print("| %s | %s | %s | %s | %s |" % (name, median, p95, target, "yes" if ok else "NO"))

    row("detector out, Hz", "%.1f" % hz, "", ">= 29.5", hz >= 29.5)
    row("image to detections, ms", "%.0f" % np.median(det_latency),
        "%.0f" % np.percentile(det_latency, 95), "p95 <= 40", np.percentile(det_latency, 95) <= 40)
    if gestures:
        row("image to pointing, ms", "%.0f" % np.median(gesture_latency),
            "%.0f" % np.percentile(gesture_latency, 95), "p95 <= 60",
            np.percentile(gesture_latency, 95) <= 60)
    else:
        row("image to pointing, ms", "no gestures", "", "p95 <= 60", False)
    if processing_p95.size:
        # Per-second p95s from /diagnostics: their median, and the worst second.
        row("detector pipeline per frame, ms (per-second p95: median, worst)",
            "%.1f" % np.median(processing_p95), "%.1f" % processing_p95.max(), "p95 <= 25",
            np.median(processing_p95) <= 25)
        print("\ndetector per-frame median %.1f ms; frames dropped %.2f per second (newest "
              "frame kept, counted on /diagnostics)" % (np.median(processing_median),
                                                       dropped.mean() if dropped.size else 0))
    if body:
        print("body stage (own thread): %.1f runs per second, %.1f ms median, per-second p95 "
              "median %.1f ms" % (np.median(column(body, "frames processed per second")),
                                  np.median(column(body, "processing ms median")),
                                  np.median(column(body, "processing ms p95"))))
    print("\nCPU while recording, %s; all %.2f" % (CpuMeter.line(cores), sum(cores.values())))
    print(host_reference_line(reference_before, reference_after))
    return 0


if __name__ == "__main__":
    sys.exit(main())
