"""The ROS 1 layer: message conversion, parameters and node classes. The only part
of the package that imports rospy, message types, tf2 or actionlib."""
