# Everyone's body landmarks in one RGB image. header.stamp and header.frame_id are those
# of the image they were read from (the body stage runs at a lower rate than the camera).
std_msgs/Header header
BodyLandmarks[] bodies
