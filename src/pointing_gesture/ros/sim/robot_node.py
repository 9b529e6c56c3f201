"""sim_robot_node: a simulated robot base for the demo. Serves move_base
(MoveBaseAction, actionlib), drives a kinematic robot to the goal, and publishes
map -> odom -> base_footprint on tf and nav_msgs/Odometry on `odom`."""
from __future__ import annotations

import math
import threading

import actionlib
import rospy
import tf2_ros
from geometry_msgs.msg import TransformStamped
from move_base_msgs.msg import MoveBaseAction, MoveBaseFeedback, MoveBaseResult
from nav_msgs.msg import Odometry

from ..node import run
from ..params import ParamError, ParamReader
from ...sim.robot import UnicycleRobot
from ..throttled_log import ThrottledLog


def yaw_of(q) -> float:
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


class SimRobotNode:
    def __init__(self):
        reader = ParamReader()
        self.robot = UnicycleRobot(max_speed=reader.get("max_speed", 0.5),
                                   max_turn_rate=reader.get("max_turn_rate", 1.0))
        self.map_frame = reader.get("map_frame", "map")
        self.odom_frame = reader.get("odom_frame", "odom")
        self.base_frame = reader.get("base_frame", "base_footprint")
        self.rate = reader.get("rate", 30.0)
        self.goal_timeout = reader.get("goal_timeout", 60.0)
        self.start_delay = reader.get("start_delay", 0.0)  # "planning" time
        for name in ("rate", "goal_timeout"):
            if not getattr(self, name) > 0:
                raise ParamError(name, "must be positive, not %r" % getattr(self, name))
        reader.warn_unused("sim_robot_node")
        self.log = ThrottledLog("sim_robot_node")
        self.lock = threading.Lock()
        self.last_stamp = None
        self.tf = tf2_ros.TransformBroadcaster()
        self.static_tf = tf2_ros.StaticTransformBroadcaster()
        identity = TransformStamped()
        identity.header.stamp = rospy.Time.now()
        identity.header.frame_id, identity.child_frame_id = self.map_frame, self.odom_frame
        identity.transform.rotation.w = 1.0
        self.static_tf.sendTransform(identity)  # a perfect localisation: map == odom
        self.odom_pub = rospy.Publisher("odom", Odometry, queue_size=10)
        self.timer = rospy.Timer(rospy.Duration(1.0 / self.rate), self.publish_pose, reset=True)
        self.server = actionlib.SimpleActionServer("move_base", MoveBaseAction, self.execute,
                                                   auto_start=False)
        self.server.start()
        rospy.on_shutdown(self.timer.shutdown)

    def publish_pose(self, _event=None):
        with self.lock:
            x, y, yaw = self.robot.x, self.robot.y, self.robot.yaw
        now = rospy.Time.now()
        if now == self.last_stamp:
            return  # under sim time a timer can fire twice at one clock value
        self.last_stamp = now
        t = TransformStamped()
        t.header.stamp, t.header.frame_id, t.child_frame_id = now, self.odom_frame, self.base_frame
        t.transform.translation.x, t.transform.translation.y = x, y
        t.transform.rotation.z, t.transform.rotation.w = math.sin(yaw / 2), math.cos(yaw / 2)
        self.tf.sendTransform(t)
        odom = Odometry()
        odom.header.stamp, odom.header.frame_id = now, self.odom_frame
        odom.child_frame_id = self.base_frame
        odom.pose.pose.position.x, odom.pose.pose.position.y = x, y
        odom.pose.pose.orientation = t.transform.rotation
        self.odom_pub.publish(odom)

    def execute(self, goal):
        pose = goal.target_pose
        if pose.header.frame_id.lstrip("/") not in (self.map_frame, self.odom_frame):
            self.server.set_aborted(MoveBaseResult(), "goal frame %r is not %s"
                                    % (pose.header.frame_id, self.map_frame))
            return
        gx, gy = pose.pose.position.x, pose.pose.position.y
        gyaw = yaw_of(pose.pose.orientation)
        if not all(math.isfinite(v) for v in (gx, gy, gyaw)):
            self.server.set_aborted(MoveBaseResult(), "goal contains NaN")
            return
        rospy.loginfo("sim_robot_node: driving to (%.2f, %.2f), yaw %.0f deg", gx, gy,
                      math.degrees(gyaw))
        rate = rospy.Rate(self.rate, reset=True)
        start = rospy.Time.now()
        moving_from = start + rospy.Duration(self.start_delay)
        while not rospy.is_shutdown():
            if self.server.is_preempt_requested():
                self.server.set_preempted()
                return
            if (rospy.Time.now() - start).to_sec() > self.goal_timeout:
                self.server.set_aborted(MoveBaseResult(), "did not arrive in time")
                return
            if rospy.Time.now() < moving_from:
                rate.sleep()
                continue
            with self.lock:
                arrived = self.robot.step(1.0 / self.rate, gx, gy, gyaw)
                feedback = MoveBaseFeedback()
                feedback.base_position.header.frame_id = self.map_frame
                feedback.base_position.pose.position.x = self.robot.x
                feedback.base_position.pose.position.y = self.robot.y
            self.server.publish_feedback(feedback)
            if arrived:
                self.server.set_succeeded(MoveBaseResult())
                return
            rate.sleep()


def main():
    run("sim_robot_node", SimRobotNode)
