#!/usr/bin/env python3
"""A move_base stand-in for tests: a real actionlib MoveBaseAction server that records
each goal and succeeds, aborts or hangs (until preempted), as ~mode says at the time
the goal arrives. Events go out on ~events: goal, succeeded, aborted, preempted."""
import actionlib
import rospy
from geometry_msgs.msg import PoseStamped
from move_base_msgs.msg import MoveBaseAction, MoveBaseResult
from std_msgs.msg import String


class MoveBaseStub:
    def __init__(self):
        self.received = rospy.Publisher("~received", PoseStamped, queue_size=10, latch=True)
        self.events = rospy.Publisher("~events", String, queue_size=10)
        self.server = actionlib.SimpleActionServer("move_base", MoveBaseAction, self.execute,
                                                   auto_start=False)
        self.server.start()
        # actionlib's status timer dies when ROS time goes back (the real move_base, in
        # C++, lives on): give it one that survives, as the stand-in must.
        inner = self.server.action_server
        inner.status_timer.shutdown()
        inner.status_timer = rospy.Timer(rospy.Duration(1.0 / inner.status_frequency),
                                         inner.publish_status_async, reset=True)

    def execute(self, goal):
        mode = rospy.get_param("~mode", "succeed")
        self.received.publish(goal.target_pose)
        self.events.publish(String("goal"))
        rate = rospy.Rate(50, reset=True)
        end = rospy.Time.now() + rospy.Duration(float(rospy.get_param("~duration", 0.2)))
        while not rospy.is_shutdown():
            if self.server.is_preempt_requested():
                self.server.set_preempted()
                self.events.publish(String("preempted"))
                return
            if mode != "hang" and rospy.Time.now() >= end:
                break
            rate.sleep()
        if mode == "abort":
            self.server.set_aborted(MoveBaseResult())
            self.events.publish(String("aborted"))
        else:
            self.server.set_succeeded(MoveBaseResult())
            self.events.publish(String("succeeded"))


if __name__ == "__main__":
    rospy.init_node("move_base")
    MoveBaseStub()
    rospy.spin()
