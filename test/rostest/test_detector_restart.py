#!/usr/bin/env python3
"""rostest: detector_node killed (SIGKILL) mid-stream and started again: detections
resume within 15 s of the restart (model loading included), and pointing_node,
never restarted, publishes gestures again. Skips only where ../shared is absent."""
import os
import signal
import subprocess
import sys
import threading
import time
import unittest

import rospkg
import rospy
import rostest

from pointing_gesture.msg import DetectionArray, PointingGesture
from rig import node_pid


class DetectorRestartTest(unittest.TestCase):
    def setUp(self):
        if not os.path.isdir(rospy.get_param("~folder")):
            self.skipTest("../shared/testdata is absent")
        self.lock = threading.Lock()
        self.detections, self.gestures = [], []
        rospy.Subscriber("detections", DetectionArray, self.keep(self.detections))
        rospy.Subscriber("pointing", PointingGesture, self.keep(self.gestures))
        self.script = os.path.join(rospkg.RosPack().get_path("pointing_gesture"), "scripts",
                                   "detector_node")
        self.detector = None

    def tearDown(self):
        self.kill()

    def keep(self, store):
        def append(msg):
            with self.lock:
                store.append((time.monotonic(), msg))
        return append

    def start(self):
        self.detector = subprocess.Popen([sys.executable, self.script, "__name:=detector_node",
                                          "rgb/image_rect_color:=/camera/rgb/image_rect_color"])
        return time.monotonic()

    def kill(self):
        if self.detector is not None and self.detector.poll() is None:
            self.detector.send_signal(signal.SIGKILL)
            self.detector.wait()

    def first_after(self, store, t, timeout):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline and not rospy.is_shutdown():
            with self.lock:
                later = [a for a, m in store if a >= t and (
                    not isinstance(m, DetectionArray) or m.detections)]
            if later:
                return later[0] - t
            time.sleep(0.05)
        return None

    def test_detections_and_gestures_resume_after_a_sigkill(self):
        pointing_pid = node_pid("/pointing_node")
        started = self.start()
        self.assertIsNotNone(self.first_after(self.detections, started, 30.0))
        self.assertIsNotNone(self.first_after(self.gestures, started, 15.0), "no gesture")
        time.sleep(2.0)
        self.kill()
        killed = time.monotonic()
        time.sleep(1.5)
        with self.lock:
            self.assertFalse([a for a, _ in self.detections if a > killed + 0.3])
        restarted = self.start()
        detections_after = self.first_after(self.detections, restarted, 15.0)
        self.assertIsNotNone(detections_after, "no detections within 15 s of the restart")
        gestures_after = self.first_after(self.gestures, restarted, 20.0)
        self.assertIsNotNone(gestures_after, "no gestures after the restart")
        self.assertEqual(node_pid("/pointing_node"), pointing_pid)
        print("detector restart: detections %.1f s, gestures %.1f s after the restart"
              % (detections_after, gestures_after))


if __name__ == "__main__":
    rospy.init_node("test_detector_restart")
    rostest.rosrun("pointing_gesture", "test_detector_restart", DetectorRestartTest)
