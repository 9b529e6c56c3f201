"""pointing_gesture.smoothing: per-track keypoint averaging that restarts on a move."""
import numpy as np

from pointing_gesture.smoothing import KeypointSmoother

FACE = np.array([0.0, -0.3, 3.0])
HAND = np.array([0.5, 0.0, 2.8])


def test_noise_is_averaged_over_the_window():
    rng = np.random.default_rng(0)
    s = KeypointSmoother(window=0.6, jump=0.15)
    errors = []
    for i in range(30):
        noise = np.array([0.0, 0.0, rng.normal(0, 0.1)])   # depth noise only
        f, h, n = s.smooth((1, 11), i / 30.0, FACE + noise, HAND - noise)
        errors.append(abs(h[2] - HAND[2]))
    assert n == 18   # 0.6 s at 30 Hz, this frame included
    assert np.mean(errors[-10:]) < 0.5 * 0.08   # ~0.1 / sqrt(18) against 0.08 raw


def test_a_move_across_the_image_a_gap_or_time_back_start_again():
    s = KeypointSmoother(window=0.6, jump=0.15)
    for i in range(5):
        s.smooth((1, 11), i / 30.0, FACE, HAND)
    _, h, n = s.smooth((1, 11), 5 / 30.0, FACE, HAND + [0.2, 0.0, 0.0])   # the arm moved
    assert n == 1 and np.allclose(h, HAND + [0.2, 0.0, 0.0])
    assert s.smooth((1, 11), 6 / 30.0, FACE, HAND)[2] == 1                 # and back
    assert s.smooth((1, 11), 7 / 30.0, FACE, HAND)[2] == 2
    assert s.smooth((1, 11), 2.0, FACE, HAND)[2] == 1                      # a gap
    assert s.smooth((1, 11), 1.0, FACE, HAND)[2] == 1                      # time back
    # Depth noise of 0.3 m (far away) is no move; 0.7 m in depth is.
    assert s.smooth((1, 11), 1.03, FACE, HAND + [0, 0, 0.3])[2] == 2
    assert s.smooth((1, 11), 1.06, FACE, HAND + [0, 0, 0.9])[2] == 1


def test_tracks_are_apart_and_forgotten():
    s = KeypointSmoother(window=0.6, jump=0.15)
    s.smooth((1, 11), 0.0, FACE, HAND)
    s.smooth((2, 21), 0.0, FACE + 1.0, HAND + 1.0)
    f, _, n = s.smooth((1, 11), 0.03, FACE, HAND)
    assert n == 2 and np.allclose(f, FACE)
    s.forget_before(0.02)
    assert set(s.tracks) == {(1, 11)}
