<launch>
  <!-- The real robot: a Pioneer with an Intel RealSense. Starts the pointing pipeline
       and the behaviour node; the camera driver, the Pioneer base driver and
       move_base only when asked (none of them is packaged for Debian, so they are
       the user's), and lets the detector run on another machine (a GPU laptop, as in
       the paper) with machine tags.

       roslaunch pointing_gesture robot.launch camera:=true base:=rosaria move_base:=true \
         move_base_params:=$(rospack find my_robot)/config/move_base.yaml -->
  <arg name="camera" default="false"/>          <!-- start realsense2_camera (D4xx) -->
  <arg name="camera_driver" default="realsense2"/> <!-- realsense2 | zr300 (legacy realsense_camera) -->
  <arg name="base" default="none"/>             <!-- none | rosaria | p2os -->
  <arg name="base_port" default="/dev/ttyUSB0"/>
  <arg name="move_base" default="false"/>
  <arg name="move_base_params" default=""/>     <!-- a YAML file with move_base's costmaps and planners -->
  <arg name="detector_host" default="localhost"/>
  <arg name="image_transport" default="raw"/>    <!-- compressed: the detector reads rgb_image/compressed -->
  <arg name="detector_env" default="$(optenv ROS_ENV_LOADER /opt/ros/noetic/env.sh)"/>
  <arg name="robot_host" default="localhost"/>
  <arg name="outlier_rejection" default="cobb"/>
  <arg name="rviz" default="false"/>

  <machine name="robot_machine" address="$(arg robot_host)" default="true"/>

  <!-- Camera topics of each driver. -->
  <arg if="$(eval camera_driver == 'realsense2')" name="rgb_image" value="camera/color/image_raw"/>
  <arg if="$(eval camera_driver == 'realsense2')" name="rgb_info" value="camera/color/camera_info"/>
  <arg if="$(eval camera_driver == 'realsense2')" name="depth_image" value="camera/aligned_depth_to_color/image_raw"/>
  <arg if="$(eval camera_driver == 'zr300')" name="rgb_image" value="camera/rgb/image_rect_color"/>
  <arg if="$(eval camera_driver == 'zr300')" name="rgb_info" value="camera/rgb/camera_info"/>
  <arg if="$(eval camera_driver == 'zr300')" name="depth_image" value="camera/depth_registered/sw_registered/image_rect"/>

  <group if="$(arg camera)">
    <include if="$(eval camera_driver == 'realsense2')"
             file="$(find realsense2_camera)/launch/rs_camera.launch">
      <arg name="align_depth" value="true"/>
      <arg name="color_width" value="640"/>
      <arg name="color_height" value="480"/>
      <arg name="color_fps" value="30"/>
    </include>
    <include if="$(eval camera_driver == 'zr300')"
             file="$(find realsense_camera)/launch/zr300_nodelet_rgbd.launch"/>
  </group>

  <node if="$(eval base == 'rosaria')" pkg="rosaria" type="RosAria" name="RosAria" machine="robot_machine">
    <param name="port" value="$(arg base_port)"/>
    <remap from="RosAria/cmd_vel" to="cmd_vel"/>
  </node>
  <node if="$(eval base == 'p2os')" pkg="p2os_driver" type="p2os_driver" name="p2os_driver" machine="robot_machine">
    <param name="port" value="$(arg base_port)"/>
  </node>

  <node if="$(arg move_base)" pkg="move_base" type="move_base" name="move_base" output="screen"
        machine="robot_machine">
    <rosparam if="$(eval move_base_params != '')" command="load" file="$(arg move_base_params)"/>
  </node>

  <include file="$(find pointing_gesture)/launch/pointing.launch">
    <arg name="rgb_image" value="$(arg rgb_image)"/>
    <arg name="rgb_info" value="$(arg rgb_info)"/>
    <arg name="depth_image" value="$(arg depth_image)"/>
    <arg name="outlier_rejection" value="$(arg outlier_rejection)"/>
    <arg name="detector_host" value="$(arg detector_host)"/>
    <arg name="detector_env" value="$(arg detector_env)"/>
    <arg name="image_transport" value="$(arg image_transport)"/>
  </include>

  <node pkg="pointing_gesture" type="behaviour_node" name="behaviour_node" output="screen"
        machine="robot_machine">
    <rosparam command="load" file="$(find pointing_gesture)/config/behaviour.yaml"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find pointing_gesture)/rviz/pointing.rviz"/>
</launch>
