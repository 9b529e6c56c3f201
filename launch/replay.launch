<launch>
  <!-- The pipeline over a recorded bag: roslaunch pointing_gesture replay.launch
       bag:=/path/to/recording.bag. The bag holds the camera topics (and detections,
       until the detector node runs here) and /tf, /tf_static; scripts/sim_to_bag writes
       such a bag from a scenario. Time comes from the bag (/clock). -->
  <arg name="bag"/>
  <arg name="rate" default="1.0"/>
  <arg name="rgb_image" default="camera/rgb/image_rect_color"/>
  <arg name="rgb_info" default="camera/rgb/camera_info"/>
  <arg name="depth_image" default="camera/depth_registered/image_rect"/>
  <arg name="behaviour" default="false"/>
  <arg name="rviz" default="false"/>

  <param name="use_sim_time" value="true"/>
  <node pkg="rosbag" type="play" name="player" required="true" output="screen"
        args="--quiet --clock --rate $(arg rate) $(arg bag)"/>

  <arg name="detector" default="false"/>  <!-- true when the bag has no detections -->

  <include file="$(find pointing_gesture)/launch/pointing.launch">
    <arg name="detector" value="$(arg detector)"/>
    <arg name="rgb_image" value="$(arg rgb_image)"/>
    <arg name="rgb_info" value="$(arg rgb_info)"/>
    <arg name="depth_image" value="$(arg depth_image)"/>
  </include>

  <node if="$(arg behaviour)" pkg="pointing_gesture" type="behaviour_node" name="behaviour_node"
        output="screen">
    <rosparam command="load" file="$(find pointing_gesture)/config/behaviour.yaml"/>
    <param name="goal_frame" value="base_footprint"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find pointing_gesture)/rviz/pointing.rviz"/>
</launch>
