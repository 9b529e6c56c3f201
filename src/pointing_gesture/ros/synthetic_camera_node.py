"""synthetic_camera_node: a simulated RGB-D camera on the robot watching one person
who rests, points at a floor target and rests again (pointing_gesture.synthetic).
Publishes the topics a RealSense driver and the detector would, plus the camera's
mount transform, so the rest of the pipeline runs without hardware."""
from __future__ import annotations

import math

import numpy as np
import rospy
import tf2_ros
from cv_bridge import CvBridge
from geometry_msgs.msg import TransformStamped
from sensor_msgs.msg import CameraInfo, Image

from pointing_gesture.msg import Detection as DetectionMsg
from pointing_gesture.msg import DetectionArray

from ..camera import PinholeCamera
from ..geometry import level_camera_to_ground
from ..synthetic import Scenario, render_frame
from .conversions import transform_from_msg
from .params import fields_from_params

LOG_PERIOD = 5.0


def camera_info_msg(camera: PinholeCamera, header) -> CameraInfo:
    msg = CameraInfo()
    msg.header = header
    msg.width, msg.height = camera.width, camera.height
    msg.distortion_model = "plumb_bob"
    msg.D = [0.0] * 5
    msg.K = [camera.fx, 0.0, camera.cx, 0.0, camera.fy, camera.cy, 0.0, 0.0, 1.0]
    msg.R = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
    msg.P = [camera.fx, 0.0, camera.cx, 0.0, 0.0, camera.fy, camera.cy, 0.0, 0.0, 0.0, 1.0, 0.0]
    return msg


def transform_msg(transform, parent: str, child: str, stamp) -> TransformStamped:
    msg = TransformStamped()
    msg.header.stamp = stamp
    msg.header.frame_id = parent
    msg.child_frame_id = child
    t = transform.translation
    q = transform.quaternion_xyzw()
    msg.transform.translation.x, msg.transform.translation.y, msg.transform.translation.z = t
    (msg.transform.rotation.x, msg.transform.rotation.y, msg.transform.rotation.z,
     msg.transform.rotation.w) = q
    return msg


class SyntheticCameraNode:
    def __init__(self):
        p = rospy.get_param
        self.camera = PinholeCamera(float(p("~fx", 615.0)), float(p("~fy", 615.0)),
                                    float(p("~cx", 319.5)), float(p("~cy", 239.5)),
                                    int(p("~width", 640)), int(p("~height", 480)))
        self.base_frame = p("~base_frame", "base_footprint")
        self.camera_frame = p("~camera_frame", "camera_color_optical_frame")
        self.world_frame = p("~world_frame", self.base_frame)
        self.mount = level_camera_to_ground(float(p("~camera_height", 1.0)),
                                            math.radians(float(p("~camera_pitch_deg", 0.0))))
        scenario = fields_from_params(Scenario, skip=("face", "target"))
        scenario["face"] = tuple(float(v) for v in p("~face", list(Scenario.face)))
        scenario["target"] = tuple(float(v) for v in p("~target", list(Scenario.target)))
        self.scenario = Scenario(**scenario)
        self.miss_rate = float(p("~miss_rate", 0.0))
        self.rng = np.random.default_rng(int(p("~seed", 0)))
        self.bridge = CvBridge()

        self.rgb_pub = rospy.Publisher("rgb/image_rect_color", Image, queue_size=2)
        self.info_pub = rospy.Publisher("rgb/camera_info", CameraInfo, queue_size=2)
        self.depth_pub = rospy.Publisher("depth_registered/image_rect", Image, queue_size=2)
        self.det_pub = rospy.Publisher("detections", DetectionArray, queue_size=2)
        self.static_tf = tf2_ros.StaticTransformBroadcaster()
        self.static_tf.sendTransform(transform_msg(self.mount, self.base_frame, self.camera_frame,
                                                   rospy.Time.now()))
        if self.world_frame != self.base_frame:
            self.tf_buffer = tf2_ros.Buffer()
            self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)
        self.start = rospy.get_time()
        self.timer = rospy.Timer(rospy.Duration(1.0 / float(p("~rate", 30.0))), self.tick)
        rospy.on_shutdown(self.timer.shutdown)
        rospy.loginfo("synthetic_camera_node: person at %s (%s), pointing at %s for %.1f s "
                      "after %.1f s", self.scenario.face, self.world_frame,
                      self.scenario.target, self.scenario.point_for, self.scenario.rest_before)

    def world_to_optical(self):
        """The world-to-camera transform: the mount alone, or through tf when the
        person stands in another frame (the robot moves under the camera)."""
        if self.world_frame == self.base_frame:
            return self.mount.inverse()
        try:
            t = self.tf_buffer.lookup_transform(self.camera_frame, self.world_frame, rospy.Time(0))
        except tf2_ros.TransformException as why:
            rospy.logwarn_throttle(LOG_PERIOD, "synthetic_camera_node: waiting for %s -> %s: %s"
                                   % (self.world_frame, self.camera_frame, why))
            return None
        return transform_from_msg(t.transform)

    def tick(self, _event):
        world_to_optical = self.world_to_optical()
        if world_to_optical is None:
            return
        t = rospy.get_time() - self.start
        depth, rgb, dets = render_frame(self.camera, world_to_optical, self.scenario, t, self.rng)
        stamp = rospy.Time.now()
        rgb_msg = self.bridge.cv2_to_imgmsg(rgb, "bgr8")
        depth_msg = self.bridge.cv2_to_imgmsg(depth, "16UC1")
        for msg in (rgb_msg, depth_msg):
            msg.header.stamp, msg.header.frame_id = stamp, self.camera_frame
        detections = DetectionArray(header=rgb_msg.header)
        for d in dets:
            if self.rng.random() < self.miss_rate:
                continue  # a detector misses now and then
            detections.detections.append(DetectionMsg(
                label=d.label, score=d.score, x=d.box.cx, y=d.box.cy, width=d.box.width,
                height=d.box.height, track_id=d.track_id))
        self.info_pub.publish(camera_info_msg(self.camera, rgb_msg.header))
        self.rgb_pub.publish(rgb_msg)
        self.depth_pub.publish(depth_msg)
        self.det_pub.publish(detections)


def main():
    rospy.init_node("synthetic_camera_node")
    SyntheticCameraNode()
    rospy.spin()
