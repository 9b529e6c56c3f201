<launch>
  <!-- The whole system on one machine with no camera and no robot: a simulated
       RGB-D camera and detector watching a person who rests, points at the floor and
       rests again (config/scenarios/demo.yaml); the pointing and behaviour nodes; and
       a simulated robot that serves move_base. `make demo` runs this through
       scripts/run_demo, which narrates and exits with the outcome. -->
  <!-- source: sim (the simulated camera and detector) or real (recorded D435 frames
       of ../shared/testdata through the real detector: a man rests, points to his
       left, rests). -->
  <arg name="source" default="sim"/>
  <arg name="sim" value="$(eval source == 'sim')"/>
  <arg name="frames" default="$(find pointing_gesture)/../shared/testdata/d435_pointing"/>
  <arg name="rviz" default="false"/>
  <arg name="scenario" default="$(find pointing_gesture)/config/scenarios/demo.yaml"/>
  <arg name="outlier_rejection" default="cobb"/>
  <arg name="seed" default="0"/>
  <arg name="robot_delay" default="0.0"/>  <!-- seconds the robot waits before driving -->
  <arg name="real_time_factor" default="1.0"/>  <!-- below 1: ROS time slower than the wall clock -->

  <!-- The simulator drives ROS time (/clock): the stream is 30 Hz in ROS time even on
       a machine too slow to render 30 frames a second in real time. -->
  <param name="use_sim_time" value="$(arg sim)"/>

  <node if="$(arg sim)" pkg="pointing_gesture" type="sim_camera_node" name="sim_camera"
        ns="camera" output="screen">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="publish_clock" value="true"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="world_frame" value="map"/>
    <param name="seed" value="$(arg seed)"/>
    <remap from="detections" to="/detections"/>
  </node>

  <node unless="$(arg sim)" pkg="pointing_gesture" type="frame_player_node"
        name="frame_player" ns="camera" output="screen">
    <param name="folder" value="$(arg frames)"/>
    <param name="camera_height" value="1.0"/>
    <param name="wait_for" value="2"/>  <!-- the detector and the pointing node -->
    <rosparam param="playlist">[["00000", 3.0], ["00048", 4.0], ["00056", 30.0]]</rosparam>
  </node>

  <include file="$(find pointing_gesture)/launch/pointing.launch">
    <arg name="rgb_image" value="camera/rgb/image_rect_color"/>
    <arg name="rgb_info" value="camera/rgb/camera_info"/>
    <arg name="depth_image" value="camera/depth_registered/image_rect"/>
    <arg name="outlier_rejection" value="$(arg outlier_rejection)"/>
    <!-- The simulator gives the boxes; real frames go through the real detector. -->
    <arg name="detector" value="$(eval source != 'sim')"/>
  </include>

  <node pkg="pointing_gesture" type="behaviour_node" name="behaviour_node" output="screen">
    <rosparam command="load" file="$(find pointing_gesture)/config/behaviour.yaml"/>
  </node>

  <node pkg="pointing_gesture" type="sim_robot_node" name="sim_robot" output="screen">
    <param name="start_delay" value="$(arg robot_delay)"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find pointing_gesture)/rviz/pointing.rviz"/>
</launch>
