"""A simulated RGB-D camera with ground truth: a person of primitive shapes in a room,
rendered by ray casting, with a stereo depth-noise model and detector-like boxes.
Our stand-in for the paper's VICON ground truth."""
