# For pictures (scripts/rviz_screenshot): the demo person points farther out (the
# ray 40 deg below the horizontal, well inside is_pointing's 55) and holds it for
# 60 s. Positions are metres in the world frame (map in the demo: the robot starts
# at its origin facing +x), floor at z = 0.
camera:              # a RealSense D435 colour stream at 640x480 on a Pioneer mast
  fx: 615.0
  fy: 615.0
  cx: 319.5
  cy: 239.5
  width: 640
  height: 480
  camera_height: 1.1
  pitch_deg: -8.0    # tilted up 8 degrees
room:
  wall_distance: 7.0
depth_noise: default # config/sim_depth_noise.yaml; or "none", or a path
detector:
  scale: 1.15
  jitter: 0.04
  miss_rate: 0.03
people:
  - position: [2.5, 0.0]
    height: 1.75
    track_id: 1
    timeline:
      - {state: rest, duration: 2.0}
      - {state: point, target: [1.2, -1.3], duration: 60.0}
      - {state: rest, duration: 1.0}
