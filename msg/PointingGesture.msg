# One person's pointing gesture in one RGB-D frame.
# header: stamp of the RGB-D frame; frame_id = the camera optical frame in which
# face, hand and direction are expressed (REP-103 optical: x right, y down, z ahead).
std_msgs/Header header

geometry_msgs/Point face        # face (eye) keypoint, metres
geometry_msgs/Point hand        # pointing-hand keypoint, metres
geometry_msgs/Vector3 direction # unit vector from face to hand
float32 hand_face_distance      # |hand - face|, metres (arm extension cue)

string method                   # e.g. "cobb/mean", "dbscan/median"
uint32 face_points              # inlier depth points behind the face keypoint
uint32 hand_points              # inlier depth points behind the hand keypoint

bool is_pointing                # arm raised and extended, not resting
bool target_valid               # the ray meets the floor ahead, in range
geometry_msgs/PointStamped target  # where the ray meets the floor, in the ground frame, z = 0
                                   # (all zero when target_valid is false)

uint32 face_track_id            # from the detections; 0 = untracked
uint32 hand_track_id
