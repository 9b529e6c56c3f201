#!/usr/bin/env python3
"""rostest: with use_sim_time, /clock jumps back 10 s. The nodes start again what
they keep in time (synchronizer, windows, tracks, tf buffer), their timers live on,
and a steady gesture gives a goal within 3 s of the jump, not once time caught up."""
import os
import threading
import time
import unittest

import cv2
import numpy as np
import rospy
import rostest
from cv_bridge import CvBridge
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import Image

from pointing_gesture.msg import DetectionArray
from rig import Rig

START = 1000.0   # seconds of sim time at the start


class SimClock:
    """/clock at 100 Hz, running with the wall clock from START; jump() moves it."""

    def __init__(self):
        self.pub = rospy.Publisher("/clock", Clock, queue_size=10)
        self.offset = START - time.monotonic()
        threading.Thread(target=self._run, daemon=True).start()

    def now(self):
        return time.monotonic() + self.offset

    def jump(self, seconds):
        self.offset += seconds

    def _run(self):
        while not rospy.core.is_shutdown():
            try:
                self.pub.publish(Clock(rospy.Time.from_sec(self.now())))
            except rospy.ROSException:   # shutting down
                return
            time.sleep(0.01)


class TimeJumpTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_time_jump")
        cls.clock = SimClock()
        while rospy.get_rostime().is_zero():
            time.sleep(0.01)
        cls.rig = Rig()
        cls.bridge = CvBridge()
        path = rospy.get_param("~image")
        image = cv2.imread(path) if os.path.isfile(path) else np.full((480, 640, 3), 128,
                                                                       np.uint8)
        cls.image = cls.bridge.cv2_to_imgmsg(image, "bgr8")
        cls.detector_in = rospy.Publisher("detector/image", Image, queue_size=1)
        cls.detector_out = []
        rospy.Subscriber("detector/detections", DetectionArray,
                         lambda m: cls.detector_out.append((rospy.get_rostime(), m)))
        threading.Thread(target=cls._feed_detector, daemon=True).start()
        assert cls.rig.wait_for_subscribers(), "pointing_node never subscribed"
        assert cls.rig.wait_until(lambda: cls.rig.count_logs("connected to move_base"), 20.0)

    @classmethod
    def _feed_detector(cls):
        while not rospy.core.is_shutdown():
            cls.image.header.stamp = rospy.get_rostime()
            try:
                cls.detector_in.publish(cls.image)
            except rospy.ROSException:   # shutting down
                return
            time.sleep(0.1)

    def test_a_steady_gesture_after_the_jump_gives_a_goal_within_3_s(self):
        rig = self.rig
        rospy.set_param("move_base/mode", "succeed")
        rig.stream(1.5)
        self.assertEqual(len(rig.goals_since(rospy.Time(0))), 1, "no goal before the jump")
        self.assertTrue(rig.wait_until(lambda: rig.state() == "OBSERVING", 3.0))
        time.sleep(3.3)                                   # the cooldown
        rospy.set_param("move_base/mode", "hang")
        self.clock.jump(-10.0)
        jumped = rospy.Time.from_sec(self.clock.now())
        rig.streaming.set()
        got = rig.wait_until(lambda: len(rig.goals) == 2, 6.0)
        rig.streaming.clear()
        self.assertTrue(got, "no goal within 6 s of the jump")
        with rig.lock:
            arrived, goal = rig.goals[-1]
        self.assertLess((arrived - jumped).to_sec(), 3.0)
        self.assertGreaterEqual(goal.header.stamp, jumped)  # made of targets after it
        # behaviour_node's timer lives on: the hanging goal times out (3 s).
        self.assertTrue(rig.wait_until(lambda: rig.state() == "NAVIGATING", 1.0))
        self.assertTrue(rig.wait_until(lambda: rig.state() == "OBSERVING", 5.0),
                        "goal_timeout never fired after the jump")
        # The other nodes' timers too: /diagnostics from each after the jump.
        later = jumped + rospy.Duration(1.5)
        for node in ("pointing_node", "detector_node", "behaviour_node"):
            self.assertTrue(rig.wait_until(lambda n=node: rig.reported_since(n, later), 3.0), node)
        # The detector answers images stamped after the jump.
        after = [m for _, m in self.detector_out if m.header.stamp >= jumped]
        self.assertGreater(len(after), 10, "detector_node silent after the jump")


if __name__ == "__main__":
    rostest.rosrun("pointing_gesture", "test_time_jump", TimeJumpTest)
