<launch>
  <!-- Everything running on one machine, for bench/bench_system.py: real D435 frames
       played forth and back at 30 Hz (varied, not one frame repeated), the detector,
       pointing and behaviour nodes with their defaults. -->
  <arg name="folder"/>
  <arg name="body" default="true"/>
  <!-- Checks that may be turned off for an A/B run (docs/benchmark.md): set after
       pointing.launch has loaded config/detector.yaml; the defaults are its own. -->
  <arg name="hand_check" default="true"/>
  <arg name="palm_check" default="true"/>
  <arg name="hand_landmark_model" default="hand_landmark_lite"/>
  <!-- A D435 stream the recorded frames are put on ("" as recorded, "1280x720"). -->
  <arg name="canvas" default=""/>
  <node pkg="pointing_gesture" type="frame_player_node" name="frame_player" ns="camera">
    <param name="folder" value="$(arg folder)"/>
    <param name="wait_for" value="2"/>
    <param name="canvas" value="$(arg canvas)"/>
  </node>
  <include file="$(find pointing_gesture)/launch/pointing.launch">
    <arg name="rgb_image" value="camera/rgb/image_rect_color"/>
    <arg name="rgb_info" value="camera/rgb/camera_info"/>
    <arg name="depth_image" value="camera/depth_registered/image_rect"/>
    <arg name="body" value="$(arg body)"/>
  </include>
  <param name="detector_node/hand_check" value="$(arg hand_check)"/>
  <param name="detector_node/palm_check" value="$(arg palm_check)"/>
  <param name="detector_node/hand_landmark_model" value="$(arg hand_landmark_model)"/>
  <node pkg="pointing_gesture" type="behaviour_node" name="behaviour_node">
    <rosparam command="load" file="$(find pointing_gesture)/config/behaviour.yaml"/>
    <param name="server_timeout" value="0.5"/>
    <param name="goal_frame" value="base_footprint"/>
  </node>
</launch>
