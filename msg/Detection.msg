# One box from a hand/face detector, in pixels of the RGB image named by the
# enclosing DetectionArray's header.
uint8 HAND=0
uint8 FACE=1

uint8 label        # HAND or FACE
float32 score      # detector confidence, 0..1
float32 x          # box centre, pixels (column)
float32 y          # box centre, pixels (row)
float32 width      # box size, pixels
float32 height
uint32 track_id    # stable id from the tracker; 0 = untracked
