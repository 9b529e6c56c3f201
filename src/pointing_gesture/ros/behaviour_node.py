"""behaviour_node: a steady pointing gesture becomes a move_base goal."""
from __future__ import annotations

import math
import threading
import time

import actionlib
import diagnostic_updater
import rospy
import tf2_ros
from actionlib_msgs.msg import GoalStatus, GoalStatusArray
from diagnostic_msgs.msg import DiagnosticStatus
from geometry_msgs.msg import PoseStamped, Quaternion
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from std_msgs.msg import String
from std_srvs.srv import Trigger, TriggerResponse
from visualization_msgs.msg import Marker, MarkerArray

from pointing_gesture.msg import PointingGesture

from ..behaviour import (ABORTED, CANCELLED, NAVIGATING, PREEMPTED, REJECTED, SERVER_LOST,
                         SUCCEEDED, TIMED_OUT, Behaviour, BehaviourOptions, Goal, Observation,
                         WindowOptions, goal_problem)
from .conversions import transform_from_msg
from .throttled_log import ThrottledLog
from .node import run
from .params import ParamError, ParamReader

OUTCOMES = {GoalStatus.SUCCEEDED: SUCCEEDED, GoalStatus.ABORTED: ABORTED,
            GoalStatus.PREEMPTED: PREEMPTED, GoalStatus.REJECTED: REJECTED,
            GoalStatus.RECALLED: CANCELLED, GoalStatus.LOST: ABORTED}


def keep_goal_ids_increasing(client: actionlib.SimpleActionClient) -> None:
    """Stamps each goal ID after the last one, even when ROS time went back.

    A SimpleActionServer (move_base's included, C++ and Python) cancels any goal
    stamped before the goal it last ran, so after a bag loop or a simulator reset
    every new goal would be cancelled on arrival until time caught up. actionlib
    offers no way to pass a goal ID, hence the wrapper around its generator."""
    manager = client.action_client.manager
    generate = manager._generate_id
    last = [rospy.Time(0)]

    def generate_after_last():
        goal_id = generate()
        if goal_id.stamp <= last[0]:
            goal_id.stamp = last[0] + rospy.Duration(0, 1000)
        last[0] = goal_id.stamp
        return goal_id

    manager._generate_id = generate_after_last


def yaw_quaternion(yaw: float) -> Quaternion:
    return Quaternion(0.0, 0.0, math.sin(yaw / 2.0), math.cos(yaw / 2.0))


class BehaviourNode:
    """Gestures in, one move_base goal per steady gesture out. The action server is
    watched, never waited for: its status topic (5 Hz from any actionlib server) says
    whether it is there, so the gesture callback never blocks, a server that appears
    later is used from then on, and one that dies mid-goal is noticed."""

    def __init__(self):
        reader = ParamReader()
        self.options = reader.options(BehaviourOptions, window=reader.options(WindowOptions))
        self.behaviour = Behaviour(self.options)
        self.log = ThrottledLog("behaviour_node")
        self.goal_frame = reader.get("goal_frame", "map")
        self.robot_frame = reader.get("robot_frame", "base_footprint")
        self.tf_timeout = rospy.Duration(reader.get("tf_timeout", 0.1))
        self.server_timeout = reader.get("server_timeout", 5.0)
        self.server_lost_after = reader.get("server_lost_after", 2.0)
        for name in ("server_timeout", "server_lost_after"):
            if not getattr(self, name) > 0:
                raise ParamError(name, "must be positive, not %r" % getattr(self, name))
        reader.warn_unused("behaviour_node")
        self.lock = threading.RLock()  # gestures, action callbacks and timers share state

        # Everything a callback touches exists before the first subscriber does.
        self.started = time.monotonic()
        self.last_status = None        # wall clock of the server's last status message
        self.server_state = "waiting"  # waiting | connected | lost
        self.last_now = rospy.get_time()
        self.last_report = -float("inf")
        self.tf_buffer = tf2_ros.Buffer()
        self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)
        self.state_pub = rospy.Publisher("~state", String, queue_size=1, latch=True)
        self.goal_pub = rospy.Publisher("~goal", MarkerArray, queue_size=1, latch=True)
        self.client = actionlib.SimpleActionClient("move_base", MoveBaseAction)
        keep_goal_ids_increasing(self.client)
        self.action_name = rospy.resolve_name("move_base")
        self.updater = diagnostic_updater.Updater()
        self.updater.setHardwareID("move_base")
        self.updater.add("behaviour_node: move_base", self.report_server)
        self.publish_state(self.behaviour.state)
        self.status_sub = rospy.Subscriber("move_base/status", GoalStatusArray,
                                           self.on_server_status, queue_size=1)
        self.cancel_srv = rospy.Service("~cancel", Trigger, self.on_cancel)
        self.sub = rospy.Subscriber("pointing", PointingGesture, self.on_gesture, queue_size=30)
        # reset: the timer survives ROS time going back (a bag looping, a sim reset).
        self.timer = rospy.Timer(rospy.Duration(0.1), self.on_timer, reset=True)
        rospy.on_shutdown(self.shutdown)
        rospy.loginfo("behaviour_node: watching %s for gestures; move_base at %s",
                      rospy.resolve_name("pointing"), self.action_name)

    # --- the action server ----------------------------------------------------------
    def on_server_status(self, _msg):
        self.last_status = time.monotonic()

    def server_ready(self) -> bool:
        """The server's status is fresh and its goal, cancel, result and feedback
        topics are connected: what SimpleActionClient.wait_for_server checks, without
        waiting (which, under a paused /clock, would wait for ever)."""
        if self.last_status is None or \
                time.monotonic() - self.last_status > self.server_lost_after:
            return False
        client = self.client.action_client
        status = client.last_status_msg
        if status is None:
            return False
        server = status._connection_header["callerid"]
        return (client.pub_goal.impl.has_connection(server)
                and client.pub_cancel.impl.has_connection(server)
                and any(c.callerid_pub == server for c in client.result_sub.impl.connections)
                and any(c.callerid_pub == server for c in client.feedback_sub.impl.connections))

    def watch_server(self) -> None:
        """Says when the server comes, goes or never came; gives up a goal whose
        server died (goal_timeout stays the limit for a live, slow one)."""
        ready = self.server_ready()
        if ready and self.server_state != "connected":
            rospy.loginfo("behaviour_node: connected to move_base at %s", self.action_name)
            self.server_state = "connected"
        elif not ready and self.server_state == "connected":
            self.server_state = "lost"
            silent = (time.monotonic() - self.last_status) if self.last_status else 0.0
            during_goal = self.behaviour.state == NAVIGATING
            rospy.logerr("behaviour_node: move_base at %s stopped answering (its connections "
                         "closed or its last status came %.1f s ago)%s", self.action_name,
                         silent, " during a goal: goal given up, observing again"
                         if during_goal else "")
            if during_goal:
                self.behaviour.goal_done(SERVER_LOST, rospy.get_time())
                self.client.stop_tracking_goal()
                self.publish_state(self.behaviour.state)
        elif not ready and self.server_state == "waiting" and \
                time.monotonic() - self.started > self.server_timeout:
            self.log.warn("no move_base action server at %s after %.1f s: waiting for it; "
                          "gestures are watched, no goal can be sent until it appears"
                          % (self.action_name, time.monotonic() - self.started))

    def report_server(self, stat):
        if self.server_state == "connected":
            stat.summary(DiagnosticStatus.OK, "connected")
        elif self.server_state == "waiting":
            stat.summary(DiagnosticStatus.WARN, "waiting for the action server")
        else:
            stat.summary(DiagnosticStatus.ERROR, "the action server stopped answering")
        stat.add("action", self.action_name)
        stat.add("state", self.behaviour.state)
        stat.add("seconds since its last status",
                 "%.1f" % (time.monotonic() - self.last_status) if self.last_status else "never")
        return stat

    # --- input --------------------------------------------------------------------
    def observation(self, msg: PointingGesture):
        """The gesture's target and heading in the goal frame, or None."""
        stamp = msg.header.stamp
        try:
            to_goal = transform_from_msg(self.tf_buffer.lookup_transform(
                self.goal_frame, msg.target.header.frame_id, stamp, self.tf_timeout).transform)
            camera_to_goal = transform_from_msg(self.tf_buffer.lookup_transform(
                self.goal_frame, msg.header.frame_id, stamp, self.tf_timeout).transform)
        except (tf2_ros.TransformException, ValueError) as why:
            self.log.warn("cannot put targets in %s: %s" % (self.goal_frame, why))
            return None
        p = msg.target.point
        target = to_goal.apply([p.x, p.y, p.z])
        d = camera_to_goal.apply_vector([msg.direction.x, msg.direction.y, msg.direction.z])
        if math.hypot(d[0], d[1]) < 1e-6:
            return None
        face = (msg.face.x, msg.face.y, msg.face.z)
        return Observation(stamp.to_sec(), (float(target[0]), float(target[1])),
                           math.atan2(d[1], d[0]), int(msg.face_track_id), face)

    def on_gesture(self, msg: PointingGesture):
        if not (msg.is_pointing and msg.target_valid):
            return
        obs = self.observation(msg)
        if obs is None or not obs.is_finite:
            if obs is not None:
                self.log.warn("ignored a gesture with NaN")
            return
        with self.lock:
            self.check_clock()
            resets = self.behaviour.time_resets
            goal = self.behaviour.observe(obs, rospy.get_time(), time.monotonic())
            if self.behaviour.time_resets != resets:
                self.log.warn("targets kept in time dropped: %s" % self.behaviour.last_time_reset)
            if goal is not None:
                self.send(goal)

    # --- goals --------------------------------------------------------------------
    def robot_xy(self):
        try:
            t = self.tf_buffer.lookup_transform(self.goal_frame, self.robot_frame, rospy.Time(0),
                                                self.tf_timeout).transform.translation
        except tf2_ros.TransformException as why:
            self.log.warn("robot pose unknown: %s" % why)
            return None
        return (t.x, t.y)

    def send(self, goal: Goal):
        problem = goal_problem(goal, self.robot_xy(), self.options.max_goal_distance)
        if problem:
            self.log.warn("refused goal (%.2f, %.2f): %s" % (goal.x, goal.y, problem))
            return
        if not self.server_ready():
            self.log.error("steady gesture at (%.2f, %.2f) but no move_base server at %s "
                           "(waiting for it): no goal sent" % (goal.x, goal.y, self.action_name))
            return
        target = MoveBaseGoal()
        target.target_pose.header.frame_id = self.goal_frame
        target.target_pose.header.stamp = rospy.Time.from_sec(goal.stamp)
        target.target_pose.pose.position.x = goal.x
        target.target_pose.pose.position.y = goal.y
        target.target_pose.pose.orientation = yaw_quaternion(goal.yaw)
        self.behaviour.goal_sent(goal, rospy.get_time())
        self.client.send_goal(target, done_cb=self.on_done)
        rospy.loginfo("behaviour_node: goal sent: (%.2f, %.2f) in %s, yaw %.0f deg, from %d "
                      "targets, spread %.4f m^2", goal.x, goal.y, self.goal_frame,
                      math.degrees(goal.yaw), goal.count, goal.spread)
        self.publish_goal_marker(target.target_pose)
        self.publish_state(NAVIGATING)

    def on_done(self, status, _result):
        with self.lock:
            outcome = OUTCOMES.get(status, ABORTED)
            if self.behaviour.state != NAVIGATING:
                return
            rospy.loginfo("behaviour_node: goal ended: %s", outcome)
            self.behaviour.goal_done(outcome, rospy.get_time())
            self.publish_state(self.behaviour.state)

    def check_clock(self) -> None:
        """ROS time going back (use_sim_time: a bag looping, a simulator reset): the
        windows start again and goal timings keep what had elapsed."""
        now = rospy.get_time()
        if now < self.last_now:
            self.log.warn("ROS time moved back %.1f s: targets dropped, timings kept"
                          % (self.last_now - now))
            self.behaviour.clock_moved(now - self.last_now)
        self.last_now = now

    def on_timer(self, _event):
        with self.lock:
            self.check_clock()
            self.watch_server()
            if time.monotonic() - self.last_report >= 1.0:  # wall clock: time may go back
                self.last_report = time.monotonic()
                self.updater.force_update()
            if self.behaviour.timed_out(rospy.get_time()):
                rospy.logwarn("behaviour_node: goal took longer than %.0f s: cancelled",
                              self.options.goal_timeout)
                self.behaviour.goal_done(TIMED_OUT, rospy.get_time())
                self.client.cancel_goal()
                self.publish_state(self.behaviour.state)

    def on_cancel(self, _req):
        with self.lock:
            if self.behaviour.state != NAVIGATING:
                return TriggerResponse(success=False, message="no goal to cancel")
            self.behaviour.goal_done(CANCELLED, rospy.get_time())
            self.client.cancel_goal()
            self.publish_state(self.behaviour.state)
            return TriggerResponse(success=True, message="goal cancelled")

    # --- output -------------------------------------------------------------------
    def publish_state(self, state: str):
        self.state_pub.publish(String(state))

    def publish_goal_marker(self, pose: PoseStamped):
        arrow = Marker()
        arrow.header = pose.header
        arrow.ns, arrow.id, arrow.type, arrow.action = "goal", 0, Marker.ARROW, Marker.ADD
        arrow.pose = pose.pose
        arrow.scale.x, arrow.scale.y, arrow.scale.z = 0.5, 0.08, 0.08
        arrow.color.r, arrow.color.g, arrow.color.b, arrow.color.a = 0.1, 0.4, 1.0, 1.0
        self.goal_pub.publish(MarkerArray(markers=[arrow]))

    def shutdown(self):
        self.timer.shutdown()
        self.sub.unregister()
        with self.lock:
            if self.behaviour.state == NAVIGATING:
                self.client.cancel_goal()


def main():
    run("behaviour_node", BehaviourNode)
