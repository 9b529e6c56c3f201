import math

import numpy as np
import pytest

from pointing_gesture.boxes import FACE, HAND, Box, Detection
from pointing_gesture.geometry import RigidTransform, level_camera_to_ground
from pointing_gesture.gesture import GestureEstimator, PointingOptions, select_pointing
from pointing_gesture.keypoints import DepthImage, KeypointOptions
from pointing_gesture.sim.synthetic import (Disc, disc_detections, in_camera, pointing_pose,
                                        render_depth_m, to_millimetres)

CAMERA_HEIGHT = 1.0


def frame(camera, people, to_ground, noise=0.0):
    """people: list of (face_ground, [hand_ground, ...], face_track_id)."""
    discs = []
    for face, hands, track in people:
        discs.append(Disc(in_camera(to_ground, face), 0.09, FACE, track))
        discs += [Disc(in_camera(to_ground, h), 0.05, HAND, track * 10 + i + 1)
                  for i, h in enumerate(hands)]
    depth = render_depth_m(camera, discs, background=7.0, noise_std=noise)
    return DepthImage.from_array(to_millimetres(depth), "16UC1"), disc_detections(camera, discs)


@pytest.mark.parametrize("method", ["cobb", "dbscan"])
def test_target_of_a_pointing_person(camera, method):
    to_ground = level_camera_to_ground(CAMERA_HEIGHT)
    target = np.array([1.6, -0.7, 0.0])
    face, hand = pointing_pose([2.5, 0.2, 1.55], target)
    depth, dets = frame(camera, [(face, [hand], 1)], to_ground)
    options = PointingOptions(keypoints=KeypointOptions(outlier_rejection=method))
    estimator = GestureEstimator(options)
    result = estimator.estimate(depth, camera, dets, to_ground)
    assert len(result.gestures) == 1
    g = result.gestures[0]
    assert g.target_valid and g.is_pointing
    assert np.linalg.norm(g.target - target) < 0.03
    assert np.isclose(np.linalg.norm(g.direction), 1.0)
    assert g.method == method + "/median"   # the default statistic
    assert (g.face.detection.track_id, g.hand.detection.track_id) == (1, 11)


def test_tilted_camera_through_a_transform(camera):
    # Camera 1.1 m up, pitched 8 deg down and yawed 10 deg left, as tf would give.
    pitch, yaw = math.radians(8), math.radians(10)
    mount = level_camera_to_ground(1.1, pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    yaw_rot = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    to_ground = RigidTransform(yaw_rot @ mount.rotation, np.array([0.2, 0.0, 1.1]))
    target = np.array([2.0, 0.8, 0.0])
    face, hand = pointing_pose([3.5, 0.6, 1.6], target)
    depth, dets = frame(camera, [(face, [hand], 0)], to_ground)
    g = GestureEstimator().estimate(depth, camera, dets, to_ground).gestures[0]
    assert np.linalg.norm(g.target - target) < 0.03
    # Assuming a level camera instead puts the target far off: tf matters.
    level = GestureEstimator().estimate(depth, camera, dets, level_camera_to_ground(1.1))
    assert np.linalg.norm(level.gestures[0].target - target) > 0.2


def test_two_people_each_get_their_own_hand(camera):
    to_ground = level_camera_to_ground(CAMERA_HEIGHT)
    a_face, a_hand = pointing_pose([2.5, 0.8, 1.6], [1.5, 1.5, 0.0])
    b_face, b_hand = pointing_pose([3.5, -0.6, 1.5], [2.0, -1.6, 0.0])
    b_rest = b_face + np.array([0.0, -0.2, -0.75])
    depth, dets = frame(camera, [(a_face, [a_hand], 1), (b_face, [b_hand, b_rest], 2)], to_ground)
    result = GestureEstimator().estimate(depth, camera, dets, to_ground)
    by_face = {g.face.detection.track_id: g for g in result.gestures}
    assert set(by_face) == {1, 2}
    assert by_face[1].hand.detection.track_id == 11
    assert by_face[2].hand.detection.track_id == 21  # the raised hand, not the resting one
    assert np.linalg.norm(by_face[2].target - [2.0, -1.6, 0.0]) < 0.05


def test_hand_far_from_every_face_belongs_to_nobody(camera):
    to_ground = level_camera_to_ground(CAMERA_HEIGHT)
    face = np.array([2.5, 0.0, 1.6])
    stray_hand = np.array([2.5, -2.0, 1.2])  # someone else's, 2 m away
    depth, dets = frame(camera, [(face, [stray_hand], 1)], to_ground)
    assert GestureEstimator().estimate(depth, camera, dets, to_ground).gestures == []


@pytest.mark.parametrize("offset,pointing", [
    ((0.35, -0.25, -0.35), True),    # arm out toward the floor ahead-right
    ((0.10, 0.55, -0.05), True),     # arm out sideways at shoulder height
    ((0.05, -0.22, -0.70), False),   # hanging at the side
    ((0.30, -0.10, -0.55), False),   # resting on the knee (seated)
    ((0.25, -0.05, -0.25), False),   # held at the chest
])
def test_is_pointing_from_arm_geometry(camera, offset, pointing):
    to_ground = level_camera_to_ground(CAMERA_HEIGHT)
    face = np.array([2.5, 0.0, 1.5])
    # x of the ground frame points away from the camera: "ahead of the person" is -x.
    hand = face + np.array([-offset[0], offset[1], offset[2]])
    depth, dets = frame(camera, [(face, [hand], 1)], to_ground)
    g = GestureEstimator().estimate(depth, camera, dets, to_ground).gestures[0]
    assert g.is_pointing is pointing


def test_selectors_and_a_pluggable_one(camera):
    to_ground = level_camera_to_ground(CAMERA_HEIGHT)
    face = np.array([2.5, 0.0, 1.5])
    high = face + np.array([-0.3, 0.4, -0.2])
    low_far = face + np.array([-0.5, -0.5, -0.45])
    depth, dets = frame(camera, [(face, [high, low_far], 1)], to_ground)
    assert GestureEstimator(hand_selector="topmost").estimate(
        depth, camera, dets, to_ground).gestures[0].hand.detection.track_id == 11
    far = GestureEstimator(hand_selector="farthest").estimate(depth, camera, dets, to_ground)
    assert far.gestures[0].hand.detection.track_id == 12
    calls = []

    def last_hand(face_c, hands, up):
        calls.append(len(hands))
        return len(hands) - 1

    custom = GestureEstimator(hand_selector=last_hand).estimate(depth, camera, dets, to_ground)
    assert calls == [2] and custom.gestures[0].hand.detection.track_id == 12
    assert GestureEstimator().select_hand is select_pointing


def test_bad_detections_are_reported_not_raised(camera):
    to_ground = level_camera_to_ground(CAMERA_HEIGHT)
    face, hand = pointing_pose([2.5, 0.0, 1.55], [1.5, -0.5, 0.0])
    depth, dets = frame(camera, [(face, [hand], 1)], to_ground)
    bad = [Detection(7, Box(320.0, 240.0, 30.0, 30.0)),                  # unknown label
           Detection(HAND, Box(-500.0, 50.0, 30.0, 30.0)),              # off the image
           Detection(HAND, Box(320.0, 240.0, float("nan"), 30.0))]      # NaN
    result = GestureEstimator().estimate(depth, camera, dets + bad, to_ground)
    assert len(result.gestures) == 1
    assert len(result.problems) == 3
    assert any("unknown label" in p for p in result.problems)


def test_hands_without_a_face_give_no_gesture(camera):
    to_ground = level_camera_to_ground(CAMERA_HEIGHT)
    depth, dets = frame(camera, [(np.array([2.5, 0.0, 1.5]), [np.array([2.2, 0.3, 1.3])], 1)],
                        to_ground)
    hands_only = [d for d in dets if d.label == HAND]
    result = GestureEstimator().estimate(depth, camera, hands_only, to_ground)
    assert result.gestures == [] and "no face" in result.problems[-1]


def test_noise_free_and_noisy_target_error(camera):
    to_ground = level_camera_to_ground(CAMERA_HEIGHT)
    target = np.array([1.5, 0.5, 0.0])
    face, hand = pointing_pose([3.0, 0.0, 1.6], target)
    errors = []
    for noise in (0.0, 0.03):
        depth, dets = frame(camera, [(face, [hand], 1)], to_ground, noise=noise)
        g = GestureEstimator().estimate(depth, camera, dets, to_ground).gestures[0]
        errors.append(np.linalg.norm(g.target - target))
    assert errors[0] < 0.03
    assert errors[1] > errors[0]


def test_a_fist_taken_for_a_face_is_no_person(camera):
    to_ground = level_camera_to_ground(CAMERA_HEIGHT)
    face, hand = pointing_pose([2.5, 0.2, 1.55], [1.4, 1.2, 0.0])
    depth, dets = frame(camera, [(face, [hand], 1)], to_ground)
    fist = next(d for d in dets if d.label == HAND)
    # The face detector also boxes the fist, a little smaller than the hand box.
    fake = Detection(FACE, Box(fist.box.cx, fist.box.cy, fist.box.width * 0.7,
                               fist.box.height * 0.7), 0.6, 7)
    result = GestureEstimator().estimate(depth, camera, dets + [fake], to_ground)
    assert len(result.gestures) == 1
    assert result.gestures[0].face.detection.track_id == 1
    assert result.gestures[0].is_pointing
    assert any("fist" in p for p in result.problems)


def test_a_second_person_of_the_same_size_is_kept(camera):
    to_ground = level_camera_to_ground(CAMERA_HEIGHT)
    a_face, a_hand = pointing_pose([2.5, 0.3, 1.6], [1.5, 1.2, 0.0])
    b_face = np.array([2.5, -0.5, 1.6])
    b_hand = b_face + np.array([-0.1, 0.0, 0.05])  # a raised hand right at the face
    depth, dets = frame(camera, [(a_face, [a_hand], 1), (b_face, [b_hand], 2)], to_ground)
    result = GestureEstimator().estimate(depth, camera, dets, to_ground)
    assert {g.face.detection.track_id for g in result.gestures} == {1, 2}


def test_a_pointing_arm_wins_over_a_higher_resting_one(camera):
    """The resting hand sits higher in the image (topmost), but only the other arm
    points: the default picks the pointing one, the paper's rule the resting one."""
    to_ground = level_camera_to_ground(CAMERA_HEIGHT)
    face = np.array([2.5, 0.0, 1.5])
    resting = face + np.array([-0.05, 0.1, -0.3])     # at the chest: near, 70 deg down
    pointing = face + np.array([-0.3, -0.5, -0.45])   # out to the side, 38 deg down
    depth, dets = frame(camera, [(face, [resting, pointing], 1)], to_ground)
    g = GestureEstimator().estimate(depth, camera, dets, to_ground).gestures[0]
    assert g.hand.detection.track_id == 12 and g.is_pointing
    paper = GestureEstimator(PointingOptions(hand_selection="topmost"))
    g = paper.estimate(depth, camera, dets, to_ground).gestures[0]
    assert g.hand.detection.track_id == 11 and not g.is_pointing


def test_both_arms_out_to_opposite_sides_is_no_pointing(camera):
    to_ground = level_camera_to_ground(CAMERA_HEIGHT)
    face = np.array([2.5, 0.0, 1.5])
    left = face + np.array([-0.1, 0.6, -0.2])
    right = face + np.array([-0.1, -0.6, -0.2])
    depth, dets = frame(camera, [(face, [left, right], 1)], to_ground)
    result = GestureEstimator().estimate(depth, camera, dets, to_ground)
    assert len(result.gestures) == 1 and not result.gestures[0].is_pointing
    assert any("both arms out" in p for p in result.problems)
    # One of them alone points.
    depth, dets = frame(camera, [(face, [left], 1)], to_ground)
    assert GestureEstimator().estimate(depth, camera, dets, to_ground).gestures[0].is_pointing


def test_a_hand_with_the_body_right_behind_it_does_not_point(camera):
    """The same arm pose, once held out against the room and once resting on
    something 5 cm behind the hand (a knee, the chest): only the first points."""
    to_ground = level_camera_to_ground(CAMERA_HEIGHT)
    face, hand = pointing_pose([2.5, 0.0, 1.55], [1.5, -0.5, 0.0])
    depth, dets = frame(camera, [(face, [hand], 1)], to_ground)
    assert GestureEstimator().estimate(depth, camera, dets, to_ground).gestures[0].is_pointing
    hand_cam = in_camera(to_ground, hand)
    body = Disc((hand_cam[0], hand_cam[1], hand_cam[2] + 0.05), 0.3, HAND)
    discs = [Disc(in_camera(to_ground, face), 0.09, FACE, 1),
             Disc(tuple(hand_cam), 0.05, HAND, 11)]
    rendered = render_depth_m(camera, discs + [body], background=7.0)
    resting = DepthImage.from_array(to_millimetres(rendered), "16UC1")
    result = GestureEstimator().estimate(resting, camera, disc_detections(camera, discs),
                                         to_ground)
    g = result.gestures[0]
    assert g.hand.background_behind < 0.3 and not g.is_pointing
    off = GestureEstimator(PointingOptions(min_background_behind=0.0))
    assert off.estimate(resting, camera, disc_detections(camera, discs),
                        to_ground).gestures[0].is_pointing


def test_stamped_frames_of_a_tracked_person_are_smoothed_and_the_raw_kept(camera):
    """With stamps, depth noise on the hand averages out over the track's frames."""
    to_ground = level_camera_to_ground(CAMERA_HEIGHT)
    target = np.array([1.6, -0.7, 0.0])
    face, hand = pointing_pose([2.5, 0.2, 1.55], target)
    estimator = GestureEstimator()
    smoothed_errors, raw_errors = [], []
    for i in range(12):
        depth, dets = frame(camera, [(face, [hand], 1)], to_ground, noise=0.01)
        # Shift the whole hand's depth by a frame-to-frame offset: noise that pixel
        # averaging cannot remove, only averaging over frames.
        data = depth.data.astype(np.int32)
        box = [d.box for d in dets if d.label == HAND][0]
        u0, u1, v0, v1 = box.pixel_bounds(depth.width, depth.height)
        offset = int(80 * (-1) ** i)    # +-8 cm
        data[v0:v1, u0:u1] = np.where(data[v0:v1, u0:u1] > 0,
                                      data[v0:v1, u0:u1] + offset, 0)
        result = estimator.estimate(DepthImage(data.astype(np.uint16), 0.001), camera, dets,
                                    to_ground, stamp=i / 30.0)
        g, raw = result.gestures[0], result.raw_gestures[0]
        if i >= 2:
            assert g.method == "cobb/median+smoothed" and raw.method == "cobb/median"
            smoothed_errors.append(np.linalg.norm(g.target - target))
            raw_errors.append(np.linalg.norm(raw.target - target))
    assert np.mean(smoothed_errors) < 0.5 * np.mean(raw_errors)


def body_landmarks(camera, to_ground, face, shoulders):
    """BlazePose-like landmarks: the nose on the face, both shoulders, all visible."""
    from pointing_gesture.detection.landmarks import LANDMARK, BodyLandmarks

    points = np.zeros((33, 2))
    for name, p in (("nose", face), ("left_shoulder", shoulders[0]),
                    ("right_shoulder", shoulders[1])):
        points[LANDMARK[name]] = camera.project(np.array(in_camera(to_ground, p)))
    return BodyLandmarks(points, np.zeros(33), np.ones(33), np.ones(33), 1.0)


def test_with_shoulders_the_torso_decides(camera):
    """A seated person's hand held toward the camera and to the side, 0.42 m from the
    face (short of min_extension) but 0.32 m out from the shoulders: the face rule says
    no, the torso rule yes. A hand 0.16 m out from the shoulders points under neither."""
    to_ground = level_camera_to_ground(CAMERA_HEIGHT)
    face = np.array([2.5, 0.0, 1.3])
    shoulders = [face + [0.0, 0.18, -0.22], face + [0.0, -0.18, -0.22]]
    centre = (shoulders[0] + shoulders[1]) / 2
    torso_discs = [Disc(in_camera(to_ground, s), 0.06, HAND) for s in shoulders]
    bodies = [body_landmarks(camera, to_ground, face, shoulders)]
    for hand, pointing in ((centre + [-0.2, 0.25, -0.05], True),
                           (centre + [-0.15, 0.05, -0.25], False)):
        discs = [Disc(in_camera(to_ground, face), 0.09, FACE, 1),
                 Disc(in_camera(to_ground, hand), 0.05, HAND, 11)]
        depth = DepthImage.from_array(to_millimetres(render_depth_m(
            camera, discs + torso_discs, background=7.0)), "16UC1")
        dets = disc_detections(camera, discs)
        face_rule = GestureEstimator().estimate(depth, camera, dets, to_ground).gestures[0]
        assert not face_rule.is_pointing and face_rule.torso is None
        g = GestureEstimator().estimate(depth, camera, dets, to_ground,
                                        bodies=bodies).gestures[0]
        assert g.torso is not None
        assert g.torso.centre == pytest.approx(np.array(in_camera(to_ground, centre)), abs=0.03)
        assert g.is_pointing == pointing
    # Landmarks of someone else (the nose far from this face) are not used.
    elsewhere = [body_landmarks(camera, to_ground, face + [0.0, 1.0, 0.0], shoulders)]
    g = GestureEstimator().estimate(depth, camera, dets, to_ground,
                                    bodies=elsewhere).gestures[0]
    assert g.torso is None
