#!/usr/bin/env python3
"""Issue 9's other people through the nodes' topics, as an independent check runs
them: `roslaunch pointing_gesture pointing.launch` with its defaults (detector_node
with the body stage in its own thread, pointing_node beside it) on a private ROS
master, and a publisher streaming each labelled photo (test/data/<set>, one split),
placed on a D435 canvas at the face size of 1.5-5.5 m, mirrored and not, for 0.5 s
at 30 Hz, then 10 black frames (the person gone: every track dies) before the next,
with a camera_info and a depth image of each frame (a flat wall at the stream's
distance: the photos have none) and the camera's mount on tf, so the pointing node
receives and works on every frame as on a robot and takes its share of the cores.
Each stream is scored from the /detections of its own images, as
bench/bench_detector.py scores the same streams in-process (evaluation.score_stream):
a frame the node dropped (it keeps the newest image) counts as not found on that
frame, and the newest answer of the stream gives recall and false boxes. Prints the
in-process figures of the same streams beside these (unless --no-in-process), the
share of hands first reported by each frame of a stream both ways, and the frame the
first body stage run that read someone came of use on.

With --arrival, someone arriving (evaluation.arrival): each side-by-side composite's
middle photo black for 33 frames, then there for 30, and the newcomer's faces and
hands first found by frame 6, 10, 15 and 30 of the arrival, as bench_detector.py
--arrival counts them in-process; --details PATH writes each arrival stream's
first-found frames (JSON lines) for tracing where a newcomer's frames go.

Run: make models, then bench/bench_people_topics.py [--people-set hagrid] [--split
tuning] [--side-by-side | --arrival]; ~1 s a stream (test/data/people held-out: 270
streams; hagrid: 600), ~2.4 s an arrival (90 and 180)."""
from __future__ import annotations

import argparse
import bisect
import json
import os
import sys
import threading
import time
from dataclasses import dataclass
from typing import Dict, Iterable, List, Optional, Tuple

try:
    import pointing_gesture  # noqa: F401
except ImportError:
    sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "src"))

import numpy as np  # noqa: E402

from private_ros import (CpuMeter, LaunchFailed, host_reference_line,  # noqa: E402
                         host_reference_ms, launch_file, launched)
from pointing_gesture.detection.evaluation import (  # noqa: E402
    ARRIVAL_FRAMES, ARRIVE_FRAME, CANVASES, LARGEST_ENLARGEMENT, PEOPLE_DISTANCES,
    PEOPLE_SETS, REPORT_ONLY, SIDE_BY_SIDE, SPLITS, ArrivalRecall, PeopleRecall,
    acquisition_table, arrival_cells, arrival_counts, arrival_header, arrival_streams,
    evaluate_arrival, evaluate_people, evaluate_side_by_side, first_found, height_table,
    load_people, not_side_by_side, place, placeable, score_arrival, score_stream,
    side_by_side, side_by_side_groups)
from pointing_gesture.boxes import FACE, HAND  # noqa: E402

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
FRAMES = 15       # 0.5 s at 30 Hz, as in-process
GAP = 10          # black frames between streams
# pointing.launch's default camera topics (realsense2_camera's)
TOPICS = {"image": "/camera/color/image_raw", "info": "/camera/color/camera_info",
          "depth": "/camera/aligned_depth_to_color/image_raw"}
OPTICAL = "camera_color_optical_frame"


class Collector:
    """Every /detections message and how long after its image it came (seconds), by
    its image's stamp, and the same lags of the /body_landmarks messages."""

    def __init__(self):
        import rospy

        from pointing_gesture.msg import BodyLandmarksArray, DetectionArray, PointingGesture

        self.rospy = rospy
        self.lock = threading.Lock()
        self.by_stamp: Dict[int, list] = {}
        self.lag_by_stamp: Dict[int, float] = {}   # seconds
        self.body_lag: List[float] = []
        # (image stamp, arrival) ns and how many bodies, of each run that read someone
        self.body_runs: List[Tuple[int, int, int]] = []
        self.gesture_stamps: set = set()   # frames the pointing node made gestures of
        self.subs = [rospy.Subscriber("/pointing", PointingGesture, self.on_gesture,
                                      queue_size=200),
                     rospy.Subscriber("/detections", DetectionArray, self.on_detections,
                                      queue_size=200),
                     rospy.Subscriber("/body_landmarks", BodyLandmarksArray, self.on_bodies,
                                      queue_size=200)]

    def on_detections(self, msg):
        from pointing_gesture.ros.conversions import detections_from_msg

        detections, _ = detections_from_msg(msg)
        lag = self.rospy.get_time() - msg.header.stamp.to_sec()
        with self.lock:
            self.by_stamp[msg.header.stamp.to_nsec()] = detections
            self.lag_by_stamp[msg.header.stamp.to_nsec()] = lag

    def on_gesture(self, msg):
        with self.lock:
            self.gesture_stamps.add(msg.header.stamp.to_nsec())

    def on_bodies(self, msg):
        now = self.rospy.get_rostime()
        lag = now.to_sec() - msg.header.stamp.to_sec()
        with self.lock:
            self.body_lag.append(lag)
            if msg.bodies:
                self.body_runs.append((msg.header.stamp.to_nsec(), now.to_nsec(),
                                       len(msg.bodies)))


def runs_in(body_runs: List[Tuple[int, int, int]], frame_stamps: List[int]
            ) -> List[Tuple[int, int, int]]:
    """The body stage runs that read someone on one of `frame_stamps` (rising), as
    (image frame, first frame after the run came, bodies), 1 = the first of them;
    `body_runs` sorted."""
    if not frame_stamps:
        return []
    lo = bisect.bisect_left(body_runs, (frame_stamps[0],))
    hi = bisect.bisect_right(body_runs, (frame_stamps[-1], float("inf")))
    return [(bisect.bisect_left(frame_stamps, image) + 1,
             bisect.bisect_right(frame_stamps, out) + 1, count)
            for image, out, count in body_runs[lo:hi]]


def first_body(body_runs: List[Tuple[int, int, int]], frame_stamps: List[int]):
    """(the frame, 1 = the stream's first, of the first image a body stage run read
    someone on, the first frame that could use its landmarks: the one after they
    came) in one stream (`frame_stamps`, rising), or None; `body_runs` sorted."""
    runs = runs_in(body_runs, frame_stamps)
    return runs[0][:2] if runs else None


def newcomer_read(body_runs: List[Tuple[int, int, int]], frame_stamps: List[int],
                  arrive: int):
    """In one arrival stream (`frame_stamps`, rising; the newcomer from index
    `arrive`): (the frame of the arrival, 1 = its first, of the image of the first body
    stage run there that gave more bodies than the last run before it, and the first
    frame that could use its landmarks), or None; `body_runs` sorted."""
    earlier = runs_in(body_runs, frame_stamps[:arrive])
    before = earlier[-1][2] if earlier else 0
    return next((run[:2] for run in runs_in(body_runs, frame_stamps[arrive:])
                 if run[2] > before), None)


def streams(people, canvases, together: bool = False,
            largest_enlargement: Optional[float] = None
            ) -> List[Tuple[str, float, np.ndarray, dict]]:
    """(canvas, distance, image, truth) of each stream, in the order
    evaluation.evaluate_people (`together`: evaluate_side_by_side) plays them; a photo
    enlarged more than `largest_enlargement` to stand at a distance is not played there."""
    items = side_by_side_groups(people) if together else list(people.values())
    out = []
    for canvas in canvases:
        for distance in PEOPLE_DISTANCES:
            for item in items:
                if not together and not placeable(item[1], canvas, distance,
                                                  largest_enlargement):
                    continue
                for mirror in (False, True):
                    if together:
                        image, truth = side_by_side(item, canvas, distance, mirror)
                    else:
                        image, truth = place(item[0], item[1], canvas, distance, mirror)
                    out.append((canvas, distance, image, truth))
    return out


class Camera:
    """A D435 as pointing.launch expects it: colour image, camera_info, depth registered
    to the colour (a flat wall at the stream's distance) and the mount on tf."""

    def __init__(self):
        import rospy
        import tf2_ros
        from cv_bridge import CvBridge
        from sensor_msgs.msg import CameraInfo, Image

        from pointing_gesture.geometry import level_camera_to_ground
        from pointing_gesture.ros.conversions import transform_msg

        self.rospy, self.bridge = rospy, CvBridge()
        self.pubs = {key: rospy.Publisher(topic, CameraInfo if key == "info" else Image,
                                          queue_size=1) for key, topic in TOPICS.items()}
        self.static_tf = tf2_ros.StaticTransformBroadcaster()
        self.static_tf.sendTransform(transform_msg(level_camera_to_ground(1.0, 0.0),
                                                   "base_footprint", OPTICAL, rospy.Time.now()))
        self.rate = rospy.Rate(30)
        self.context: Dict[Tuple[str, float], tuple] = {}

    def info_and_depth(self, canvas: str, distance: float):
        """The stream's camera_info and wall depth, made once a stream."""
        if (canvas, distance) not in self.context:
            from pointing_gesture.camera import PinholeCamera
            from pointing_gesture.ros.conversions import camera_info_msg

            width, height, focal = CANVASES[canvas]
            camera = PinholeCamera(focal, focal, (width - 1) / 2.0, (height - 1) / 2.0,
                                   width, height)
            wall = np.full((height, width), int(round(distance * 1000)), np.uint16)
            self.context[(canvas, distance)] = (
                camera_info_msg(camera, self.rospy.Header(frame_id=OPTICAL)),
                self.bridge.cv2_to_imgmsg(wall, "16UC1"))
        return self.context[(canvas, distance)]

    def publish(self, image: np.ndarray, canvas: str, distance: float) -> int:
        """One frame, stamped now, at 30 Hz; returns its stamp in ns."""
        info, depth = self.info_and_depth(canvas, distance)
        msg = self.bridge.cv2_to_imgmsg(image, "bgr8")
        header = self.rospy.Header(stamp=self.rospy.Time.now(), frame_id=OPTICAL)
        for key, m in (("info", info), ("image", msg), ("depth", depth)):
            m.header = header
            self.pubs[key].publish(m)
        self.rate.sleep()
        return header.stamp.to_nsec()


@dataclass
class Run:
    """What came back from streaming through the nodes: each stream's frame stamps
    (ns, in order), every /detections answer and its lag (ms) by its image's stamp,
    the body stage's lags (ms), its runs that read someone ((image stamp, arrival) ns,
    sorted), how many frames the pointing node made gestures of, the cores the camera
    took and the host reference before and after."""
    stamps: List[List[int]]
    answers: Dict[int, list]
    lag_by_stamp: Dict[int, float]
    body_lag: np.ndarray
    body_runs: List[Tuple[int, int, int]]
    gesture_frames: int
    cores: dict
    host_before: float
    host_after: float

    @property
    def detection_lag(self) -> np.ndarray:
        """Every /detections answer's lag (ms), warm-up included."""
        return np.array(list(self.lag_by_stamp.values()))

    def closing_lines(self) -> str:
        return ("\npointing_node made gestures of %d frames (warm-up included); CPU while "
                "streaming, %s\n%s" % (self.gesture_frames, CpuMeter.line(self.cores),
                                       host_reference_line(self.host_before,
                                                           self.host_after)))


def through_nodes(detector_params: List[str], warm: Tuple[str, float, np.ndarray],
                  played: Iterable[Tuple[str, float, List[np.ndarray]]]) -> Optional[Run]:
    """pointing.launch with its defaults (but `detector_params`, NAME=VALUE) on a
    private master, warmed on `warm` (canvas, distance, image) until detections come
    and 3 s more, then each of `played` ((canvas, distance, frames)) after GAP black
    frames, at 30 Hz; None, said why, where the launch or the detections fail."""
    host_before = host_reference_ms(os.path.join(REPO, ".models"))
    launch_path = launch_file("$(find pointing_gesture)/launch/pointing.launch",
                              detector_params, prefix="bench_people_topics_")
    stamps: List[List[int]] = []
    try:
        with launched([launch_path], "pointing_gesture_bench_people_topics.log") as log_path:
            import rospy

            rospy.init_node("bench_people_topics", disable_signals=True)
            collector = Collector()
            camera = Camera()
            # Models loading: the first photo until detections come back, then 3 s more.
            warm_canvas, warm_distance, warm_image = warm
            deadline = time.monotonic() + 90
            while not collector.by_stamp:
                if time.monotonic() > deadline:
                    print("no detections arrived: see %s" % log_path)
                    return None
                camera.publish(warm_image, warm_canvas, warm_distance)
            for _ in range(90):
                camera.publish(warm_image, warm_canvas, warm_distance)
            cpu = CpuMeter("this bench (the camera)")
            for canvas, distance, frames in played:
                black = np.zeros_like(frames[0])
                for _ in range(GAP):
                    camera.publish(black, canvas, distance)
                stamps.append([camera.publish(image, canvas, distance) for image in frames])
            cores = cpu.cores()
            time.sleep(1.0)
            with collector.lock:
                answers = dict(collector.by_stamp)
                lag_by_stamp = {k: v * 1000.0 for k, v in collector.lag_by_stamp.items()}
                body_lag = np.array(collector.body_lag) * 1000.0
                body_runs = sorted(collector.body_runs)
                gesture_frames = len(collector.gesture_stamps)
    except LaunchFailed as why:
        print(why)
        return None
    finally:
        os.remove(launch_path)
    return Run(stamps, answers, lag_by_stamp, body_lag, body_runs,
               gesture_frames, cores, host_before, host_reference_ms(os.path.join(REPO, ".models")))


def in_process_stages():
    """The detector and body stage with their defaults, as bench_detector.py plays
    them in-process."""
    from pointing_gesture.detection.body import BodyOptions, BodyTracker
    from pointing_gesture.detection.mediapipe import MediapipeDetector, MediapipeOptions
    from pointing_gesture.threads import limit_library_threads

    limit_library_threads()
    models = os.path.join(REPO, ".models")
    return (MediapipeDetector(MediapipeOptions(models_dir=models)),
            BodyTracker(BodyOptions(), models))


def in_process(people, canvases, together: bool = False,
               largest_enlargement: Optional[float] = None
               ) -> Dict[Tuple[str, float], PeopleRecall]:
    detector, body = in_process_stages()
    if together:
        return {(c, d): evaluate_side_by_side(detector, body, people, c, d)
                for c in canvases for d in PEOPLE_DISTANCES}
    return {(c, d): evaluate_people(detector, body, people, c, d,
                                    largest_enlargement=largest_enlargement)
            for c in canvases for d in PEOPLE_DISTANCES}


def arrival_details(canvas: str, distance: float, newcomer: dict,
                    outputs: List[list], read: Optional[Tuple[int, int]],
                    lags: List[Optional[float]], body_runs: List[Tuple[int, int, int]]
                    ) -> dict:
    """One arrival stream for --details: the frame (1 = the arrival's first) each of
    the newcomer's faces and hands was first found on (None: not by the stream's
    end), the newcomer's first body run's image and first-use frames, each arrival
    frame's image to /detections lag (ms; None: dropped), and each body stage run that
    read someone there as (image frame, first frame after it came, bodies)."""
    def firsts(key: str, label: int) -> List[Optional[int]]:
        return [first_found(b, outputs, label) for b in newcomer[key]]

    return {"canvas": canvas, "distance": distance, "faces": firsts("faces", FACE),
            "hands": firsts("hands", HAND), "body_read": list(read) if read else None,
            "lag_ms": [None if lag is None else round(lag, 1) for lag in lags],
            "body_runs": [list(r) for r in body_runs]}


def canvas_lags(canvas: str, newcomers: List[Tuple[str, float, dict]], run: Run) -> str:
    """Image to /detections median / p95 and frames dropped over the arrival frames of
    the streams on `canvas` (`newcomers` in the streams' order)."""
    stamps = [s for (c, _, _), frames in zip(newcomers, run.stamps) if c == canvas
              for s in frames[ARRIVE_FRAME:]]
    lags = [run.lag_by_stamp[s] for s in stamps if s in run.lag_by_stamp]
    if not lags:
        return "%s none answered" % canvas
    return "%s %.0f / %.0f ms, %d dropped" % (canvas, np.median(lags),
                                              np.percentile(lags, 95), len(stamps) - len(lags))


def arrival_through_nodes(args, people, canvases: List[str]) -> int:
    """--arrival: each newcomer's faces and hands first found by each ARRIVAL_MARKS
    frame of their arrival, through the nodes (a dropped frame: not found on it), and
    in-process beside them (evaluation.evaluate_arrival, the same streams)."""
    if not side_by_side_groups(people):
        print("test/data/%s has too few %s photos to set %d side by side"
              % (args.people_set, args.split, SIDE_BY_SIDE))
        return 1
    cells = [(c, d) for c in canvases for d in PEOPLE_DISTANCES]
    newcomers: List[Tuple[str, float, dict]] = []

    def played():
        for canvas, distance in cells:
            for frames, newcomer in arrival_streams(people, canvas, distance):
                newcomers.append((canvas, distance, newcomer))
                yield canvas, distance, frames

    first_frames, _ = next(arrival_streams(people, *cells[0]))
    run = through_nodes(args.detector, (cells[0][0], cells[0][1], first_frames[-1]),
                        played())
    if run is None:
        return 1
    topics: Dict[Tuple[str, float], ArrivalRecall] = {}
    dropped = 0
    details = []
    for (canvas, distance, newcomer), frame_stamps in zip(newcomers, run.stamps):
        outputs = [run.answers.get(s) for s in frame_stamps[ARRIVE_FRAME:]]
        dropped += sum(o is None for o in outputs)
        answered = [o if o is not None else [] for o in outputs]
        topics.setdefault((canvas, distance), ArrivalRecall()).add(
            score_arrival(newcomer, answered))
        if args.details:
            arriving = frame_stamps[ARRIVE_FRAME:]
            details.append(arrival_details(
                canvas, distance, newcomer, answered,
                newcomer_read(run.body_runs, frame_stamps, ARRIVE_FRAME),
                [run.lag_by_stamp.get(s) for s in arriving], runs_in(run.body_runs, arriving)))
    if args.details:
        with open(args.details, "w") as f:
            f.writelines(json.dumps(d) + "\n" for d in details)
    reference: Dict[Tuple[str, float], ArrivalRecall] = {}
    if not args.no_in_process:
        detector, body = in_process_stages()
        reference = {(c, d): evaluate_arrival(detector, body, people, c, d)
                     for c, d in cells}

    print("\n%s, %s (test/data/%s: %d photos), someone arriving through the nodes' topics "
          "(pointing.launch, %s) on %d CPU(s): %d side by side, the middle one black for %d "
          "frames (the others read), then there for %d; %d streams, %d of the arrivals' "
          "frames not answered (dropped)%s; found by frame N of the arrival\n"
          % (args.people_set, args.split, args.people_set, len(people), "defaults"
             if not args.detector else "defaults but " + ", ".join(args.detector),
             os.cpu_count(), SIDE_BY_SIDE, ARRIVE_FRAME, ARRIVAL_FRAMES, len(newcomers),
             dropped, "" if not reference else "; in brackets: in-process, the same streams"))
    print("\n".join(arrival_header()))
    total, ref_total = ArrivalRecall(), ArrivalRecall()
    for canvas, distance in cells:
        total.add(topics[(canvas, distance)])
        if reference:
            ref_total.add(reference[(canvas, distance)])
        print("| %s | %.1f m | %s |" % (canvas, distance, arrival_cells(
            topics[(canvas, distance)], reference.get((canvas, distance)))))
    print("| all | | %s |" % arrival_cells(total, ref_total if reference else None))
    print("\ncounts, all cells, through the nodes: " + arrival_counts(total))
    if reference:
        print("counts, all cells, in-process: " + arrival_counts(ref_total))
    print("\nimage to /detections %.0f / %.0f ms median / p95 (warm-up included)"
          % (np.median(run.detection_lag), np.percentile(run.detection_lag, 95)))
    print("the arrivals' frames, by canvas: " + "; ".join(
        canvas_lags(canvas, newcomers, run) for canvas in canvases))
    read = [r for r in (newcomer_read(run.body_runs, s, ARRIVE_FRAME) for s in run.stamps)
            if r is not None]
    if read:
        image_frames, out_frames = np.array(read).T
        print("the first body stage run giving a body more than before the arrival, in %d "
              "of %d streams: its image arrival frame %.0f (median; p95 %.0f), of use from "
              "frame %.0f (median; p95 %.0f; %d: after the stream); in-process a run is "
              "used from the frame after its own" % (
                  len(read), len(run.stamps), np.median(image_frames),
                  np.percentile(image_frames, 95), np.median(out_frames),
                  np.percentile(out_frames, 95), ARRIVAL_FRAMES + 1))
    print(run.closing_lines())
    return 0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--people-set", default="people",
                        choices=sorted(PEOPLE_SETS),
                        help="test/data/<set> (hagrid_samples: tuning photos only; "
                             "hagrid_example: held-out, for reporting only)")
    parser.add_argument("--split", default="held-out", choices=SPLITS)
    parser.add_argument("--canvas", action="append", choices=sorted(CANVASES),
                        help="canvases to play (default: all three)")
    parser.add_argument("--detector", action="append", default=[], metavar="NAME=VALUE",
                        help="a detector_node parameter set over config/detector.yaml's "
                             "(for A/B runs; the in-process figures stay the defaults')")
    parser.add_argument("--side-by-side", action="store_true",
                        help="stream the photos %d side by side in one image (several "
                             "people at once; evaluation.side_by_side)" % SIDE_BY_SIDE)
    parser.add_argument("--arrival", action="store_true",
                        help="someone arriving: the side-by-side composites with the "
                             "middle photo black until frame %d, then there for %d "
                             "(evaluation.arrival, as bench_detector.py --arrival)"
                             % (ARRIVE_FRAME + 1, ARRIVAL_FRAMES))
    parser.add_argument("--no-in-process", action="store_true",
                        help="skip the in-process figures of the same streams")
    parser.add_argument("--details", metavar="PATH",
                        help="with --arrival: write each stream's first-found frames "
                             "(JSON lines, in the streams' order) to PATH")
    args = parser.parse_args()
    if args.detector and args.people_set in REPORT_ONLY:
        parser.error("test/data/%s is report only (evaluation.REPORT_ONLY): run it with the "
                     "defaults, without --detector" % args.people_set)
    canvases = args.canvas or list(CANVASES)
    people = load_people(os.path.join(REPO, "test", "data", args.people_set), args.split)
    if not people:
        print("test/data/%s has no %s photos" % (args.people_set, args.split))
        return 1
    largest = LARGEST_ENLARGEMENT.get(args.people_set)
    refused = not_side_by_side(args.people_set)
    if refused and (args.arrival or args.side_by_side):
        print(refused)
        return 1
    if args.arrival:
        return arrival_through_nodes(args, people, canvases)
    played = streams(people, canvases, args.side_by_side, largest)
    if not played:
        print("test/data/%s has too few %s photos to set %d side by side"
              % (args.people_set, args.split, SIDE_BY_SIDE))
        return 1

    played_frames = ((canvas, distance, [image] * FRAMES)
                     for canvas, distance, image, _ in played)
    run = through_nodes(args.detector, played[0][:3], played_frames)
    if run is None:
        return 1
    stamps, answers = run.stamps, run.answers
    detection_lag, body_lag, body_runs = run.detection_lag, run.body_lag, run.body_runs

    topics: Dict[Tuple[str, float], PeopleRecall] = {}
    answered = dropped = 0
    first_bodies = [first_body(body_runs, s) for s in stamps]
    for (canvas, distance, _, truth), frame_stamps in zip(played, stamps):
        outputs = [answers.get(s) for s in frame_stamps]
        answered += sum(o is not None for o in outputs)
        dropped += sum(o is None for o in outputs)
        newest = next((o for o in reversed(outputs) if o is not None), [])
        outputs = [o if o is not None else [] for o in outputs]
        outputs[-1] = newest
        topics.setdefault((canvas, distance), PeopleRecall()).add(score_stream(truth, outputs))
    reference = {} if args.no_in_process else in_process(people, canvases,
                                                          args.side_by_side, largest)

    print("\n%s, %s (test/data/%s: %d photos%s), through the nodes' topics (pointing.launch, "
          "%s) on %d CPU(s); %d streams, %d frames answered, %d not (dropped)%s\n"
          % (args.people_set, args.split, args.people_set, len(people),
             ", %d side by side in each image: a composite, augmentation, not more people"
             % SIDE_BY_SIDE if args.side_by_side else "",
             "defaults" if not args.detector else "defaults but " + ", ".join(args.detector),
             os.cpu_count(), len(played), answered, dropped,
             "" if args.no_in_process else "; in brackets: in-process, the same streams"))
    print("| canvas | distance | face recall | faces within 10 frames | hand recall "
          "| hands within 6 frames "
          "| false hands / frame | false faces / frame | streams |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")

    def cells(r: PeopleRecall, ref) -> str:
        row, base = r.row(), ref.row() if ref is not None else None

        def cell(key, percent):
            text = ("%.0f %%" if percent else "%.2f") % (row[key] * (100 if percent else 1))
            if base is None:
                return text
            return text + (" (%.0f %%)" if percent else " (%.2f)") % (
                base[key] * (100 if percent else 1))
        return " | ".join([cell("face_recall", True), cell("face_within_10", True),
                           cell("hand_recall", True),
                           cell("hand_within_6", True), cell("false_hands_per_frame", False),
                           cell("false_faces_per_frame", False)])

    totals, ref_totals = PeopleRecall(), PeopleRecall()
    for canvas in canvases:
        for distance in PEOPLE_DISTANCES:
            key = (canvas, distance)
            topics.setdefault(key, PeopleRecall())   # a cell no photo could be placed in
            if key in reference:
                ref_totals.add(reference[key])
            totals.add(topics[key])
            print("| %s | %.1f m | %s | %d |" % (canvas, distance,
                                                 cells(topics[key], reference.get(key)),
                                                 topics[key].frames))
    print("| all | | %s | %d |" % (cells(totals, ref_totals if reference else None),
                                   totals.frames))
    print("\nimage to /detections %.0f / %.0f ms median / p95 (warm-up included); a body "
          "stage run's /body_landmarks %.0f / %.0f ms after its image (%d runs): the "
          "detector uses a run from the first frame after it is out"
          % (np.median(detection_lag), np.percentile(detection_lag, 95),
             np.median(body_lag) if body_lag.size else float("nan"),
             np.percentile(body_lag, 95) if body_lag.size else float("nan"), body_lag.size))

    print("\nhands first reported by each frame of a stream (its first at 0 ms), through "
          "the nodes%s\n" % ("" if not reference else " and in-process"))
    rows = [("through the nodes", totals)] + ([("in-process", ref_totals)] if reference else [])
    print("\n".join(acquisition_table(rows)))
    read = [b for b in first_bodies if b is not None]
    if read:
        image_frames, out_frames = np.array(read).T
        print("\nthe first body stage run that read someone, in %d of %d streams: from "
              "frame %.0f (median; p95 %.0f), of use from frame %.0f (median; p95 %.0f; "
              "16: after the stream); in-process a run is used from the frame after its own"
              % (len(read), len(first_bodies), np.median(image_frames),
                 np.percentile(image_frames, 95), np.median(out_frames),
                 np.percentile(out_frames, 95)))
    print("\nhands by where they are (evaluation.HAND_HEIGHTS, face heights below the "
          "nearest face's centre), through the nodes\n")
    by_canvas = {}
    for (canvas, _), r in topics.items():
        by_canvas.setdefault(canvas, PeopleRecall()).add(r)
    print("\n".join(height_table([(c, by_canvas[c]) for c in canvases] + [("all", totals)])))
    print(run.closing_lines())
    return 0


if __name__ == "__main__":
    sys.exit(main())
