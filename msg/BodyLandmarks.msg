# One person's body landmarks from BlazePose (the detector's body stage), in pixels of
# the RGB image named by the enclosing BodyLandmarksArray's header. x, y and visibility
# hold the 33 landmarks in BlazePose's order; the constants name the ones this package
# reads. Left and right are the person's own, as BlazePose labels them (an arm across
# the body can be given to the other shoulder).
uint8 NOSE=0
uint8 LEFT_SHOULDER=11
uint8 RIGHT_SHOULDER=12
uint8 LEFT_ELBOW=13
uint8 RIGHT_ELBOW=14
uint8 LEFT_WRIST=15
uint8 RIGHT_WRIST=16
uint8 LEFT_INDEX=19
uint8 RIGHT_INDEX=20
uint8 LEFT_HIP=23
uint8 RIGHT_HIP=24
uint8 COUNT=33

float32 score         # the model's probability that a person is in its crop
float32[] x           # column of each landmark, pixels
float32[] y           # row, pixels
float32[] visibility  # 0..1: in view and not hidden
