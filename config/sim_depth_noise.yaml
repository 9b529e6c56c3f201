# Depth-noise model of a stereo RGB-D sensor for the simulator (pointing_gesture.sim.sensor).
# Every number says where it comes from; "assumed" marks our own choices.

# Axial (depth) noise, Gaussian, sigma = axial_coefficient * z^2 (metres).
# Stereo depth error grows with the square of distance: RMS = z^2 * subpixel / (f * B)
# (Grunnet-Jepsen, Sweetser, Woodfill, "Best-Known-Methods for Tuning Intel RealSense
# D400 Depth Cameras for Best Performance", Intel white paper, 2019, eq. 1). For a D435
# at 640x480 (f ~ 385 px for the 848-wide depth stream scaled; B = 50 mm) and subpixel
# 0.08: 0.08 / (385 * 0.05) = 0.0042 /m. Kinect-class structured light gives the same
# form with 1.4e-3 /m (Khoshelham & Oude Elberink, Sensors 12(2), 2012).
axial_coefficient: 0.0042

# Missing pixels: a base rate everywhere, rising linearly from rated_range to
# max_range, where nothing is returned. The ZR300 is rated to 2.8 m indoors (Intel
# RealSense ZR300 product datasheet, 2017); the linear rise and max_range are assumed,
# chosen so that far people still give some depth, as the paper got vectors to 5 m.
missing_base: 0.02
rated_range: 2.8
max_range: 8.0
missing_at_max: 0.9        # assumed: fraction missing just before max_range

# Flying pixels: at a depth edge (3x3 neighbourhood spanning more than edge_jump) a
# pixel takes, with probability flying_probability, a depth between the two sides
# (Sabov & Krueger, "Identification and correction of flying pixels in range camera
# data", SCCG 2008). Probability assumed.
edge_jump: 0.1
flying_probability: 0.3

# Depth is stored as 16UC1 millimetres, as the RealSense driver publishes it.
quantisation: 0.001

# Spatially correlated noise and a depth-scale error: off here (the default sensor);
# config/sim_depth_noise_realistic.yaml, the accuracy evaluation's, turns them on.
correlated_fraction: 0.0
correlation_px: 16.0
scale_error: 0.0
