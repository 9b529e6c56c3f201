# pointing_node parameters (private: ~name). Loaded by launch/pointing.launch.

# Keypoints from the depth inside each box (pointing_gesture.keypoints)
outlier_rejection: cobb     # cobb | dbscan | robust
depth_statistic: median     # median | mean (the paper's choice) | closest
cobb_radius: 0.35           # CoBB circle radius, fraction of min(box w, h)
dbscan_eps: 0.05            # metres: DBSCAN neighbourhood on depth
dbscan_min_samples: 10      # pixels to make a DBSCAN core point
dbscan_cluster: largest     # largest | closest: which DBSCAN cluster is the hand/face
min_points: 5               # fewer inlier depth pixels: no keypoint
min_depth: 0.2              # metres; depth outside [min_depth, max_depth] is no data
max_depth: 10.0
hand_percentile: 20.0       # robust: the hand's depth search starts at this percentile
band: 0.08                  # robust: metres kept either side of the depths' median
face_radius: 0.25           # robust: face read inside this fraction of min(box w, h)

# Per-track smoothing of the keypoints (pointing_gesture.smoothing); ~raw has the unsmoothed
smoothing_window: 0.6       # seconds of frames averaged per tracked face and hand; 0: off
smoothing_jump: 0.15        # metres across the image (4x that in depth) from its track's mean: start again

# People and gestures (pointing_gesture.gesture)
hand_selection: pointing    # pointing (farthest out) | topmost (paper) | highest | farthest
max_hand_face_distance: 1.2 # metres: a hand farther from every face belongs to nobody
min_extension: 0.45         # metres face-to-hand for is_pointing
min_reach: 0.28             # metres of horizontal face-to-hand offset for is_pointing
max_depression_deg: 60.0    # a ray steeper than this below the horizontal is a resting arm
min_background_behind: 0.3  # of the depth around a pointing hand, this much must lie 0.25 m+ behind it
# With the detector's body landmarks (shoulders), is_pointing is read from the torso instead:
min_torso_reach: 0.32       # metres of horizontal shoulders'-centre-to-hand offset
torso_background_behind: 0.0  # and this much background around the hand (0: not asked)
body_max_age: 0.3           # seconds: body landmarks this far from a frame's stamp are used for it
arms_out_reach: 0.4         # metres: both hands this far out to opposite sides is no pointing
face_on_hand_distance: 0.2  # metres: a "face" this near a hand, and
fist_face_ratio: 0.8        # under this fraction of a nearby face's width, is a fist

# The floor
ground: tf                  # tf: z = 0 of ground_frame via tf2 | fixed: level camera
ground_frame: base_footprint
camera_height: 1.0          # metres, ground: fixed only
camera_pitch_deg: 0.0       # downward tilt, ground: fixed only
max_range: 10.0             # metres from the ground frame's origin
tf_timeout: 0.05            # seconds to wait for the camera's transform (never past max_age)
max_age: 0.25               # seconds: frames older than this, waiting or done, are dropped

# Time synchronisation of RGB, camera_info, depth and detections: each detections
# message with every other input's message nearest its stamp (ros/sync.py)
sync_slop: 0.05             # seconds
sync_queue_size: 10
