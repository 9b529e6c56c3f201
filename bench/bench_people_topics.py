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

Run: make models, then bench/bench_people_topics.py [--people-set hagrid] [--split
tuning]; ~1 s a stream (test/data/people held-out: 270 streams; hagrid: 600)."""
from __future__ import annotations

import argparse
import bisect
import os
import sys
import threading
import time
from typing import Dict, List, Tuple

try:
    import pointing_gesture  # noqa: F401
except ImportError:
    sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "src"))

import numpy as np  # noqa: E402

from private_ros import (CpuMeter, LaunchFailed, host_reference_line,  # noqa: E402
                         host_reference_ms, launch_file, launched)
from pointing_gesture.detection.evaluation import (  # noqa: E402
    CANVASES, PEOPLE_DISTANCES, PEOPLE_SETS, SIDE_BY_SIDE, SPLITS, PeopleRecall,
    acquisition_table, evaluate_people, evaluate_side_by_side, height_table, load_people,
    place, score_stream, side_by_side, side_by_side_groups)

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
FRAMES = 15       # 0.5 s at 30 Hz, as in-process
GAP = 10          # black frames between streams
# pointing.launch's default camera topics (realsense2_camera's)
TOPICS = {"image": "/camera/color/image_raw", "info": "/camera/color/camera_info",
          "depth": "/camera/aligned_depth_to_color/image_raw"}
OPTICAL = "camera_color_optical_frame"


class Collector:
    """Every /detections message, by its image's stamp, and how long after its image
    each /detections and /body_landmarks message came (seconds)."""

    def __init__(self):
        import rospy

        from pointing_gesture.msg import BodyLandmarksArray, DetectionArray, PointingGesture

        self.rospy = rospy
        self.lock = threading.Lock()
        self.by_stamp: Dict[int, list] = {}
        self.detection_lag: List[float] = []
        self.body_lag: List[float] = []
        self.body_runs: List[Tuple[int, int]] = []   # (image stamp, arrival) ns, someone read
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
            self.detection_lag.append(lag)

    def on_gesture(self, msg):
        with self.lock:
            self.gesture_stamps.add(msg.header.stamp.to_nsec())

    def on_bodies(self, msg):
        now = self.rospy.get_rostime()
        lag = now.to_sec() - msg.header.stamp.to_sec()
        with self.lock:
            self.body_lag.append(lag)
            if msg.bodies:
                self.body_runs.append((msg.header.stamp.to_nsec(), now.to_nsec()))


def first_body(body_runs: List[Tuple[int, int]], frame_stamps: List[int]):
    """(the frame, 1 = the stream's first, of the first image a body stage run read
    someone on, the first frame that could use its landmarks: the one after they
    came) in one stream (`frame_stamps`, rising), or None; `body_runs` sorted."""
    at = bisect.bisect_left(body_runs, (frame_stamps[0],))   # body_runs is sorted
    if at == len(body_runs) or body_runs[at][0] > frame_stamps[-1]:
        return None
    image, out = body_runs[at]
    return (bisect.bisect_left(frame_stamps, image) + 1,
            bisect.bisect_right(frame_stamps, out) + 1)


def streams(people, canvases, together: bool = False
            ) -> List[Tuple[str, float, np.ndarray, dict]]:
    """(canvas, distance, image, truth) of each stream, in the order
    evaluation.evaluate_people (`together`: evaluate_side_by_side) plays them."""
    items = side_by_side_groups(people) if together else list(people.values())
    out = []
    for canvas in canvases:
        for distance in PEOPLE_DISTANCES:
            for item in items:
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


def in_process(people, canvases, together: bool = False
               ) -> Dict[Tuple[str, float], PeopleRecall]:
    from pointing_gesture.detection.body import BodyOptions, BodyTracker
    from pointing_gesture.detection.mediapipe import MediapipeDetector, MediapipeOptions
    from pointing_gesture.threads import limit_library_threads

    limit_library_threads()
    models = os.path.join(REPO, ".models")
    detector = MediapipeDetector(MediapipeOptions(models_dir=models))
    body = BodyTracker(BodyOptions(), models)
    evaluate = evaluate_side_by_side if together else evaluate_people
    return {(c, d): evaluate(detector, body, people, c, d)
            for c in canvases for d in PEOPLE_DISTANCES}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--people-set", default="people",
                        choices=sorted(PEOPLE_SETS),
                        help="test/data/<set> (hagrid_samples: tuning photos only)")
    parser.add_argument("--split", default="held-out", choices=SPLITS)
    parser.add_argument("--canvas", action="append", choices=sorted(CANVASES),
                        help="canvases to play (default: all three)")
    parser.add_argument("--detector", action="append", default=[], metavar="NAME=VALUE",
                        help="a detector_node parameter set over config/detector.yaml's "
                             "(for A/B runs; the in-process figures stay the defaults')")
    parser.add_argument("--side-by-side", action="store_true",
                        help="stream the photos %d side by side in one image (several "
                             "people at once; evaluation.side_by_side)" % SIDE_BY_SIDE)
    parser.add_argument("--no-in-process", action="store_true",
                        help="skip the in-process figures of the same streams")
    args = parser.parse_args()
    canvases = args.canvas or list(CANVASES)
    people = load_people(os.path.join(REPO, "test", "data", args.people_set), args.split)
    if not people:
        print("test/data/%s has no %s photos" % (args.people_set, args.split))
        return 1
    played = streams(people, canvases, args.side_by_side)
    if not played:
        print("test/data/%s has too few %s photos to set %d side by side"
              % (args.people_set, args.split, SIDE_BY_SIDE))
        return 1

    host_before = host_reference_ms(os.path.join(REPO, ".models"))
    launch_path = launch_file("$(find pointing_gesture)/launch/pointing.launch",
                              args.detector, prefix="bench_people_topics_")
    stamps: List[List[int]] = []
    try:
        with launched([launch_path], "pointing_gesture_bench_people_topics.log") as log_path:
            import rospy

            rospy.init_node("bench_people_topics", disable_signals=True)
            collector = Collector()
            camera = Camera()
            # Models loading: the first photo until detections come back, then 3 s more.
            warm_canvas, warm_distance, warm, _ = played[0]
            deadline = time.monotonic() + 90
            while not collector.by_stamp:
                if time.monotonic() > deadline:
                    print("no detections arrived: see %s" % log_path)
                    return 1
                camera.publish(warm, warm_canvas, warm_distance)
            for _ in range(90):
                camera.publish(warm, warm_canvas, warm_distance)
            cpu = CpuMeter("this bench (the camera)")
            for canvas, distance, image, _ in played:
                black = np.zeros_like(image)
                for _ in range(GAP):
                    camera.publish(black, canvas, distance)
                stamps.append([camera.publish(image, canvas, distance) for _ in range(FRAMES)])
            cores = cpu.cores()
            time.sleep(1.0)
            with collector.lock:
                answers = dict(collector.by_stamp)
                detection_lag = np.array(collector.detection_lag) * 1000.0
                body_lag = np.array(collector.body_lag) * 1000.0
                body_runs = sorted(collector.body_runs)
                gesture_frames = len(collector.gesture_stamps)
    except LaunchFailed as why:
        print(why)
        return 1
    finally:
        os.remove(launch_path)
    host_after = host_reference_ms(os.path.join(REPO, ".models"))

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
                                                          args.side_by_side)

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
          "| false hands / frame | false faces / frame |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")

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
            totals.add(topics[key])
            if key in reference:
                ref_totals.add(reference[key])
            print("| %s | %.1f m | %s |" % (canvas, distance,
                                            cells(topics[key], reference.get(key))))
    print("| all | | %s |" % cells(totals, ref_totals if reference else None))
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
    print("\npointing_node made gestures of %d frames (warm-up included); CPU while "
          "streaming, %s" % (gesture_frames, CpuMeter.line(cores)))
    print(host_reference_line(host_before, host_after))
    return 0


if __name__ == "__main__":
    sys.exit(main())
