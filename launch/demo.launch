<launch>
  <!-- The whole system on one machine with no camera and no robot: a simulated
       camera watching a person who rests, points at the floor and rests again; the
       pointing and behaviour nodes; and a simulated robot that serves move_base.
       `make demo` runs this through scripts/run_demo, which narrates and exits. -->
  <arg name="rviz" default="false"/>
  <arg name="face" default="[2.5, 0.0, 1.55]"/>     <!-- eyes, map frame, metres -->
  <arg name="target" default="[1.5, -0.8]"/>       <!-- pointed floor target, map frame -->
  <arg name="depth_noise" default="0.005"/>
  <arg name="outlier_rejection" default="cobb"/>

  <node pkg="pointing_gesture" type="synthetic_camera_node" name="sim_camera" ns="camera"
        output="screen">
    <param name="world_frame" value="map"/>
    <rosparam param="face" subst_value="true">$(arg face)</rosparam>
    <rosparam param="target" subst_value="true">$(arg target)</rosparam>
    <param name="depth_noise" value="$(arg depth_noise)"/>
    <param name="camera_height" value="1.0"/>
    <param name="rest_before" value="3.0"/>
    <param name="point_for" value="4.0"/>
    <remap from="detections" to="/detections"/>
  </node>

  <include file="$(find pointing_gesture)/launch/pointing.launch">
    <arg name="rgb_image" value="camera/rgb/image_rect_color"/>
    <arg name="rgb_info" value="camera/rgb/camera_info"/>
    <arg name="depth_image" value="camera/depth_registered/image_rect"/>
    <arg name="outlier_rejection" value="$(arg outlier_rejection)"/>
  </include>

  <node pkg="pointing_gesture" type="behaviour_node" name="behaviour_node" output="screen">
    <rosparam command="load" file="$(find pointing_gesture)/config/behaviour.yaml"/>
  </node>

  <node pkg="pointing_gesture" type="sim_robot_node" name="sim_robot" output="screen"/>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find pointing_gesture)/rviz/pointing.rviz"/>
</launch>
