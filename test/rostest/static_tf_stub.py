#!/usr/bin/env python3
"""A stand-in for tf2_ros' static_transform_publisher (Debian's tf2_ros has no
binary): `static_tf_stub.py PARENT CHILD` latches an identity transform."""
import sys

import rospy
import tf2_ros
from geometry_msgs.msg import TransformStamped

if __name__ == "__main__":
    rospy.init_node("static_tf_stub", anonymous=True)
    parent, child = rospy.myargv(sys.argv)[1:3]
    t = TransformStamped()
    t.header.stamp, t.header.frame_id, t.child_frame_id = rospy.Time.now(), parent, child
    t.transform.rotation.w = 1.0
    broadcaster = tf2_ros.StaticTransformBroadcaster()
    broadcaster.sendTransform(t)
    rospy.spin()
