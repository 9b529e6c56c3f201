#!/usr/bin/env python3
"""rostest: in the default demo scenario the robot ends at the pointed floor target,
within tolerance, after exactly one goal."""
import math
import os
import threading
import unittest

import rospy
import rostest
import tf2_ros
from actionlib_msgs.msg import GoalStatus
from move_base_msgs.msg import MoveBaseActionGoal, MoveBaseActionResult


class DemoTest(unittest.TestCase):
    def test_robot_arrives_at_the_pointed_target(self):
        rospy.init_node("test_demo")
        needs = rospy.get_param("~needs", "")
        if needs and not os.path.isdir(needs):
            self.skipTest("%s is absent" % needs)
        target = rospy.get_param("~target")
        tolerance = rospy.get_param("~tolerance")
        buffer = tf2_ros.Buffer()
        tf2_ros.TransformListener(buffer)
        goals, results = [], []
        done = threading.Event()
        rospy.Subscriber("/move_base/goal", MoveBaseActionGoal, goals.append)

        def on_result(msg):
            results.append(msg)
            done.set()

        rospy.Subscriber("/move_base/result", MoveBaseActionResult, on_result)
        self.assertTrue(done.wait(120.0), "the robot never finished a goal")
        self.assertEqual(results[0].status.status, GoalStatus.SUCCEEDED)
        self.assertEqual(len(goals), 1)
        pose = buffer.lookup_transform("map", "base_footprint", rospy.Time(0),
                                       rospy.Duration(5.0)).transform.translation
        error = math.hypot(pose.x - target[0], pose.y - target[1])
        self.assertLess(error, tolerance, "robot %.2f m from the target" % error)


if __name__ == "__main__":
    rostest.rosrun("pointing_gesture", "test_demo", DemoTest)
