# Everyone's body landmarks in one RGB image. header.stamp and header.frame_id are those
# of the image they were read from (the body stage runs at a lower rate than the camera).
# Where more people are kept than are read a run (~body_people_kept > ~body_people), a
# person not read on this image is given with their landmarks of the run before.
# With ~early_newcomer, a run that reads someone new first publishes twice with the
# same stamp: the newcomer (and the others' landmarks of earlier runs) as soon as they
# are read, then everyone the run read.
std_msgs/Header header
BodyLandmarks[] bodies
