"""pointing_node: synced RGB-D frames (the colour camera's camera_info, the depth
registered to it, the detections made in its image) in, PointingGesture out."""
from __future__ import annotations

import math
import time
import traceback

import message_filters
import rospy
import tf2_ros
from sensor_msgs.msg import CameraInfo, Image, PointCloud2
from visualization_msgs.msg import MarkerArray

from pointing_gesture.msg import BodyLandmarksArray, DetectionArray, PointingGesture

from ..geometry import level_camera_to_ground
from ..gesture import GestureEstimator
from ..latest import LatestWorker
from . import params
from .health import FrameHealth
from .throttled_log import ThrottledLog
from .node import IMAGE_BUFF_SIZE, run
from .sync import FrameSynchronizer
from .conversions import (InputError, bodies_from_msg, camera_from_msg, depth_from_msg,
                          detections_from_msg, gesture_to_msg, is_finite_msg,
                          transform_from_msg)
from .visualization import cluster_cloud, gesture_markers

# Not the colour image itself: its detections, stamp, frame and size (camera_info's) are
# all the node needs, and receiving a 1280x720 image 30 times a second took a third of
# a core in rospy (bench/bench_system.py's CPU line).
INPUTS = ("rgb/camera_info", "depth_registered/image_rect", "detections")
MAX_FUTURE = 1.0   # seconds: a stamp this far ahead of the clock is not a camera's


class StaleFrame(Exception):
    """A frame older than max_age: its gestures would arrive too late to act on."""


class StampGate(message_filters.SimpleFilter):
    """One input of the synchronizer, subscribed here so that each message is seen
    before the synchronizer keeps it: `admit(topic, msg)` says whether it may pass.
    (The synchronizer keeps its newest stamps; a few stamped in the future
    would push every real message out of its queues for good.)"""

    def __init__(self, topic, msg_type, admit, queue_size, buff_size=65536):
        super().__init__()
        self.topic, self.admit = topic, admit
        self.sub = rospy.Subscriber(topic, msg_type, self.on_message, queue_size=queue_size,
                                    buff_size=buff_size)

    def on_message(self, msg):
        if self.admit(self.topic, msg):
            self.signalMessage(msg)

    def unregister(self):
        self.sub.unregister()


class PointingNode:
    """The synchronizer's callback only keeps the newest synced frame; one worker
    thread turns it into gestures. A frame replaced before the worker got to it, or
    older than `max_age` when its turn comes or when its gestures are ready (a tf
    wait, a busy CPU), is dropped and counted on /diagnostics: what is published is
    never more than `max_age` behind the camera."""

    def __init__(self):
        self.log = ThrottledLog("pointing_node")
        reader = params.ParamReader()
        self.options = params.pointing_options(reader)
        self.estimator = GestureEstimator(self.options)
        self.ground = reader.choice("ground", "tf", ("tf", "fixed"))
        self.ground_frame = reader.get("ground_frame", "base_footprint")
        self.fixed_ground = level_camera_to_ground(
            reader.get("camera_height", 1.0), math.radians(reader.get("camera_pitch_deg", 0.0)))
        self.tf_timeout = reader.get("tf_timeout", 0.05)
        self.max_age = reader.get("max_age", 0.25)
        queue = reader.get("sync_queue_size", 10)
        self.slop = reader.get("sync_slop", 0.05)
        # Body landmarks come at the body stage's rate (10 Hz), not with every frame:
        # the newest within this of a frame's stamp is used for it.
        self.body_max_age = reader.get("body_max_age", 0.3)
        for name, value in (("max_age", self.max_age), ("sync_slop", self.slop),
                            ("sync_queue_size", queue), ("body_max_age", self.body_max_age)):
            if not value > 0:
                raise params.ParamError(name, "must be positive, not %r" % value)
        if self.tf_timeout < 0:
            raise params.ParamError("tf_timeout", "must not be negative")
        reader.warn_unused("pointing_node")
        if self.ground == "tf":
            self.tf_buffer = tf2_ros.Buffer()
            self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)

        # Everything a callback touches exists before the first subscriber does.
        self.health = FrameHealth("pointing_node")
        self.reset_tracks = False   # set by the subscriber threads, done by the worker
        self.last_synced = None
        self.last_arrival = {}
        self.newest_stamp = {}
        self.last_now = rospy.get_rostime()
        self.bodies = (None, [])   # (stamp, landmarks) of the newest body_landmarks
        self.gesture_pub = rospy.Publisher("pointing", PointingGesture, queue_size=10)
        self.raw_pub = rospy.Publisher("~raw", PointingGesture, queue_size=10)
        self.marker_pub = rospy.Publisher("~markers", MarkerArray, queue_size=2)
        self.cluster_pub = rospy.Publisher("~clusters", PointCloud2, queue_size=2)
        self.worker = LatestWorker(lambda frame: self.on_frame(*frame),
                                   self.health.replaced_frame, "pointing")

        types = (CameraInfo, Image, DetectionArray)
        self.inputs = [StampGate(topic, kind, self.admit, queue,
                                 IMAGE_BUFF_SIZE if kind is Image else 65536)
                       for topic, kind in zip(INPUTS, types)]
        # Each detections message with its own frame's depth and info (see ros/sync.py).
        self.sync = FrameSynchronizer(self.inputs, queue, self.slop,
                                      anchor=INPUTS.index("detections"))
        self.sync.registerCallback(self.on_synced)
        self.body_sub = rospy.Subscriber("body_landmarks", BodyLandmarksArray, self.on_bodies,
                                         queue_size=1)
        # reset: the timer survives ROS time going back (a bag looping, a sim reset).
        self.watchdog = rospy.Timer(rospy.Duration(2.0), self._check_sync, reset=True)
        rospy.on_shutdown(self.shutdown)
        rospy.loginfo("pointing_node: %s, hand %s, ground %s (%s); waiting for %s",
                      self.options.keypoints.method, self.options.hand_selection, self.ground,
                      self.ground_frame, ", ".join(rospy.resolve_name(t) for t in INPUTS))

    # --- input health -------------------------------------------------------------
    def admit(self, topic, msg) -> bool:
        """Notes the arrival; restarts the synchronizer when time or a topic's stamps
        went back; refuses messages stamped in the future."""
        now = rospy.get_rostime()
        stamp = msg.header.stamp
        self.last_arrival[topic] = (now, stamp)
        if now < self.last_now:
            self.restart_sync("ROS time moved back %.1f s" % (self.last_now - now).to_sec())
        self.last_now = now
        if stamp.is_zero():
            self.log.warn("ignored unstamped messages on %s" % rospy.resolve_name(topic))
            self.health.dropped_frame("a message with no stamp")
            return False
        newest = self.newest_stamp.get(topic)
        if newest is not None and (newest - stamp).to_sec() > 0.5:
            self.restart_sync("stamps on %s went back %.1f s"
                              % (rospy.resolve_name(topic), (newest - stamp).to_sec()))
        if not now.is_zero() and (stamp - now).to_sec() > MAX_FUTURE:
            self.log.warn("ignored messages on %s stamped in the future (this one %.1f s)"
                          % (rospy.resolve_name(topic), (stamp - now).to_sec()))
            self.health.dropped_frame("a message stamped %.1f s in the future"
                                      % (stamp - now).to_sec())
            return False
        self.newest_stamp[topic] = stamp
        return True

    def restart_sync(self, why: str) -> None:
        """Drops what the synchronizer holds: held messages newer than every new one
        would otherwise push each new one out of its queues until time caught up."""
        self.log.warn("%s: synchronizer restarted" % why)
        with self.sync.lock:
            for held in self.sync.queues:
                held.clear()
        self.newest_stamp.clear()
        self.bodies = (None, [])
        self.reset_tracks = True   # the keypoint tracks belong to another time

    def _check_sync(self, _event):
        now = rospy.get_rostime()
        fresh = {t: s for t, (arrived, s) in self.last_arrival.items()
                 if (now - arrived).to_sec() < 2.0}
        synced_recently = (self.last_synced is not None
                           and (now - self.last_synced).to_sec() < 2.0)
        if len(fresh) == len(INPUTS) and not synced_recently:
            stamps = ", ".join("%s %.3f" % (rospy.resolve_name(t), s.to_sec())
                               for t, s in sorted(fresh.items()))
            self.log.warn("all inputs arrive but their stamps never agree within "
                          "sync_slop=%.3f s: %s" % (self.slop, stamps))
        elif fresh and len(fresh) < len(INPUTS):
            missing = [rospy.resolve_name(t) for t in INPUTS if t not in fresh]
            self.log.warn("no messages on %s" % ", ".join(missing))

    # --- frames -------------------------------------------------------------------
    def on_synced(self, *frame):
        self.last_synced = rospy.get_rostime()
        self.worker.offer(frame)

    def age(self, stamp) -> float:
        """Seconds from `stamp` to now; 0 while the clock (sim time) has not started."""
        now = rospy.get_rostime()
        return 0.0 if now.is_zero() or stamp.is_zero() else (now - stamp).to_sec()

    def on_bodies(self, msg) -> None:
        try:
            bodies, problems = bodies_from_msg(msg)
        except Exception as why:  # noqa: BLE001 - a bad message must not stop the node
            self.log.error("body landmarks ignored: %s" % why)
            return
        if problems:
            self.log.warn("body landmarks: " + "; ".join(problems))
        self.bodies = (msg.header.stamp.to_sec(), bodies)

    def bodies_for(self, stamp: float) -> list:
        """The newest body landmarks if they are of about this frame's time."""
        body_stamp, bodies = self.bodies
        if body_stamp is None or abs(stamp - body_stamp) > self.body_max_age:
            return []
        return bodies

    def check_fresh(self, stamp, when: str) -> None:
        age = self.age(stamp)
        if age > self.max_age:
            raise StaleFrame("frame %.2f s old %s (max_age %.2f s)" % (age, when, self.max_age))

    def on_frame(self, info, depth, detections):
        # Nothing may escape: the worker thread serves every later frame.
        if self.reset_tracks:   # here, so the estimator is only ever used by the worker
            self.reset_tracks = False
            self.estimator.reset()
        start = time.perf_counter()
        try:
            self.process(info, depth, detections)
            self.health.processed_frame(time.perf_counter() - start)
        except StaleFrame as why:
            self.log.warn("dropped stale frames: %s" % why)
            self.health.dropped_frame(str(why))
        except InputError as why:
            self.log.error("frame dropped: %s" % why)
            self.health.dropped_frame(str(why))
        except Exception as why:  # noqa: BLE001 - keep serving later frames
            self.log.error("frame dropped after an error:\n%s" % traceback.format_exc())
            self.health.dropped_frame("error: %s" % why)

    def camera_to_ground(self, frame_id, stamp):
        if self.ground == "fixed":
            return self.fixed_ground
        # Wait for tf no longer than the frame has left before it goes stale, polling
        # finely (tf2_ros's own wait sleeps in 50 ms steps, more than a 30 Hz frame).
        wait = max(0.0, min(self.tf_timeout, self.max_age - self.age(stamp)))
        deadline = time.monotonic() + wait
        while (not self.tf_buffer.can_transform(self.ground_frame, frame_id, stamp)
               and time.monotonic() < deadline and not rospy.is_shutdown()):
            time.sleep(0.002)
        try:
            t = self.tf_buffer.lookup_transform(self.ground_frame, frame_id, stamp)
        except (tf2_ros.LookupException, tf2_ros.ConnectivityException,
                tf2_ros.ExtrapolationException, tf2_ros.TransformException) as why:
            raise InputError("no transform %s -> %s at %.3f: %s"
                             % (frame_id, self.ground_frame, stamp.to_sec(), why)) from why
        return transform_from_msg(t.transform)

    def process(self, info, depth_msg, detections_msg):
        # The detections carry their image's stamp and frame (the sync's anchor).
        stamp_msg = detections_msg.header.stamp
        self.check_fresh(stamp_msg, "when its turn came")
        camera = camera_from_msg(info)   # the RGB image's size, as the boxes are in
        width, height = camera.width, camera.height
        depth = depth_from_msg(depth_msg)
        if abs(depth.width * height - depth.height * width) > 0.02 * width * height:
            raise InputError("depth %dx%d and RGB %dx%d (camera_info) differ in aspect ratio: "
                             "the depth is not registered to the RGB image"
                             % (depth.width, depth.height, width, height))
        if (depth.width, depth.height) != (width, height):
            rospy.loginfo_once("pointing_node: depth %dx%d and RGB %dx%d: boxes are scaled "
                               "to the depth image" % (depth.width, depth.height, width, height))
        detections, problems = detections_from_msg(detections_msg)
        # Without the colour image, the one sign that detections and camera_info are not
        # of the same image (another resolution, another camera) is a box off it.
        inside = [d for d in detections
                  if 0 <= d.box.cx <= width and 0 <= d.box.cy <= height]
        if len(inside) < len(detections):
            problems.append("%d detection(s) centred outside camera_info's %dx%d image "
                            "dropped: are the detections and camera_info of the same image?"
                            % (len(detections) - len(inside), width, height))
            detections = inside
        frame_id = (info.header.frame_id or detections_msg.header.frame_id
                    or depth_msg.header.frame_id)
        to_ground = self.camera_to_ground(frame_id, stamp_msg)
        stamp = stamp_msg.to_sec()
        result = self.estimator.estimate(depth, camera, detections, to_ground, stamp,
                                         self.bodies_for(stamp))
        problems += result.problems
        if problems:
            self.log.warn("; ".join(problems))
        self.check_fresh(stamp_msg, "when its gestures were ready")

        header = detections_msg.header
        header.frame_id = frame_id
        outputs = [(result.gestures, self.gesture_pub)]
        if self.raw_pub.get_num_connections():
            outputs.append((result.raw_gestures, self.raw_pub))
        for gestures, pub in outputs:
            for gesture in gestures:
                msg = gesture_to_msg(gesture, header, self.ground_frame)
                if is_finite_msg(msg):
                    pub.publish(msg)
                else:
                    self.log.error("dropped a gesture with NaN")
        if self.marker_pub.get_num_connections():
            self.marker_pub.publish(gesture_markers(result.gestures, header, self.ground_frame,
                                                    to_ground))
        if self.cluster_pub.get_num_connections():
            depth_camera = camera.scaled_to(depth.width, depth.height)
            self.cluster_pub.publish(cluster_cloud(result.candidates, depth_camera, header))

    def shutdown(self):
        self.watchdog.shutdown()
        for gate in self.inputs:
            gate.unregister()
        self.body_sub.unregister()
        self.worker.close()


def main():
    run("pointing_node", PointingNode)
