<?xml version="1.0"?>
<package format="3">
  <name>pointing_gesture</name>
  <version>0.1.0</version>
  <description>
    Pointing-gesture detection from a commodity RGB-D camera: hands and faces found in
    the RGB frame, keypoints from the registered depth (CoBB or DBSCAN outlier
    rejection), a face-to-hand ray intersected with the floor through tf2, and a
    behaviour node that sends a steady pointing target to move_base. After Azari, Lim
    and Vaughan, "Commodifying Pointing in HRI" (SFU Autonomy Lab).
  </description>
  <maintainer email="maintainers@pointing-gesture.invalid">pointing_gesture maintainers</maintainer>
  <license>MIT</license>

  <buildtool_depend>catkin</buildtool_depend>
  <buildtool_depend condition="$ROS_PYTHON_VERSION == 3">python3-setuptools</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <build_export_depend>message_runtime</build_export_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>

  <exec_depend>rospy</exec_depend>
  <exec_depend>message_filters</exec_depend>
  <exec_depend>cv_bridge</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>actionlib</exec_depend>
  <exec_depend>actionlib_msgs</exec_depend>
  <exec_depend>move_base_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>diagnostic_updater</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>rospkg</exec_depend>
  <!-- rviz is optional (rviz:=true in the launch files): a robot without a display
       installs without it; install ros-noetic-rviz where you watch. -->
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend condition="$ROS_PYTHON_VERSION == 3">python3-numpy</exec_depend>
  <exec_depend condition="$ROS_PYTHON_VERSION == 3">python3-opencv</exec_depend>
  <exec_depend condition="$ROS_PYTHON_VERSION == 3">python3-scipy</exec_depend>
  <exec_depend condition="$ROS_PYTHON_VERSION == 3">python3-yaml</exec_depend>
  <exec_depend condition="$ROS_PYTHON_VERSION == 3">python3-matplotlib</exec_depend>
  <exec_depend condition="$ROS_PYTHON_VERSION == 3">python3-onnxruntime-pip</exec_depend>
  <exec_depend condition="$ROS_PYTHON_VERSION == 3">python3-filterpy-pip</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend condition="$ROS_PYTHON_VERSION == 3">python3-pytest</test_depend>
  <!-- scikit-learn's DBSCAN is the reference the vectorised 1-D DBSCAN is tested against -->
  <test_depend condition="$ROS_PYTHON_VERSION == 3">python3-sklearn</test_depend>
</package>
