"""Pointing-gesture detection from RGB-D images.

Everything in this package except ``pointing_gesture.ros`` is plain Python over numpy:
no rospy, no message types, so it is unit-tested without a ROS master and reusable
offline (evaluation, bag replay). ``pointing_gesture.ros`` is the thin node layer.
"""
