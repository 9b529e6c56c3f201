# detector_node parameters (private: ~name). Loaded by launch/pointing.launch.
backend: mediapipe            # mediapipe (shipped face + palm models) | yolo (your own model)
threads: 2                    # onnxruntime threads of the yolo backend's model
palm_threads: 2               # and of the palm model
face_threads: 1               # and for the face model (small: one thread is faster)
max_age: 0.25                 # seconds: older images are dropped, not processed
image_transport: raw          # raw | compressed (JPEG/PNG on <image topic>/compressed)

# mediapipe backend (models converted by `make models` into models_dir)
models_dir: ""                # empty: <package>/.models
face_model: face_detection_full_range_sparse   # or face_detection_short_range
face_crop_model: ""           # the face model of the crop around a tracked face; "": face_model
palm_model: palm_detection_full                # or palm_detection_lite (faster, fewer fists)
face_threshold: 0.5
palm_threshold: 0.35
nms_iou: 0.3
hand_scale: 1.3               # palm box to hand box
tiles: -1                     # tiles per side of the scan for far faces; 0: none; -1: from
max_tile: 512.0               # the image size: tiles of at most max_tile px and the image's
                              # height, 2x2 at least
tile_overlap: 0.25
scan_looks: 5                 # face runs a frame of the scan with nobody tracked; 0: all
face_crop: 4.0                # face crop side, in face sizes
reach_crop: 4.2               # hand crop side, in face sizes
reach: 1.9                    # hand crop centre beside the face, in face sizes
drop: 1.8                     # and below it, in face sizes
max_people: 4                 # tracked faces that get crops, biggest first
newcomer_slot: true           # beside more faces than that, the last crop for a newcomer
face_looks: 2                 # face-model runs per frame while someone is tracked
hand_looks: 1                 # palm-model runs per frame (each costs ~3 face runs)
interleave: false             # true: face looks and hand look on alternate frames (faster, finds less)
body_interleave: true         # the same while the body stage sees every tracked person's wrists
palm_check: true              # before a hand track is born on a palm box, the hand landmark
palm_check_model: hand_landmark_lite   # model looks at it: no hand seen (presence under
palm_presence: 0.25           # palm_presence), no birth yet (knees, pouches, poles)
quick_palm_presence: 0.0      # a palm box it sees a hand in this surely: born at once (0: off)

# Body stage (BlazePose, models from `make models`): in a thread of its own, it gives
# the hands the palm model misses (every pointing hand of d435_pointing on the first
# frame, to 5.4 m) and drops palm boxes far from a person's hands.
body: true
body_rate: 10.0               # Hz at most; each run costs ~10 ms of one core
body_max_age: 0.25            # s: older landmarks give no hands
body_threads: 1
pose_detector_model: pose_detection
pose_landmark_model: pose_landmark_full
pose_threshold: 0.5           # person detector score
pose_presence: 0.5            # the landmark model's person-present flag
body_people: 2                # people read per run
body_people_kept: 3           # people kept from run to run, read body_people a run in turn
crop_merge: 0.25              # person crops nearer than this x their side: one person
redetect_period: 1.0          # s: look for newcomers this often while tracking
new_face_search: true         # a face on no body, new since the last search: search now
read_new_first: true          # the first person a search finds beside those tracked: read at once
new_face_square: true         # such a search only in the person square nearest the face
still_change: 5.0             # grey levels: nobody read and the image as still, no new search
wrist_visibility: 0.5         # least wrist visibility that gives a hand
interleave_wrists: 2          # visible wrists a person's body needs for body_interleave
hand_size: 0.076              # landmark hand box side, fraction of the body crop
hand_centre: 0.8              # its centre: this much of the way from wrist to knuckles
hand_score: 0.6               # score of a landmark hand (and face, times its nose visibility)
hand_reach: 2.0               # palm boxes farther than this (hand sizes) from a hand: dropped
body_faces: true              # a face from the landmarks where the face model found none
face_size: 0.083              # its side, of the body crop (measured on d435_pointing)
face_visibility: 0.5          # least visibility of the nose and both eyes for it
upright: true                 # only bodies read upright: nose above shoulders above hips
person_tiles_from: 1000       # >0 px: images this wide are also searched for people in squares
person_tiles_aspect: 1.3      # >0: and images this many times as wide as tall (640x360, 640x480)
person_tiles_overlap: 0.5     # least overlap of neighbouring squares, of a side (0.5: 1280x720 gets three)
person_tiles_always: false    # false: only while the whole image leaves a face on nobody
hand_check: true              # the hand landmark model looks at a landmark hand before
hand_landmark_model: hand_landmark_lite  # a track is born on it: one it sees no hand in
hand_presence: 0.25           # waits unborn (asked again next match) unless its arm points:
arm_out_angle: 30.0           # deg out of hanging, and straight (shoulder to wrist over the
arm_straight: 0.8             # arm's length in the image), or the wrist this many shoulder
arm_toward_camera: 5.0        # widths in front of the shoulder (a fist seen end on)
hand_crop_side: 3.5           # the hand model's crop there, in palm lengths (wrist to
hand_crop_centre: 0.7         # knuckles): its side, and its centre from the wrist fingerward
quick_birth: true             # a landmark hand the hand check saw is born on its first match
pose_recheck: true            # one born on its arm's pose alone ends once a newer body run has
                              # the arm out of pointing and the hand model sees no hand

# yolo backend
model: ""                     # path to a YOLOv5 / YOLOv8 / YOLO11 ONNX export
layout: auto                  # auto | v5 | v8
class_labels: [hand, face]    # label of each class index: hand, face, or "" to ignore
score_threshold: 0.4
yolo_nms_iou: 0.45
pad_value: 114

# Kalman tracker bank
track: true
iou_threshold: 0.2
min_hits: 3                   # detections before a track is published
hand_min_hits: 0              # the same for hands; 0: min_hits (2: docs/benchmark.md)
max_misses: 5                 # frames a track is predicted without a detection
position_noise: 0.05
size_noise: 0.05
measurement_noise: 0.05
miss_score_decay: 0.8
