"""pointing_node: synced RGB-D frames and detections in, PointingGesture out."""
from __future__ import annotations

import math
import time
import traceback

import message_filters
import rospy
import tf2_ros
from sensor_msgs.msg import CameraInfo, Image, PointCloud2
from visualization_msgs.msg import MarkerArray

from pointing_gesture.msg import DetectionArray, PointingGesture

from ..geometry import level_camera_to_ground
from ..gesture import GestureEstimator
from . import params
from .health import FrameHealth
from .logging import ThrottledLog
from .node import run
from .conversions import (InputError, camera_from_msg, depth_from_msg, detections_from_msg,
                          gesture_to_msg, is_finite_msg, transform_from_msg)
from .visualization import cluster_cloud, gesture_markers

INPUTS = ("rgb/image_rect_color", "rgb/camera_info", "depth_registered/image_rect", "detections")


class PointingNode:
    def __init__(self):
        self.log = ThrottledLog("pointing_node")
        self.options = params.pointing_options()
        self.estimator = GestureEstimator(self.options)
        self.ground = rospy.get_param("~ground", "tf")
        if self.ground not in ("tf", "fixed"):
            raise ValueError("~ground must be 'tf' or 'fixed', not %r" % self.ground)
        self.ground_frame = rospy.get_param("~ground_frame", "base_footprint")
        self.fixed_ground = level_camera_to_ground(
            float(rospy.get_param("~camera_height", 1.0)),
            math.radians(float(rospy.get_param("~camera_pitch_deg", 0.0))))
        self.tf_timeout = rospy.Duration(float(rospy.get_param("~tf_timeout", 0.05)))
        if self.ground == "tf":
            self.tf_buffer = tf2_ros.Buffer()
            self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)

        # Everything a callback touches exists before the first subscriber does.
        self.health = FrameHealth("pointing_node")
        self.last_synced = None
        self.gesture_pub = rospy.Publisher("pointing", PointingGesture, queue_size=10)
        self.marker_pub = rospy.Publisher("~markers", MarkerArray, queue_size=2)
        self.cluster_pub = rospy.Publisher("~clusters", PointCloud2, queue_size=2)

        queue = int(rospy.get_param("~sync_queue_size", 10))
        self.slop = float(rospy.get_param("~sync_slop", 0.05))
        types = (Image, CameraInfo, Image, DetectionArray)
        # Images get a buffer for a whole 640x480 frame (rospy's default is 64 KiB).
        self.subscribers = [message_filters.Subscriber(t, k, queue_size=queue,
                                                       buff_size=2 ** 24)
                            for t, k in zip(INPUTS, types)]
        self.last_arrival = {}
        for topic, sub in zip(INPUTS, self.subscribers):
            sub.registerCallback(self._note_arrival, topic)
        self.sync = message_filters.ApproximateTimeSynchronizer(self.subscribers, queue, self.slop)
        self.sync.registerCallback(self.on_frame)
        self.watchdog = rospy.Timer(rospy.Duration(2.0), self._check_sync)
        rospy.on_shutdown(self.shutdown)
        rospy.loginfo("pointing_node: %s, hand %s, ground %s (%s); waiting for %s",
                      self.options.keypoints.method, self.options.hand_selection, self.ground,
                      self.ground_frame, ", ".join(rospy.resolve_name(t) for t in INPUTS))

    # --- input health -------------------------------------------------------------
    def _note_arrival(self, msg, topic):
        self.last_arrival[topic] = (rospy.get_rostime(), msg.header.stamp)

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
    def on_frame(self, rgb, info, depth, detections):
        # An exception escaping here would wedge the synchronizer for good.
        self.last_synced = rospy.get_rostime()
        start = time.perf_counter()
        try:
            self.process(rgb, info, depth, detections)
            self.health.processed_frame(time.perf_counter() - start)
        except InputError as why:
            self.log.error("frame dropped: %s" % why)
            self.health.dropped_frame(str(why))
        except Exception as why:  # noqa: BLE001 - keep serving later frames
            self.log.error("frame dropped after an error:\n%s" % traceback.format_exc())
            self.health.dropped_frame("error: %s" % why)

    def camera_to_ground(self, frame_id, stamp):
        if self.ground == "fixed":
            return self.fixed_ground
        try:
            t = self.tf_buffer.lookup_transform(self.ground_frame, frame_id, stamp, self.tf_timeout)
        except (tf2_ros.LookupException, tf2_ros.ConnectivityException,
                tf2_ros.ExtrapolationException, tf2_ros.TransformException) as why:
            raise InputError("no transform %s -> %s at %.3f: %s"
                             % (frame_id, self.ground_frame, stamp.to_sec(), why))
        return transform_from_msg(t.transform)

    def process(self, rgb, info, depth_msg, detections_msg):
        camera = camera_from_msg(info)
        if rgb.width == 0 or rgb.height == 0:
            raise InputError("RGB image is empty")
        if (camera.width, camera.height) != (rgb.width, rgb.height):
            raise InputError("camera_info is for %dx%d but the RGB image is %dx%d"
                             % (camera.width, camera.height, rgb.width, rgb.height))
        depth = depth_from_msg(depth_msg)
        if abs(depth.width * rgb.height - depth.height * rgb.width) > 0.02 * rgb.width * rgb.height:
            raise InputError("depth %dx%d and RGB %dx%d differ in aspect ratio: the depth is "
                             "not registered to the RGB image"
                             % (depth.width, depth.height, rgb.width, rgb.height))
        if (depth.width, depth.height) != (rgb.width, rgb.height):
            rospy.loginfo_once("pointing_node: depth %dx%d and RGB %dx%d: boxes are scaled "
                               "to the depth image" % (depth.width, depth.height,
                                                       rgb.width, rgb.height))
        detections, problems = detections_from_msg(detections_msg)
        frame_id = rgb.header.frame_id or depth_msg.header.frame_id
        to_ground = self.camera_to_ground(frame_id, rgb.header.stamp)
        result = self.estimator.estimate(depth, camera, detections, to_ground)
        problems += result.problems
        if problems:
            self.log.warn("; ".join(problems))

        header = rgb.header
        header.frame_id = frame_id
        for gesture in result.gestures:
            msg = gesture_to_msg(gesture, header, self.ground_frame)
            if is_finite_msg(msg):
                self.gesture_pub.publish(msg)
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
        for sub in self.subscribers:
            sub.unregister()


def main():
    run("pointing_node", PointingNode)
