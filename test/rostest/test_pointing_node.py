#!/usr/bin/env python3
"""rostest: pointing_node under roscore, fed synthetic synced RGB-D frames (camera_info,
depth, detections) (and unsynced and malformed ones); asserts the published gestures."""
import math
import threading
import unittest

import numpy as np
import rosgraph
import rospy
import rostest
import tf2_ros
from cv_bridge import CvBridge
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from rosgraph_msgs.msg import Log
from sensor_msgs.msg import CameraInfo, Image, PointCloud2
from visualization_msgs.msg import MarkerArray

from pointing_gesture.msg import Detection, DetectionArray, PointingGesture
from pointing_gesture.ros.conversions import camera_info_msg, transform_msg
from pointing_gesture.sim.scenario import Actor, Phase, Scenario, SimulatedCamera
from pointing_gesture.sim.scene import CameraMount
from pointing_gesture.sim.sensor import DepthNoise, DetectorModel

OPTICAL = "camera_color_optical_frame"
TARGET = (1.4, -0.6)
# Tilted down 5 degrees (only tf knows); always pointing, no noise, perfect boxes.
SCENE = Scenario(mount=CameraMount(camera_height=1.1, pitch_deg=5.0), noise=DepthNoise.none(),
                 detector=DetectorModel.perfect(),
                 actors=(Actor((2.5, 0.3), 1.75, 1, (Phase("point", 1e9, TARGET),)),))
SIM = SimulatedCamera(SCENE)
CAMERA = SIM.camera
MOUNT = SCENE.mount.optical_to_base
FRAME = SIM.frame(0.0)


class PointingNodeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_pointing_node")
        cls.bridge = CvBridge()
        cls.info = rospy.Publisher("rgb/camera_info", CameraInfo, queue_size=5)
        cls.depth = rospy.Publisher("depth_registered/image_rect", Image, queue_size=5)
        cls.dets = rospy.Publisher("detections", DetectionArray, queue_size=5)
        cls.lock = threading.Lock()
        cls.gestures, cls.logs = [], []
        rospy.Subscriber("pointing", PointingGesture, cls._on_gesture)
        rospy.Subscriber("/rosout", Log, cls._on_log)
        cls.markers, cls.clouds = [], []
        rospy.Subscriber("pointing_node/markers", MarkerArray, cls.markers.append)
        rospy.Subscriber("pointing_node/clusters", PointCloud2, cls.clouds.append)
        cls.static_tf = tf2_ros.StaticTransformBroadcaster()
        cls.static_tf.sendTransform(transform_msg(MOUNT, "base_footprint", OPTICAL,
                                                  rospy.Time.now()))
        deadline = rospy.Time.now() + rospy.Duration(20)
        while rospy.Time.now() < deadline and not rospy.is_shutdown():
            if all(p.get_num_connections() > 0 for p in (cls.info, cls.depth, cls.dets)):
                break
            rospy.sleep(0.1)
        rospy.sleep(1.0)

    @classmethod
    def _on_gesture(cls, msg):
        with cls.lock:
            cls.gestures.append(msg)

    @classmethod
    def _on_log(cls, msg):
        if msg.name.endswith("pointing_node"):
            with cls.lock:
                cls.logs.append(msg.msg)

    def frame(self, stamp, depth_encoding="16UC1", depth_scale=1, depth_stamp_offset=0.0):
        depth_mm, dets = FRAME.depth_mm, FRAME.detections
        msgs = {}
        header = rospy.Header(stamp=stamp, frame_id=OPTICAL)
        msgs["info"] = camera_info_msg(CAMERA, header)
        depth = depth_mm[::depth_scale, ::depth_scale]
        if depth_encoding == "32FC1":
            depth = depth.astype(np.float32) / 1000.0
            depth[depth == 0] = np.nan
        msgs["depth"] = self.bridge.cv2_to_imgmsg(np.ascontiguousarray(depth), depth_encoding)
        msgs["depth"].header = rospy.Header(stamp=stamp + rospy.Duration(depth_stamp_offset),
                                            frame_id=OPTICAL)
        msgs["dets"] = DetectionArray(header=header, detections=[
            Detection(label=d.label, score=d.score, x=d.box.cx, y=d.box.cy, width=d.box.width,
                      height=d.box.height, track_id=d.track_id) for d in dets])
        return msgs

    def publish(self, msgs):
        self.info.publish(msgs["info"])
        self.depth.publish(msgs["depth"])
        self.dets.publish(msgs["dets"])

    def collect(self, make, count=5, wait=1.5):
        """Publishes `count` frames built by make(stamp) at 10 Hz; the gestures back."""
        with self.lock:
            del self.gestures[:]
        for _ in range(count):
            self.publish(make(rospy.Time.now()))
            rospy.sleep(0.1)
        rospy.sleep(wait)
        with self.lock:
            return list(self.gestures)

    def assert_correct(self, gestures):
        self.assertGreater(len(gestures), 0, "no gesture published")
        truth = np.array(TARGET)
        for g in gestures:
            self.assertTrue(g.is_pointing and g.target_valid)
            self.assertEqual(g.header.frame_id, OPTICAL)
            self.assertEqual(g.target.header.frame_id, "base_footprint")
            self.assertIn(g.method, ("cobb/median", "cobb/median+smoothed"))  # the defaults
            self.assertEqual(g.face_track_id, 1)
            self.assertIn(g.hand_track_id, (11, 12))
            self.assertGreater(g.face_points, 50)
            self.assertGreater(g.hand_points, 10)
            d = np.array([g.direction.x, g.direction.y, g.direction.z])
            self.assertAlmostEqual(np.linalg.norm(d), 1.0, places=4)
            err = math.hypot(g.target.point.x - truth[0], g.target.point.y - truth[1])
            self.assertLess(err, 0.05, "target %.3f m from the truth" % err)
            self.assertEqual(g.target.point.z, 0.0)

    def test_0_the_colour_image_is_not_received(self):
        # Its size and frame are camera_info's, its stamp the detections': receiving
        # each image would cost a third of a core at 1280x720 for nothing.
        _, subscribed, _ = rosgraph.Master("/test_pointing_node").getSystemState()
        topics = {topic for topic, nodes in subscribed if "/pointing_node" in nodes}
        self.assertEqual(topics & {"/rgb/image_rect_color", "/rgb/image_raw"}, set())
        self.assertLessEqual({"/rgb/camera_info", "/depth_registered/image_rect",
                              "/detections"}, topics)

    def test_1_synced_frames_give_the_true_target(self):
        self.assert_correct(self.collect(self.frame))

    def test_2_float_depth_at_half_resolution(self):
        self.assert_correct(self.collect(
            lambda s: self.frame(s, depth_encoding="32FC1", depth_scale=2)))

    def test_3_unsynced_stamps_give_nothing_and_a_warning(self):
        # Depth stamped 100 s before the rest never falls within sync_slop of it.
        got = self.collect(lambda s: self.frame(s, depth_stamp_offset=-100.0), count=25,
                           wait=2.5)
        self.assertEqual(got, [])
        with self.lock:
            self.assertTrue(any("never agree" in m for m in self.logs), self.logs[-5:])

    def test_4_malformed_inputs_then_good_frames(self):
        def bad_encoding(s):
            m = self.frame(s)
            m["depth"].encoding = "rgb8"
            return m

        def zero_camera(s):
            m = self.frame(s)
            m["info"].K = [0.0] * 9
            m["info"].P = [0.0] * 12
            return m

        def nan_detections(s):
            m = self.frame(s)
            for d in m["dets"].detections:
                d.x = float("nan")
            return m

        def short_buffer(s):
            m = self.frame(s)
            m["depth"].data = m["depth"].data[:1000]
            return m

        def wrong_aspect(s):
            m = self.frame(s)
            depth = np.zeros((100, 640), np.uint16)
            m["depth"] = self.bridge.cv2_to_imgmsg(depth, "16UC1")
            m["depth"].header = m["dets"].header
            return m

        def detections_off_the_image(s):   # made in another, larger image
            m = self.frame(s)
            for d in m["dets"].detections:
                d.x += CAMERA.width
            return m

        def unknown_label_only(s):
            m = self.frame(s)
            for d in m["dets"].detections:
                d.label = 9
            return m

        def no_depth(s):
            m = self.frame(s)
            m["depth"] = self.bridge.cv2_to_imgmsg(np.zeros((480, 640), np.uint16), "16UC1")
            m["depth"].header = m["dets"].header
            return m

        for bad in (bad_encoding, zero_camera, nan_detections, short_buffer, wrong_aspect,
                    detections_off_the_image, unknown_label_only, no_depth):
            self.assertEqual(self.collect(bad, count=3, wait=0.5), [], bad.__name__)
        # The synchronizer is not wedged: good frames still get through.
        self.assert_correct(self.collect(self.frame))
        with self.lock:
            text = "\n".join(self.logs)
        self.assertIn("not supported", text)
        self.assertIn("camera_info unusable", text)
        self.assertIn("centred outside camera_info's 640x480 image", text)

    def test_5_markers_and_clusters_for_rviz(self):
        self.collect(self.frame, count=5)
        self.assertGreater(len(self.markers), 0)
        kinds = {m.ns for m in self.markers[-1].markers}
        self.assertTrue({"arm", "ray", "target"} <= kinds, kinds)
        cloud = self.clouds[-1]
        self.assertEqual([f.name for f in cloud.fields], ["x", "y", "z", "rgb"])
        data = np.frombuffer(cloud.data, dtype=[("x", "<f4"), ("y", "<f4"), ("z", "<f4"),
                                                ("rgb", "<u4")])
        colours = set(np.unique(data["rgb"]).tolist())
        self.assertEqual(colours, {0x0000FF, 0xFF0000})  # blue kept, red rejected

    def test_6_frame_counts_on_diagnostics(self):
        statuses = []
        sub = rospy.Subscriber("/diagnostics", DiagnosticArray,
                               lambda m: statuses.extend(m.status))

        def truncated_depth(s):
            m = self.frame(s)
            m["depth"].data = m["depth"].data[:1000]
            return m

        self.collect(truncated_depth, count=3, wait=0.3)   # dropped, and counted
        self.collect(self.frame, count=15, wait=1.5)
        sub.unregister()
        ours = [s for s in statuses if s.name.endswith("pointing_node: frames")]
        self.assertTrue(ours, [s.name for s in statuses])
        values = {v.key: v.value for v in ours[-1].values}
        self.assertGreater(int(values["frames processed"]), 10)
        self.assertGreater(int(values["frames dropped"]), 0)  # the truncated ones above
        self.assertIn(ours[-1].level, (DiagnosticStatus.OK, DiagnosticStatus.WARN))


if __name__ == "__main__":
    rostest.rosrun("pointing_gesture", "test_pointing_node", PointingNodeTest)
