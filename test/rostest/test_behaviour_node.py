#!/usr/bin/env python3
"""rostest: behaviour_node sends exactly one move_base goal for a steady pointing
stream, none for unsteady or slow ones, and recovers from aborts, timeouts and a
missing server."""
import math
import threading
import unittest

import numpy as np
import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import PoseStamped
from rosgraph_msgs.msg import Log
from std_msgs.msg import String
from std_srvs.srv import Trigger

from pointing_gesture.geometry import RigidTransform, level_camera_to_ground
from pointing_gesture.msg import PointingGesture
from pointing_gesture.ros.conversions import transform_msg

OPTICAL = "camera_color_optical_frame"
MOUNT = level_camera_to_ground(1.0)
YAW = math.radians(90.0)
ROBOT_IN_MAP = RigidTransform(np.array([[math.cos(YAW), -math.sin(YAW), 0.0],
                                        [math.sin(YAW), math.cos(YAW), 0.0],
                                        [0.0, 0.0, 1.0]]), np.array([1.0, 0.5, 0.0]))
TARGET = np.array([2.0, -0.5, 0.0])           # base_footprint
DIRECTION_OPTICAL = np.array([0.3, 0.5, -0.6])  # right, down, toward the camera
DIRECTION_OPTICAL /= np.linalg.norm(DIRECTION_OPTICAL)


class BehaviourNodeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_behaviour_node")
        cls.lock = threading.Lock()
        cls.goals, cls.events, cls.logs = [], [], []
        cls.states = {}
        cls.pub = rospy.Publisher("pointing", PointingGesture, queue_size=60)
        rospy.Subscriber("move_base/received", PoseStamped, cls._keep(cls.goals))
        rospy.Subscriber("move_base/events", String, lambda m: cls._keep(cls.events)(m.data))
        rospy.Subscriber("/rosout", Log, cls._keep(cls.logs))
        for node in ("behaviour_node", "behaviour_orphan"):
            rospy.Subscriber(node + "/state", String, cls._state(node))
        cls.static_tf = tf2_ros.StaticTransformBroadcaster()
        now = rospy.Time.now()
        cls.static_tf.sendTransform([transform_msg(ROBOT_IN_MAP, "map", "base_footprint", now),
                                     transform_msg(MOUNT, "base_footprint", OPTICAL, now)])
        rospy.wait_for_service("behaviour_node/cancel", 30)
        rospy.wait_for_service("behaviour_orphan/cancel", 30)
        deadline = rospy.Time.now() + rospy.Duration(20)
        while cls.pub.get_num_connections() < 2 and rospy.Time.now() < deadline:
            rospy.sleep(0.1)
        rospy.sleep(1.0)

    @classmethod
    def _keep(cls, store):
        def keep(msg):
            with cls.lock:
                store.append(msg)
        return keep

    @classmethod
    def _state(cls, node):
        def keep(msg):
            with cls.lock:
                cls.states[node] = msg.data
        return keep

    def stream(self, seconds=1.5, rate=30.0, noise=0.01, target=TARGET, seed=0):
        rng = np.random.default_rng(seed)
        r = rospy.Rate(rate)
        end = rospy.Time.now() + rospy.Duration(seconds)
        while rospy.Time.now() < end and not rospy.is_shutdown():
            g = PointingGesture()
            g.header.stamp = rospy.Time.now()
            g.header.frame_id = OPTICAL
            g.direction.x, g.direction.y, g.direction.z = DIRECTION_OPTICAL
            g.face.z = 2.5
            g.is_pointing = g.target_valid = True
            g.target.header = rospy.Header(stamp=g.header.stamp, frame_id="base_footprint")
            xy = target[:2] + rng.normal(0.0, noise, 2)
            g.target.point.x, g.target.point.y = float(xy[0]), float(xy[1])
            g.face_track_id = 1
            self.pub.publish(g)
            r.sleep()

    def goals_during(self, **kwargs):
        with self.lock:
            before = len(self.goals)
        self.stream(**kwargs)
        rospy.sleep(0.5)
        with self.lock:
            return self.goals[before:]

    def wait_state(self, state, node="behaviour_node", timeout=5.0):
        end = rospy.Time.now() + rospy.Duration(timeout)
        while rospy.Time.now() < end:
            with self.lock:
                if self.states.get(node) == state:
                    return True
            rospy.sleep(0.05)
        return False

    def rest(self):
        """Outlast the node's cooldown (1.5 s in the launch file)."""
        rospy.sleep(2.0)

    def test_1_steady_stream_sends_exactly_one_goal(self):
        rospy.set_param("move_base/mode", "succeed")
        goals = self.goals_during(seconds=1.5)
        self.assertEqual(len(goals), 1)
        pose = goals[0]
        self.assertEqual(pose.header.frame_id, "map")
        expected = ROBOT_IN_MAP.apply(TARGET)
        self.assertLess(math.hypot(pose.pose.position.x - expected[0],
                                   pose.pose.position.y - expected[1]), 0.03)
        q = pose.pose.orientation
        yaw = 2 * math.atan2(q.z, q.w)
        d = ROBOT_IN_MAP.apply_vector(MOUNT.apply_vector(DIRECTION_OPTICAL))
        self.assertLess(abs(math.remainder(yaw - math.atan2(d[1], d[0]), 2 * math.pi)), 0.05)
        self.assertTrue(self.wait_state("OBSERVING"))

    def test_2_unsteady_or_slow_streams_send_nothing(self):
        self.rest()
        self.assertEqual(self.goals_during(seconds=1.5, noise=0.3), [])
        # 4 Hz: every gap is under max_gap, but 30 targets would span 7 s (> 3.5 s).
        self.assertEqual(self.goals_during(seconds=5.0, rate=4.0), [])

    def test_2b_a_10_hz_stream_sends_one_goal(self):
        """The paper's own rate far away: 30 targets in 2.9 s."""
        rospy.set_param("move_base/mode", "succeed")
        self.rest()
        self.assertEqual(len(self.goals_during(seconds=3.6, rate=10.0)), 1)
        self.assertTrue(self.wait_state("OBSERVING"))

    def test_3_abort_returns_to_observing_and_a_later_gesture_sends_again(self):
        self.rest()
        rospy.set_param("move_base/mode", "abort")
        self.assertEqual(len(self.goals_during(seconds=1.5)), 1)
        self.assertTrue(self.wait_state("OBSERVING"))
        with self.lock:
            self.assertIn("aborted", self.events)
        self.rest()
        rospy.set_param("move_base/mode", "succeed")
        self.assertEqual(len(self.goals_during(seconds=1.5)), 1)

    def test_4_goal_timeout_cancels_and_returns_to_observing(self):
        self.rest()
        rospy.set_param("move_base/mode", "hang")
        self.assertEqual(len(self.goals_during(seconds=1.2)), 1)
        self.assertTrue(self.wait_state("NAVIGATING", timeout=0.5))
        self.assertTrue(self.wait_state("OBSERVING", timeout=4.0))
        rospy.sleep(0.3)
        with self.lock:
            self.assertIn("preempted", self.events)
        rospy.set_param("move_base/mode", "succeed")
        self.rest()
        self.assertEqual(len(self.goals_during(seconds=1.5)), 1)

    def test_5_cancel_service(self):
        self.rest()
        rospy.set_param("move_base/mode", "hang")
        self.assertEqual(len(self.goals_during(seconds=1.1)), 1)
        reply = rospy.ServiceProxy("behaviour_node/cancel", Trigger)()
        self.assertTrue(reply.success, reply.message)
        self.assertTrue(self.wait_state("OBSERVING", timeout=1.0))
        rospy.set_param("move_base/mode", "succeed")

    def test_6_far_goal_is_refused(self):
        self.rest()
        self.assertEqual(self.goals_during(seconds=1.5, target=np.array([25.0, 0.0, 0.0])), [])
        with self.lock:
            self.assertTrue(any("beyond max_goal_distance" in m.msg for m in self.logs))

    def test_7_no_server_no_crash_and_a_clear_log(self):
        with self.lock:
            text = [m.msg for m in self.logs if m.name.endswith("behaviour_orphan")]
        self.assertTrue(any("no move_base action server at /absent_move_base" in m
                            for m in text), text)
        self.assertTrue(any("no goal sent" in m for m in text), text)
        reply = rospy.ServiceProxy("behaviour_orphan/cancel", Trigger)()
        self.assertFalse(reply.success)  # alive, answering, and with nothing to cancel
        self.assertTrue(self.wait_state("OBSERVING", node="behaviour_orphan"))


if __name__ == "__main__":
    rostest.rosrun("pointing_gesture", "test_behaviour_node", BehaviourNodeTest)
