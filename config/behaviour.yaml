# behaviour_node parameters (private: ~name). Loaded by launch/robot.launch and demo.launch.

# Stability window (the paper: 30 targets, low covariance; any rate from 10 to 30 Hz)
window_size: 30
window_duration: 3.5          # seconds the 30 targets may span (30 at 10 Hz: 2.9 s)
covariance_threshold: 0.01    # m^2: largest eigenvalue of the targets' 2x2 covariance
max_gap: 0.35                 # seconds between targets; longer clears the window
max_jump: 0.5                 # metres from the window mean; farther clears it

# Who is followed
person_selection: steadiest   # steadiest | nearest
person_match_distance: 0.5    # metres: untracked faces this close are the same person
person_timeout: 2.0           # seconds without a gesture before a person is forgotten

# Goals
goal_frame: map               # frame of the move_base goal
robot_frame: base_footprint   # where the robot is, for max_goal_distance
max_goal_distance: 10.0       # metres from the robot
goal_timeout: 120.0           # seconds before a goal is cancelled
cooldown: 3.0                 # seconds after a goal before the next may be sent
allow_redirect: false         # a new steady gesture preempts the current goal
server_timeout: 5.0           # seconds after start-up before an absent move_base is reported
server_lost_after: 2.0        # seconds without its status (5 Hz): move_base is gone
tf_timeout: 0.1               # seconds to wait for a target's transform
