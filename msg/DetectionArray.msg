# All detections in one RGB image. header.stamp and header.frame_id are those of
# the image the boxes were found in.
std_msgs/Header header
Detection[] detections
