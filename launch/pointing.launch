<launch>
  <!-- The pointing pipeline on a camera's topics: the detector (hands and faces on the
       CPU) and the pointing node. Defaults fit realsense2_camera (D4xx) with
       align_depth:=true; for the legacy ZR300 driver (realsense_camera) use
       rgb_image:=camera/rgb/image_rect_color rgb_info:=camera/rgb/camera_info
       depth_image:=camera/depth_registered/sw_registered/image_rect -->
  <arg name="rgb_image" default="camera/color/image_raw"/>
  <arg name="rgb_info" default="camera/color/camera_info"/>
  <arg name="depth_image" default="camera/aligned_depth_to_color/image_raw"/>
  <arg name="detections" default="detections"/>
  <arg name="body_landmarks" default="body_landmarks"/>
  <arg name="detector" default="true"/>          <!-- false: detections come from elsewhere -->
  <arg name="detector_backend" default="mediapipe"/>
  <arg name="body" default="true"/>              <!-- false: no BlazePose body stage -->
  <arg name="detector_host" default="localhost"/> <!-- run the detector on another machine -->
  <arg name="image_transport" default="raw"/>    <!-- compressed: read rgb_image/compressed -->
  <arg name="detector_env" default="$(optenv ROS_ENV_LOADER /opt/ros/noetic/env.sh)"/>
  <arg name="ground" default="tf"/>
  <arg name="ground_frame" default="base_footprint"/>
  <arg name="outlier_rejection" default="cobb"/>

  <!-- One BLAS thread: idle OpenBLAS workers spin (where threadpoolctl is missing,
       pointing_gesture.threads cannot limit them at run time). -->
  <env name="OPENBLAS_NUM_THREADS" value="1"/>

  <machine name="detector_machine" address="$(arg detector_host)"
           env-loader="$(arg detector_env)" default="never"/>

  <node if="$(arg detector)" pkg="pointing_gesture" type="detector_node" name="detector_node"
        output="screen" machine="detector_machine">
    <rosparam command="load" file="$(find pointing_gesture)/config/detector.yaml"/>
    <param name="backend" value="$(arg detector_backend)"/>
    <param name="body" value="$(arg body)"/>
    <param name="image_transport" value="$(arg image_transport)"/>
    <remap from="rgb/image_rect_color" to="$(arg rgb_image)"/>
    <remap from="detections" to="$(arg detections)"/>
    <remap from="body_landmarks" to="$(arg body_landmarks)"/>
  </node>

  <node pkg="pointing_gesture" type="pointing_node" name="pointing_node" output="screen">
    <rosparam command="load" file="$(find pointing_gesture)/config/pointing.yaml"/>
    <param name="ground" value="$(arg ground)"/>
    <param name="ground_frame" value="$(arg ground_frame)"/>
    <param name="outlier_rejection" value="$(arg outlier_rejection)"/>
    <!-- Not the colour image: the detections and camera_info carry what it needs. -->
    <remap from="rgb/camera_info" to="$(arg rgb_info)"/>
    <remap from="depth_registered/image_rect" to="$(arg depth_image)"/>
    <remap from="detections" to="$(arg detections)"/>
    <remap from="body_landmarks" to="$(arg body_landmarks)"/>
  </node>
</launch>
