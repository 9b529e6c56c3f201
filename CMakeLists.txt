cmake_minimum_required(VERSION 3.0.2)
project(pointing_gesture)

find_package(catkin REQUIRED COMPONENTS
  message_generation
  std_msgs
  geometry_msgs
  sensor_msgs
)

# The Python library lives in src/pointing_gesture (see setup.py).
catkin_python_setup()

add_message_files(
  FILES
  BodyLandmarks.msg
  BodyLandmarksArray.msg
  Detection.msg
  DetectionArray.msg
  PointingGesture.msg
)

generate_messages(
  DEPENDENCIES
  std_msgs
  geometry_msgs
)

catkin_package(
  CATKIN_DEPENDS message_runtime std_msgs geometry_msgs sensor_msgs
)

# Installs the node scripts with the interpreter catkin was configured with
# (PYTHON_EXECUTABLE), and writes devel-space relays that use the same one.
catkin_install_python(
  PROGRAMS
    scripts/pointing_node
    scripts/detector_node
    scripts/behaviour_node
    scripts/sim_camera_node
    scripts/sim_to_bag
    scripts/sim_robot_node
    scripts/frame_player_node
    scripts/run_demo
    scripts/rviz_screenshot
    scripts/evaluate
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)

install(DIRECTORY launch config rviz
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}
)

# The detector's converted models (`make models`), where detector_node looks for them
# (<package>/.models); without them it says how to make them.
install(DIRECTORY .models/
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/.models
  OPTIONAL
  FILES_MATCHING PATTERN "*.onnx" PATTERN "manifest.json"
  PATTERN "wheel" EXCLUDE
)

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  add_rostest(test/rostest/pointing_node.test)
  add_rostest(test/rostest/behaviour_node.test)
  add_rostest(test/rostest/demo.test)
  add_rostest(test/rostest/detector_node.test)
  add_rostest(test/rostest/detector_compressed.test)
  add_rostest(test/rostest/replay.test)
  add_rostest(test/rostest/real_frames.test)
  add_rostest(test/rostest/demo_real.test)
  add_rostest(test/rostest/faults.test)
  add_rostest(test/rostest/time_jump.test)
  add_rostest(test/rostest/detector_restart.test)
  add_rostest(test/rostest/frame_player.test)
  # Every launch file parses and names what exists, with its default arguments.
  roslaunch_add_file_check(launch/pointing.launch)
  roslaunch_add_file_check(launch/demo.launch)
  roslaunch_add_file_check(launch/demo.launch source:=real)
  roslaunch_add_file_check(launch/robot.launch)
  roslaunch_add_file_check(launch/replay.launch bag:=/tmp/none.bag)
endif()
