"""detector_node: hands and faces in the RGB image, tracked, as DetectionArray."""
from __future__ import annotations

import os
import threading
import time
import traceback

import cv2
import numpy as np
import rospy
from cv_bridge import CvBridge
from sensor_msgs.msg import CompressedImage, Image

from pointing_gesture.msg import BodyLandmarksArray, DetectionArray

from ..detection.base import ModelError
from ..detection.body import BodyOptions, BodyTracker, RunSchedule
from ..detection.pipeline import BACKENDS, DetectionPipeline
from ..boxes import FACE, HAND
from ..latest import LatestWorker
from ..tracking import TrackerOptions
from .conversions import (UNNAMED_COLOUR, bgr_from_compressed, bgr_from_msg, bodies_to_msg,
                          detections_to_msg)
from .health import FrameHealth
from .throttled_log import ThrottledLog
from .node import IMAGE_BUFF_SIZE, run
from .params import ParamError, ParamReader


def default_models_dir() -> str:
    import rospkg

    return os.path.join(rospkg.RosPack().get_path("pointing_gesture"), ".models")


def draw(image: np.ndarray, detections) -> np.ndarray:
    out = image.copy()
    for d in detections:
        colour = (60, 200, 255) if d.label == FACE else (80, 255, 80)
        b = d.box
        p0 = (int(b.cx - b.width / 2), int(b.cy - b.height / 2))
        p1 = (int(b.cx + b.width / 2), int(b.cy + b.height / 2))
        cv2.rectangle(out, p0, p1, colour, 2)
        text = "%s %.2f #%d" % ("face" if d.label == FACE else "hand", d.score, d.track_id)
        cv2.putText(out, text, (p0[0], max(p0[1] - 4, 10)), cv2.FONT_HERSHEY_SIMPLEX, 0.45,
                    colour, 1, cv2.LINE_AA)
    return out


class DetectorNode:
    """The subscriber callback only keeps the newest image; one worker thread runs the
    detector on it. A frame that a newer one replaced before the worker got to it,
    or that is older than `max_age` when its turn comes, is dropped and counted on
    /diagnostics: the node never falls behind the camera."""

    def __init__(self):
        self.log = ThrottledLog("detector_node")
        reader = ParamReader()
        backend = reader.choice("backend", "mediapipe", sorted(BACKENDS))
        options_cls = BACKENDS[backend][1]
        for _, other in BACKENDS.values():   # the other backends' options are known too
            reader.accept(other)
        extra = {}
        if hasattr(options_cls, "models_dir") and not reader.get("models_dir", ""):
            extra["models_dir"] = default_models_dir()
        detector_options = reader.options(options_cls, **extra)
        track = reader.get("track", True)
        tracker_options = reader.options(TrackerOptions) if track else None
        reader.accept(TrackerOptions)
        self.max_age = reader.get("max_age", 0.25)
        if not self.max_age > 0:
            raise ParamError("max_age", "must be positive, not %r" % self.max_age)
        transport = reader.choice("image_transport", "raw", ["compressed", "raw"])
        body_options = reader.options(BodyOptions)
        reader.warn_unused("detector_node")
        self.bridge = CvBridge()
        self.health = FrameHealth("detector_node")
        self.last_stamp = None
        self.body = BodyStage(body_options, getattr(detector_options, "models_dir", "")
                              or default_models_dir(), self.health, self.log) \
            if body_options.body else None
        self.pipeline = DetectionPipeline.from_options(
            detector_options, tracker_options, body_options,
            self.body.tracker.hand_check if self.body is not None else None)
        self.pub = rospy.Publisher("detections", DetectionArray, queue_size=2)
        self.debug_pub = rospy.Publisher("~debug_image", Image, queue_size=1)
        # Everything above exists before the first callback can run.
        self.worker = LatestWorker(self.process, self.health.replaced_frame, "detector")
        # image_transport's naming: the compressed stream is the (remapped) base topic
        # with /compressed after it, which a remap of the base alone does not reach.
        topic = rospy.resolve_name("rgb/image_rect_color")
        if transport == "compressed":
            topic, msg_type, self.decode = topic + "/compressed", CompressedImage, \
                bgr_from_compressed
        else:
            msg_type, self.decode = Image, bgr_from_msg
        self.sub = rospy.Subscriber(topic, msg_type, self.on_image, queue_size=1,
                                    buff_size=IMAGE_BUFF_SIZE)
        rospy.on_shutdown(self.shutdown)
        rospy.loginfo("detector_node: %s backend, listening on %s", backend, topic)

    def on_image(self, msg):
        self.worker.offer(msg)

    def is_stale(self, msg) -> bool:
        now = rospy.get_rostime()
        age = (now - msg.header.stamp).to_sec()
        if now.is_zero() or msg.header.stamp.is_zero() or age <= self.max_age:
            return False
        self.log.warn("dropped images older than max_age=%.2f s (this one %.2f s)"
                      % (self.max_age, age))
        self.health.dropped_frame("image %.2f s old when its turn came" % age)
        return True

    def restart_on_time_jump(self, stamp: float) -> None:
        """A stamp well before the last one (a bag looping, a simulator reset): the
        tracks belong to another time, so start again."""
        if self.last_stamp is not None and stamp < self.last_stamp - 0.5:
            self.log.warn("image stamps went back %.1f s: tracks reset"
                          % (self.last_stamp - stamp))
            self.pipeline.reset()
            if self.body is not None:
                self.body.reset()
        self.last_stamp = stamp

    def process(self, msg):
        start = time.perf_counter()
        try:
            if self.is_stale(msg):
                return
            image = self.decode(msg)
            if getattr(msg, "encoding", "") in UNNAMED_COLOUR:
                self.log.warn("image encoding %s names no channel order: read as %s "
                              "(publish bgr8 or rgb8 to say which)"
                              % (msg.encoding, UNNAMED_COLOUR[msg.encoding]))
            stamp = msg.header.stamp.to_sec()
            self.restart_on_time_jump(stamp)
            bodies = self.body.newest(stamp) if self.body is not None else ()
            detections = self.pipeline.process(image, stamp, bodies)
            if self.body is not None:
                # After the frame, not beside it: the body stage then runs in the gap
                # before the next frame instead of taking a core from the palm model.
                self.body.offer(image, msg.header, self.pipeline.faces_seen(),
                                [d.box for d in detections if d.label == HAND])
        except (ValueError, TypeError) as why:
            self.log.error("frame skipped: %s" % why)
            self.health.dropped_frame(str(why))
            return
        except Exception as why:  # noqa: BLE001 - keep serving later frames
            self.log.error("frame skipped after an error:\n%s" % traceback.format_exc())
            self.health.dropped_frame("error: %s" % why)
            return
        self.health.processed_frame(time.perf_counter() - start)
        self.pub.publish(detections_to_msg(detections, msg.header))
        if self.debug_pub.get_num_connections():
            debug = self.bridge.cv2_to_imgmsg(draw(image, detections), "bgr8")
            debug.header = msg.header
            self.debug_pub.publish(debug)

    def shutdown(self):
        self.sub.unregister()
        self.worker.close()
        if self.body is not None:
            self.body.close()


class BodyStage:
    """BlazePose in a thread of its own, at most `body_rate` times a second, on the
    newest image the detector has decoded; the detector takes its newest landmarks
    while they are at most `body_max_age` older than the frame."""

    def __init__(self, options: BodyOptions, models_dir: str, health: FrameHealth,
                 log: ThrottledLog):
        try:
            self.tracker = BodyTracker(options, models_dir)
        except ModelError as why:
            raise ModelError("%s (or set ~body false to run without the body stage)"
                             % why) from why
        self.options, self.log = options, log
        self.health = FrameHealth("detector_node body", beside=health)
        self.lock = threading.Lock()
        self.result = (None, [])       # (stamp, bodies) of the newest run
        self.schedule = RunSchedule(options.body_rate)
        self.reset_wanted = False
        # The landmarks the detector takes, for the pointing node's torso cue and for
        # rviz users.
        self.pub = rospy.Publisher("body_landmarks", BodyLandmarksArray, queue_size=2)
        self.worker = LatestWorker(self.read, lambda: None, "body")

    def offer(self, image: np.ndarray, header, faces=(), hands=()) -> None:
        """Hands the image to the stage if a run is due (image not copied: the
        detector does not write to it), with the faces tracked, born or not (where
        people too small for the whole-image person search may be), and the hands
        reported (whose wrists the hand check need not look at), when RunSchedule
        says a run is due."""
        faces = list(faces)
        with self.lock:
            bodies = self.result[1]
        if not self.schedule.due(header.stamp.to_sec(), faces, bodies):
            return
        self.worker.offer((image, header, faces, list(hands)))

    def newest(self, stamp: float):
        with self.lock:
            body_stamp, bodies = self.result
        if body_stamp is None or not 0 <= stamp - body_stamp <= self.options.body_max_age:
            return ()
        return bodies

    def reset(self) -> None:
        with self.lock:
            self.result = (None, [])
            self.schedule.reset()
            self.reset_wanted = True   # the tracker is the worker's: it resets it

    def read(self, item) -> None:
        image, header, faces, hands = item
        stamp = header.stamp.to_sec()
        start = time.perf_counter()
        try:
            if self.reset_wanted:
                self.reset_wanted = False
                self.tracker.reset()
            bodies = self.tracker.update(image, stamp, faces, hands)
        except Exception as why:  # noqa: BLE001 - the detector goes on without it
            self.log.error("body stage skipped a frame:\n%s" % traceback.format_exc())
            self.health.dropped_frame("error: %s" % why)
            return
        self.health.processed_frame(time.perf_counter() - start)
        self.use(bodies, header)

    def use(self, bodies, header) -> None:
        """Makes `bodies`, of the image of `header`, the detector's newest landmarks
        and publishes them, unless a reset came in the run."""
        stamp = header.stamp.to_sec()
        with self.lock:
            if self.reset_wanted:
                return
            self.result = (stamp, bodies)
        self.pub.publish(bodies_to_msg(bodies, header))

    def close(self) -> None:
        self.worker.close()


def main():
    run("detector_node", DetectorNode, (ModelError, ValueError, TypeError), "cannot start")
