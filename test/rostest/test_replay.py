#!/usr/bin/env python3
"""rostest: the pipeline over a recorded bag (replay.launch, bag time on /clock) finds
the person's pointing gesture and its floor target."""
import math
import threading
import unittest

import rospy
import rostest

from pointing_gesture.msg import PointingGesture


class ReplayTest(unittest.TestCase):
    def test_gestures_from_the_bag(self):
        rospy.init_node("test_replay")
        target = rospy.get_param("~target")
        seen, resting = [], []
        done = threading.Event()

        def on_gesture(msg):
            if msg.is_pointing and msg.target_valid:
                seen.append(msg)
                if len(seen) >= 10:
                    done.set()
            else:
                resting.append(msg)

        rospy.Subscriber("/pointing", PointingGesture, on_gesture)
        self.assertTrue(done.wait(40.0), "no pointing gestures from the bag")
        self.assertGreater(len(resting), 0, "the bag starts with the person resting")
        for g in seen:
            error = math.hypot(g.target.point.x - target[0], g.target.point.y - target[1])
            self.assertLess(error, 0.3)
            self.assertGreater(g.header.stamp.to_sec(), 0.9)  # bag time, not wall time


if __name__ == "__main__":
    rostest.rosrun("pointing_gesture", "test_replay", ReplayTest)
