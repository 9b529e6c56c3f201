"""BlazePose and the hand landmark model: the crop geometry and the decoding (no
models), then the shipped models on real D435 frames against the hand-drawn boxes."""
import json
import math
import os
from dataclasses import replace

import numpy as np
import pytest

from conftest import REPO, TESTDATA

cv2 = pytest.importorskip("cv2")
from pointing_gesture.boxes import FACE, HAND, Box, Detection  # noqa: E402
from pointing_gesture.detection.base import Detector, Region  # noqa: E402
from pointing_gesture.detection.body import (  # noqa: E402
    BodyOptions, HandCheck, arm_points, faces_of, hand_box, hands_of, hands_under,
    merge_crops, on_crop, person_regions, upright, with_body_faces, with_body_hands)
from pointing_gesture.detection.landmarks import (  # noqa: E402
    AUX_CENTRE, AUX_SCALE, LANDMARK, POSE_DETECTOR, BodyLandmarks, PoseLandmarker,
    RotatedSquare, decode_poses)
from pointing_gesture.detection.mediapipe import ssd_anchor_centres  # noqa: E402
from pointing_gesture.tracking import TrackerOptions  # noqa: E402

MODELS = os.path.join(REPO, ".models")
BOXES = os.path.join(REPO, "test", "fixtures", "d435_boxes.yaml")
# Both ways the person squares come on (by width, and by aspect: 1280x720 and 640x360).
NO_PERSON_TILES = {"person_tiles_from": 0, "person_tiles_aspect": 0.0}


def body_on(crop):
    """A body read on `crop`, every landmark visible (its next crop: where it was)."""
    ones = np.ones(33)
    return BodyLandmarks(np.zeros((33, 2)), np.zeros(33), ones, ones, 1.0, crop=crop)


class BodyEverywhere:
    """The landmark model's stand-in: a body on every crop it is given."""

    def landmarks(self, image, crop):
        return body_on(crop)


class Boxes(Detector):
    """The face and palm models' stand-in for the pipeline tests: the same `boxes` of
    one label every frame, and a second look at a hand (`is_hand`) that says `hand`
    and counts how often it was asked."""

    def __init__(self, boxes=(), label=HAND, hand=True):
        self.boxes, self.label, self.hand, self.asked = list(boxes), label, hand, 0

    def detect(self, image, hints=(), hands_known=False):
        return [Detection(self.label, b, 0.9) for b in self.boxes]

    def is_hand(self, detection):
        self.asked += 1
        return self.hand


class FirstPeople:
    """The person detector's stand-in: it finds the first `findable` of `people`
    wherever it looks, and counts its runs."""

    def __init__(self, people, findable=2):
        self.people, self.findable, self.runs = people, findable, 0

    def detect(self, image, region=None):
        self.runs += 1
        return [(0.9, None, crop) for crop in self.people[:self.findable]]

    def crop_of(self, crop):
        return crop


def tracker_without_models(options, detector, landmarker):
    """A BodyTracker on stand-ins for the person detector and the landmark model, no
    hand check."""
    from pointing_gesture.detection.body import BodyTracker

    tracker = BodyTracker.__new__(BodyTracker)   # no models
    tracker.options = options
    tracker.detector, tracker.landmarker = detector, landmarker
    tracker.hand_check = None
    tracker.reset()
    return tracker


def test_rotated_square_maps_crop_corners_and_turns_with_its_up():
    upright = RotatedSquare(100.0, 50.0, 40.0)
    corners = upright.to_image(np.array([[0.0, 0.0], [256.0, 0.0], [0.0, 256.0]]), 256)
    assert corners == pytest.approx(np.array([[80.0, 30.0], [120.0, 30.0], [80.0, 70.0]]))
    # Up pointing to image right: the crop's top edge lies on the right.
    turned = RotatedSquare(100.0, 50.0, 40.0, 1.0, 0.0)
    top_centre = turned.to_image(np.array([[128.0, 0.0]]), 256)[0]
    assert top_centre == pytest.approx([120.0, 50.0])


def test_rotated_square_samples_what_it_maps():
    image = np.zeros((120, 160, 3), np.uint8)
    image[20:30, 110:120] = 255          # a bright patch right of the centre
    crop = RotatedSquare(100.0, 25.0, 40.0, 1.0, 0.0)  # its top toward image right
    patch = crop.sample(image, 64)
    ys, xs = np.nonzero(patch[:, :, 0] > 128)
    # The patch lies toward the crop's top, centred left to right.
    back = crop.to_image(np.array([[xs.mean() + 0.5, ys.mean() + 0.5]]), 64)[0]
    assert back == pytest.approx([114.5, 24.5], abs=1.0)
    assert ys.mean() < 32


def test_aligned_square_from_two_points():
    crop = RotatedSquare.aligned((50.0, 100.0), (50.0, 60.0), 2.0, 1.25)
    assert (crop.cx, crop.cy, crop.side) == pytest.approx((50.0, 100.0, 100.0))
    assert (crop.up_x, crop.up_y) == pytest.approx((0.0, -1.0))
    lying = RotatedSquare.aligned((50.0, 100.0), (90.0, 100.0), 2.0, 1.0)
    assert (lying.up_x, lying.up_y) == pytest.approx((1.0, 0.0))


def test_pose_anchors_and_decoding():
    anchors = ssd_anchor_centres(POSE_DETECTOR)
    assert len(anchors) == 2254     # the model's output rows
    raw = np.zeros((len(anchors), 12), np.float32)
    logits = np.full(len(anchors), -10.0, np.float32)
    k = 100
    logits[k] = 4.0
    raw[k, :4] = [22.4, -11.2, 112.0, 112.0]      # box: +0.1, -0.05 of the input; half size
    raw[k, 4:6] = [0.0, 44.8]                     # hips' centre 0.2 below the anchor
    raw[k, 6:8] = [0.0, -44.8]                    # the size point 0.2 above it
    region = Region.whole(400, 300)               # 400 px letterbox square
    people = decode_poses(raw, logits, anchors, region, 0.5, 0.3)
    assert len(people) == 1
    score, box, keypoints = people[0]
    assert score == pytest.approx(1 / (1 + math.exp(-4.0)))
    left, top = region.cx - 200.0, region.cy - 200.0
    ax, ay = anchors[k] * 400.0 + (left, top)
    assert box == pytest.approx([ax + 40.0, ay - 20.0, 200.0, 200.0], abs=1e-3)
    assert keypoints[0] == pytest.approx([ax, ay + 80.0], abs=1e-3)
    assert keypoints[1] == pytest.approx([ax, ay - 80.0], abs=1e-3)
    assert decode_poses(raw, np.full_like(logits, -10.0), anchors, region, 0.5, 0.3) == []


def test_landmark_decoding_maps_through_the_crop():
    crop = RotatedSquare(300.0, 200.0, 128.0)
    values = np.zeros((39, 5), np.float32)
    values[:, 0], values[:, 1] = 128.0, 128.0      # every point at the crop centre
    values[LANDMARK["left_wrist"], :2] = [256.0, 0.0]  # the crop's top right corner
    values[:, 3] = 10.0                             # visible
    values[AUX_CENTRE, :2] = [128.0, 128.0]
    values[AUX_SCALE, :2] = [128.0, 64.0]
    landmarker = PoseLandmarker.__new__(PoseLandmarker)
    landmarker.size = 256
    body = landmarker.decode(values.reshape(-1), 0.9, crop)
    assert body.points.shape == (33, 2)
    assert body.point("left_wrist") == pytest.approx([364.0, 136.0])
    assert body.point("nose") == pytest.approx([300.0, 200.0])
    assert body.visible("nose")
    # Next crop: centred on the hips, side 2 x 1.25 x |centre - size point| (32 px).
    assert (body.crop.cx, body.crop.cy, body.crop.side) == pytest.approx((300.0, 200.0, 80.0))


BODY_CROP = RotatedSquare(100.0, 100.0, 400.0)


def body_at(points, visibility=1.0, crop=BODY_CROP):
    all_points = np.zeros((33, 2))
    for name, p in points.items():
        all_points[LANDMARK[name]] = p
    return BodyLandmarks(all_points, np.zeros(33), np.full(33, visibility), np.ones(33), 1.0,
                         crop)


def test_a_landmark_hand_is_centred_hand_centre_of_the_way_from_wrist_to_knuckles():
    body = body_at({"left_wrist": (100, 100), "left_index": (120, 90), "left_pinky": (120, 110)},
                   visibility=0.9)
    box = hand_box(body, "left", BodyOptions()).box       # default 0.8: (116, 100)
    assert (box.cx, box.cy) == pytest.approx((116.0, 100.0))
    mean = hand_box(body, "left", BodyOptions(hand_centre=2.0 / 3.0)).box
    assert (mean.cx, mean.cy) == pytest.approx((340.0 / 3.0, 100.0))   # the three's mean
    at_wrist = hand_box(body, "left", BodyOptions(hand_centre=0.0))
    assert (at_wrist.box.cx, at_wrist.box.cy) == (100.0, 100.0)
    assert at_wrist.box.width == pytest.approx(0.076 * 400)
    assert at_wrist.score == pytest.approx(0.6 * 0.9)
    with pytest.raises(ValueError):
        BodyOptions(hand_centre=-0.1)


def test_body_hands_fill_in_and_false_palm_boxes_go():
    body = body_at({"right_wrist": (50, 100), "right_index": (56, 100),
                    "right_pinky": (56, 106), "left_wrist": (150, 100),
                    "left_index": (156, 100), "left_pinky": (156, 106)})
    options = BodyOptions()
    hands = hands_of([body], options)
    assert len(hands) == 2 and all(h.label == HAND for h in hands)
    assert hands[0].box.width == pytest.approx(0.076 * 400)
    palm_on_right = Detection(HAND, Box(53, 102, 30, 30), 0.9)
    palm_on_knee = Detection(HAND, Box(100, 220, 30, 30), 0.9)   # on the body, no hand near
    face = Detection(FACE, Box(100, 0, 40, 40), 0.9)
    out = with_body_hands([palm_on_right, palm_on_knee, face], [body], options)
    assert palm_on_right in out and face in out and palm_on_knee not in out
    hands_out = [d for d in out if d.label == HAND]
    assert len(hands_out) == 2    # the palm box, and the landmark hand at the left wrist
    assert any(abs(d.box.cx - 154) < 1 for d in hands_out)
    # A wrist that is not visible gives no hand, but still keeps a palm box near it.
    hidden = body_at({"right_wrist": (50, 100), "right_index": (56, 100)}, visibility=0.1)
    assert hands_of([hidden], options) == []
    assert with_body_hands([palm_on_right], [hidden], options) == [palm_on_right]


# A person standing before the camera: shoulders 40 px apart, hips below them.
TORSO = {"left_shoulder": (140, 100), "right_shoulder": (100, 100), "left_hip": (135, 200),
         "right_hip": (105, 200), "left_elbow": (140, 150), "left_wrist": (140, 200),
         "left_index": (140, 210), "left_pinky": (144, 210)}


def test_an_arm_points_when_stretched_out_and_straight_or_toward_the_camera():
    options = BodyOptions()
    hanging = body_at(dict(TORSO, right_elbow=(100, 150), right_wrist=(100, 200)))
    sideways = body_at(dict(TORSO, right_elbow=(60, 110), right_wrist=(20, 120)))
    bent = body_at(dict(TORSO, right_elbow=(60, 100), right_wrist=(60, 60)))
    assert not arm_points(hanging, "right", options)
    assert arm_points(sideways, "right", options)      # 76 deg out, straight
    assert not arm_points(bent, "right", options)      # out, but 0.71 straight
    # Seen end on: the wrist in front of the shoulder by 6 shoulder widths.
    end_on = body_at(dict(TORSO, right_elbow=(98, 110), right_wrist=(96, 118)))
    assert not arm_points(end_on, "right", options)
    end_on.depth[LANDMARK["right_wrist"]] = -240.0
    assert end_on.toward_camera("right_wrist", "right_shoulder") == pytest.approx(6.0)
    assert arm_points(end_on, "right", options)
    assert not arm_points(end_on, "right", BodyOptions(arm_toward_camera=7.0))


class Presence:
    """A hand landmark model that sees what it is told, at each crop it is asked."""

    def __init__(self, presence):
        self.presence, self.crops = presence, []

    def landmarks(self, image, crop):
        self.crops.append(crop)
        return type("Hand", (), {"presence": self.presence})()


def hand_check(presence, options=None):
    check = HandCheck.__new__(HandCheck)     # no model file needed
    check.options, check.model = options or BodyOptions(), Presence(presence)
    return check


def test_the_hand_check_sees_a_hand_the_model_sees_or_whose_arm_points():
    image = np.zeros((480, 640, 3), np.uint8)
    hanging = body_at(dict(TORSO, right_elbow=(100, 150), right_wrist=(100, 200),
                           right_index=(100, 210), right_pinky=(96, 210)))
    pointing = body_at(dict(TORSO, right_elbow=(60, 110), right_wrist=(20, 120),
                            right_index=(12, 121), right_pinky=(12, 126)))
    assert hand_check(0.9).sees(image, hanging, "right")
    assert hand_check(0.25).sees(image, hanging, "right")     # hand_presence 0.25
    assert not hand_check(0.1).sees(image, hanging, "right")
    assert hand_check(0.1).sees(image, pointing, "right")     # its arm points
    seen = hand_check(0.9)
    seen.sees(image, hanging, "right")
    options = BodyOptions()
    assert seen.model.crops == [hanging.hand_crop("right", options.hand_crop_side,
                                                  options.hand_crop_centre)]
    # What the body stage's look found is used, without a look of its own.
    hanging.hand_presence["right"] = 0.9
    looked = hand_check(0.0)
    assert looked.sees(image, hanging, "right") and looked.model.crops == []


def test_a_box_is_over_the_landmark_hands_whose_centres_it_shares():
    body = body_at(dict(TORSO, right_wrist=(50, 100), right_index=(56, 100),
                        right_pinky=(56, 106)))
    body.visibility[LANDMARK["left_wrist"]] = 0.0
    options = BodyOptions()
    assert hands_under(Box(53, 102, 30, 30), [body], options) == [(body, "right")]
    assert hands_under(Box(53, 102, 4, 4), [body], options) == [(body, "right")]  # inside
    assert hands_under(Box(150, 102, 30, 30), [body], options) == []   # the hidden wrist
    assert hands_under(Box(53, 102, 30, 30), [], options) == []
    both = body_at(dict(TORSO, right_wrist=(50, 100), right_index=(50, 100),
                        right_pinky=(50, 100), left_wrist=(58, 104), left_index=(58, 104),
                        left_pinky=(58, 104)))
    assert [arm for _, arm in hands_under(Box(54, 102, 30, 30), [both], options)] == [
        "left", "right"]                    # both wrists on one spot


def test_the_hand_crop_is_sized_and_centred_in_palm_lengths_toward_the_fingers():
    body = body_at({"right_wrist": (100, 100), "right_index": (100, 80),
                    "right_pinky": (100, 80)})
    # Knuckles 20 px above the wrist (a palm length of 20 px), top toward them.
    crop = body.hand_crop("right", 5.4, 1.2)     # Holistic's crop for its re-crop model
    assert (crop.cx, crop.cy, crop.side) == pytest.approx((100.0, 76.0, 108.0))
    assert (crop.up_x, crop.up_y) == pytest.approx((0.0, -1.0))
    crop = body.hand_crop("right", 3.5, 0.7)
    assert (crop.cx, crop.cy, crop.side) == pytest.approx((100.0, 86.0, 70.0))
    sideways = body_at({"left_wrist": (100, 100), "left_index": (130, 100),
                        "left_pinky": (130, 106)})
    crop = sideways.hand_crop("left", 2.0, 1.0)
    palm = float(np.hypot(30.0, 2.0))             # to (2 index + pinky) / 3 = (130, 102)
    assert (crop.cx, crop.cy, crop.side) == pytest.approx(
        (100.0 + 30.0, 100.0 + 2.0, 2.0 * palm))
    assert (crop.up_x, crop.up_y) == pytest.approx((30.0 / palm, 2.0 / palm))
    with pytest.raises(ValueError):
        BodyOptions(hand_crop_side=0.0)
    with pytest.raises(ValueError):
        BodyOptions(hand_crop_centre=-0.5)


def test_wide_images_are_searched_for_people_in_squares_too():
    assert person_regions(640, 480, 1000) == [None]
    assert person_regions(1280, 720, 0) == [None]     # 0: off
    whole, left, right = person_regions(1280, 720, 1000)
    assert whole is None
    assert (left.cx, left.cy, left.side) == pytest.approx((359.5, 359.5, 720.0))
    assert (right.cx, right.cy, right.side) == pytest.approx((919.5, 359.5, 720.0))
    regions = person_regions(1920, 1080, 1000)
    assert len(regions) == 3 and regions[2].cx + regions[2].side / 2 == pytest.approx(1919.5)
    tall = person_regions(720, 1280, 1000)
    assert [r.cy for r in tall[1:]] == pytest.approx([359.5, 919.5])


def test_images_much_wider_than_tall_get_the_squares_at_any_size():
    """person_tiles_aspect: 640x360 (1280x720 halved) as 1280x720, 640x480 at 1.3 (the
    default) and not at 1.5."""
    whole, left, right = person_regions(640, 360, 1000, 1.5)
    assert whole is None and (left.side, right.side) == (360.0, 360.0)
    assert (left.cx, right.cx) == pytest.approx((179.5, 459.5))
    assert person_regions(640, 480, 1000, 1.5) == [None]          # 4:3 is 1.33
    whole, left_43, right_43 = person_regions(640, 480, 1000,
                                              BodyOptions().person_tiles_aspect)
    assert whole is None and (left_43.side, right_43.side) == (480.0, 480.0)
    assert (left_43.cx, right_43.cx, left_43.cy) == pytest.approx((239.5, 399.5, 239.5))
    assert person_regions(640, 360, 1000, 0.0) == [None]          # 0: by size only
    assert person_regions(640, 360, 0, 1.5)[1:] == [left, right]  # size off, aspect on
    assert len(person_regions(1280, 720, 1000, 1.5)) == 3         # by size as before
    with pytest.raises(ValueError):
        BodyOptions(person_tiles_aspect=-1.0)


def test_overlapping_squares_put_a_square_on_the_middle_of_a_wide_image():
    """person_tiles_overlap 0.5: neighbouring squares at most half a side apart, so a
    third square is centred between 1280x720's two (and 640x360's, and 1920x1080's);
    640x480's two already overlap by two thirds and stay two; 0 is as before."""
    assert person_regions(1280, 720, 1000, 1.3, 0.0) == person_regions(1280, 720, 1000, 1.3)
    whole, *squares = person_regions(1280, 720, 1000, 1.3, 0.5)
    assert whole is None
    assert [r.cx for r in squares] == pytest.approx([359.5, 639.5, 919.5])
    assert {(r.cy, r.side) for r in squares} == {(359.5, 720.0)}
    assert [r.cx for r in person_regions(640, 360, 1000, 1.3, 0.5)[1:]] == pytest.approx(
        [179.5, 319.5, 459.5])
    assert [r.cx for r in person_regions(640, 480, 1000, 1.3, 0.5)[1:]] == pytest.approx(
        [239.5, 399.5])
    assert len(person_regions(1920, 1080, 1000, 1.3, 0.5)) == 4
    tall = person_regions(720, 1280, 1000, 1.3, 0.5)
    assert [r.cy for r in tall[1:]] == pytest.approx([359.5, 639.5, 919.5])
    assert person_regions(640, 480, 1000, 0.0, 0.5) == [None]   # no squares at all
    for bad in (-0.1, 0.95):
        with pytest.raises(ValueError):
            BodyOptions(person_tiles_overlap=bad)


def test_the_person_tiles_are_searched_only_while_a_face_is_on_nobody():
    """With `person_tiles_always` false, a 1280x720 image's person tiles (three) are
    searched only where the whole-image search found nobody or left a face (born or
    not) on no crop, found or tracked; with it true, always."""
    from pointing_gesture.detection.body import BodyTracker

    whole_finds = []

    class Detector:
        def __init__(self):
            self.asked = []

        def detect(self, image, region=None):
            self.asked.append(region)
            return [(0.9, None, crop) for crop in whole_finds] if region is None else []

        def crop_of(self, crop):
            return crop

    def regions_asked(faces, always=False, tracked=()):
        tracker = BodyTracker.__new__(BodyTracker)   # no models: the search alone
        tracker.options = BodyOptions(person_tiles_always=always)
        tracker.detector = Detector()
        found = tracker.people_in(np.zeros((720, 1280, 3), np.uint8), faces=faces,
                                  known=list(tracked))
        return len(tracker.detector.asked), len(found)

    face = Box(640.0, 200.0, 40.0, 40.0)
    elsewhere = Box(1100.0, 200.0, 40.0, 40.0)
    person = RotatedSquare(640.0, 330.0, 400.0)
    whole_finds[:] = [person]
    o = BodyOptions()
    everywhere = len(person_regions(1280, 720, o.person_tiles_from, o.person_tiles_aspect,
                                    o.person_tiles_overlap))
    assert everywhere == 4        # the whole image and three squares (overlap 0.5)
    assert regions_asked([face]) == (1, 1)                # found whole: no tiles
    assert regions_asked([]) == (1, 1)
    assert regions_asked([face, elsewhere]) == (everywhere, 1)   # a face on nobody: tiles
    assert regions_asked([face], always=True) == (everywhere, 1)
    whole_finds[:] = []
    assert regions_asked([]) == (everywhere, 0)           # nobody found: tiles
    assert regions_asked([face]) == (everywhere, 0)
    assert regions_asked([face], tracked=[person]) == (1, 0)   # the face's body tracked


def test_people_past_body_people_are_read_in_turn_their_last_landmarks_standing_in():
    """With three people found and `body_people` 2, `body_people_kept` 3 keeps the
    third one's crop and reads two a run, the one left unread longest first; an unread
    person's landmarks of the run before stand for them while at most `body_max_age`
    old. With `body_people_kept` 2, the third is never read while two are."""

    people = [RotatedSquare(x, 240.0, 200.0) for x in (100.0, 320.0, 540.0)]

    class Detector:
        def detect(self, image, region=None):
            return [(0.9, None, crop) for crop in people]

        def crop_of(self, crop):
            return crop

    class Landmarker:
        def __init__(self):
            self.read = []

        def landmarks(self, image, crop):
            self.read.append(people.index(crop))
            return body_on(crop)

    def runs(stamps, kept):
        tracker = tracker_without_models(
            BodyOptions(**NO_PERSON_TILES, hand_check=False, upright=False,
                        body_people=2, body_people_kept=kept), Detector(), Landmarker())
        out = []
        for stamp in stamps:
            tracker.landmarker.read = []
            bodies = tracker.update(np.zeros((480, 640, 3), np.uint8), stamp)
            out.append((tracker.landmarker.read, sorted(people.index(b.crop) for b in bodies)))
        return out

    assert runs([0.0, 0.1, 0.2, 0.3], kept=3) == [
        ([0, 1], [0, 1]),            # the third found, not read yet: nothing stands in
        ([2, 0], [0, 1, 2]),         # 1 unread: its landmarks of 0.0 stand in
        ([1, 2], [0, 1, 2]),
        ([0, 1], [0, 1, 2])]
    # Runs 0.3 s apart: the unread one's landmarks are too old to stand in.
    assert runs([0.0, 0.3, 0.6], kept=3) == [([0, 1], [0, 1]), ([2, 0], [0, 2]),
                                             ([1, 2], [1, 2])]
    assert runs([0.0, 0.1, 0.2], kept=2) == [([0, 1], [0, 1])] * 3
    with pytest.raises(ValueError):
        BodyOptions(body_people=2, body_people_kept=1)


def test_a_still_image_nobody_was_found_in_is_not_searched_again():
    """With nobody read, the person detector runs again only when the image changed
    by more than `still_change` grey levels in some thumbnail cell, or after
    `redetect_period`; with `still_change` 0, at every run."""
    from pointing_gesture.detection.body import BodyTracker

    class Nobody:
        runs = 0

        def detect(self, image, region=None):
            Nobody.runs += 1
            return []

    def runs(images_at, **options):
        tracker = BodyTracker.__new__(BodyTracker)   # no models: the search alone
        tracker.options = BodyOptions(**NO_PERSON_TILES, hand_check=False, **options)
        tracker.detector, tracker.hand_check = Nobody(), None
        tracker.reset()
        Nobody.runs = 0
        for stamp, image in images_at:
            assert tracker.update(image, stamp) == []
        return Nobody.runs

    room = np.full((360, 640, 3), 90, np.uint8)
    noisy = room + np.random.default_rng(0).integers(0, 4, room.shape, dtype=np.uint8)
    someone = room.copy()
    someone[150:290, 300:340] = 200          # 40x140 px: a person at 5.5 m on 640x360
    assert runs([(0.0, room), (0.1, room), (0.2, noisy), (0.3, room)]) == 1
    assert runs([(0.0, room), (0.1, someone), (0.2, someone), (0.3, room)]) == 3
    assert runs([(0.0, room), (0.5, room), (1.0, room), (1.1, room)]) == 2   # each 1 s
    assert runs([(0.0, room), (0.1, room), (0.2, room)], still_change=0.0) == 3


def test_the_body_stage_runs_at_its_rate_and_at_once_for_someone_arriving():
    """RunSchedule: a frame every 1 / body_rate s; a frame with a face more than the
    frame before, on no body of the newest run, at once; a face already on a body,
    one seen again at the same count, or one fewer, waits for the rate."""
    from pointing_gesture.detection.body import RunSchedule

    schedule = RunSchedule(10.0)
    face = Box(320.0, 100.0, 30.0, 30.0)
    other = Box(500.0, 100.0, 30.0, 30.0)
    on_face = body_at(TORSO, crop=RotatedSquare(320.0, 200.0, 300.0))
    assert on_crop(face, on_face.crop) and not on_crop(other, on_face.crop)
    due = [schedule.due(i / 30.0, faces, bodies) for i, (faces, bodies) in enumerate([
        ([], []),                   # 0: the first frame
        ([], []),                   # 1, 2: within the period
        ([], []),
        ([], []),                   # 3: 0.1 s on
        ([face], []),               # 4: someone arrives: at once
        ([face], []),               # 5: the same face: waits
        ([face, other], [on_face]),  # 6: a second face, on nobody: at once
        ([face, other], [on_face]),  # 7: waits
        ([face], [on_face]),        # 8: one fewer: waits
        ([face, other], [on_face]),  # 9: 0.1 s after 6 anyway
        ([face], [on_face]),        # 10
        ([face, other], [on_face, body_at(TORSO, crop=RotatedSquare(500.0, 200.0, 300.0))]),
    ])]
    assert due == [True, False, False, True, True, False, True, False, False, True, False,
                   False]
    schedule.reset()
    assert schedule.due(5.0, [face], [on_face])


def test_merge_crops_keeps_tracked_and_adds_newcomers():
    tracked = [RotatedSquare(100, 100, 200)]
    same = RotatedSquare(110, 100, 190)
    other = RotatedSquare(400, 100, 200)
    assert merge_crops(tracked, [same, other], 0.25) == tracked + [other]
    # Two people side by side, 0.2 of a crop's side apart: one at 0.25, two at 0.12.
    beside = RotatedSquare(140, 100, 200)
    assert merge_crops(tracked, [beside], 0.25) == tracked
    assert merge_crops(tracked, [beside], 0.12) == tracked + [beside]
    with pytest.raises(ValueError):
        BodyOptions(crop_merge=0.0)


real = pytest.mark.skipif(
    not os.path.isdir(os.path.join(TESTDATA, "d435_pointing"))
    or not os.path.isfile(os.path.join(MODELS, "pose_landmark_full.onnx")),
    reason="needs ../shared/testdata and `make models`")


def test_upright_tells_a_person_from_landmarks_jumbled_at_the_feet():
    points = np.zeros((33, 2))
    for name, row in (("nose", 100), ("left_shoulder", 150), ("right_shoulder", 152),
                      ("left_hip", 300), ("right_hip", 298)):
        points[LANDMARK[name]] = (320, row)
    person = BodyLandmarks(points, np.zeros(33), np.ones(33), np.ones(33), 0.9)
    assert upright(person)
    jumbled = points.copy()
    jumbled[LANDMARK["nose"]] = (320, 310)   # the nose among the feet
    assert not upright(BodyLandmarks(jumbled, np.zeros(33), np.ones(33), np.ones(33), 0.9))
    upside_down = points.copy()
    upside_down[:, 1] = 400 - points[:, 1]
    assert not upright(BodyLandmarks(upside_down, np.zeros(33), np.ones(33), np.ones(33),
                                     0.9))


@real
def test_a_body_read_jumbled_does_not_drop_the_pointing_fist():
    """d435_pointing frame 00046 on a 1280x720 stream as from 5.5 m: the whole-image
    person detector's crop slides off the man and the landmark model reads him at his
    feet, whose wrists drop the fist's palm boxes; bodies not read upright are not
    used (the pointing frames at 5.5 m: fists 11 -> 13 of 14; 00044 and 00048 were
    missed too, 00044 still is)."""
    import yaml

    from pointing_gesture.detection.body import BodyTracker
    from pointing_gesture.detection.evaluation import found, moved, shrink, stream
    from pointing_gesture.detection.mediapipe import MediapipeDetector, MediapipeOptions

    pytest.importorskip("onnxruntime")
    pytest.importorskip("filterpy")
    boxes = yaml.safe_load(open(BOXES))["d435_pointing"]["frames"]["00046"]
    image = cv2.imread(os.path.join(TESTDATA, "d435_pointing", "color", "00046.png"))
    canvas, transform = shrink(image, 5.5 / 2.15, "1280x720")
    assert canvas.shape == (720, 1280, 3)
    fist = moved(Box.from_corners(*boxes["hands"]["right"]), transform)   # the pointing arm
    detector = MediapipeDetector(MediapipeOptions(models_dir=MODELS))
    # The whole-image search's crop alone (no face crops, which read him upright).
    for upright_only, fist_found in ((True, True), (False, False)):
        body = BodyTracker(BodyOptions(upright=upright_only), MODELS)
        out = stream(detector, canvas, 15, body)
        assert found(fist, out, HAND) == fist_found, upright_only


@real
def test_blazepose_finds_every_hand_on_the_first_frame():
    """Shipped pose models on d435_pointing: a wrist/index landmark on every labelled
    hand (measured: 63 of 64, pointing 14 of 14), from a cold start. The hand check
    sees every pointing hand (measured: 14 of 14; of all hands 60 of 64:
    resting hands the hand landmark model does not see, on the knees, at the chest)."""
    import yaml

    from pointing_gesture.detection.body import BodyTracker

    pytest.importorskip("onnxruntime")
    labels = json.load(open(os.path.join(TESTDATA, "d435_pointing", "labels.json")))["frames"]
    drawn = yaml.safe_load(open(BOXES))["d435_pointing"]["frames"]
    tracker = BodyTracker(BodyOptions(hand_check=True), MODELS)
    counts = {"found": 0, "seen": 0, "total": 0, "pointing": 0, "pointing_found": 0,
              "pointing_seen": 0}
    for name, boxes in sorted(drawn.items()):
        image = cv2.imread(os.path.join(TESTDATA, "d435_pointing", "color", name + ".png"))
        tracker.reset()
        bodies = tracker.update(image, 0.0)
        assert len(bodies) == 1, name
        for arm, corners in boxes["hands"].items():
            truth = Box.from_corners(*corners)
            hand = next((h for h in hands_of(bodies, BodyOptions())
                         if abs(h.box.cx - truth.cx) <= 0.75 * truth.width
                         and abs(h.box.cy - truth.cy) <= 0.75 * truth.height), None)
            seen = hand is not None and any(tracker.hand_check.sees(image, *arm) for arm
                                            in hands_under(hand.box, bodies, BodyOptions()))
            pointing = labels[name]["state"] == "pointing" and labels[name]["arm"] == arm
            for key, value in (("total", True), ("found", hand is not None), ("seen", seen)):
                counts[key] += value
                if pointing:
                    counts["pointing" + ("_" + key if key != "total" else "")] += value
    assert counts["found"] >= 0.97 * counts["total"], counts
    assert counts["pointing_found"] == counts["pointing_seen"] == counts["pointing"] == 14, \
        counts


@real
def test_the_body_stage_looks_at_the_wrists_no_tracked_hand_is_on():
    from pointing_gesture.detection.body import BodyTracker, hand_box

    pytest.importorskip("onnxruntime")
    image = cv2.imread(os.path.join(TESTDATA, "d435_pointing", "color", "00036.png"))
    tracker = BodyTracker(BodyOptions(), MODELS)         # the hand check is on
    body, = tracker.update(image, 0.0)
    assert set(body.hand_presence) == {"left", "right"}
    tracked = hand_box(body, "left", BodyOptions()).box
    tracker.reset()
    body, = tracker.update(image, 0.0, hands=[tracked])
    assert set(body.hand_presence) == {"right"}
    body, = BodyTracker(BodyOptions(hand_check=False), MODELS).update(image, 0.0)
    assert body.hand_presence == {}


HAND_MODELS = ("hand_landmark_lite", "hand_landmark_full")


@real
@pytest.mark.parametrize("hand_model", HAND_MODELS)
def test_hand_landmark_presence_tells_hands_from_background(hand_model):
    """Each hand landmark model on the drawn hand boxes (any turn) and on crops of the
    sofa and the floor: measured presence 0.87-1.0 on hands (median 0.98 lite, 0.99
    full), under 0.03 elsewhere."""
    import yaml

    from pointing_gesture.detection.landmarks import HandLandmarker

    pytest.importorskip("onnxruntime")
    model = HandLandmarker(os.path.join(MODELS, hand_model + ".onnx"))
    drawn = yaml.safe_load(open(BOXES))["d435_pointing"]["frames"]
    hands, background = [], []
    for name in sorted(drawn)[::4]:
        image = cv2.imread(os.path.join(TESTDATA, "d435_pointing", "color", name + ".png"))
        for corners in drawn[name]["hands"].values():
            b = Box.from_corners(*corners)
            side = 1.6 * max(b.width, b.height)
            hands.append(max(model.landmarks(image, RotatedSquare(b.cx, b.cy, side, ux, uy))
                             .presence for ux, uy in ((0, -1), (1, 0), (-1, 0), (0, 1))))
        for cx, cy in ((500, 150), (250, 300)):
            background.append(model.landmarks(image, RotatedSquare(cx, cy, 90)).presence)
    assert min(hands) >= 0.5 and np.median(hands) >= 0.9, hands
    assert max(background) < 0.1, background


@real
@pytest.mark.parametrize("hand_model", HAND_MODELS)
def test_hand_landmarks_land_on_the_drawn_hands(hand_model):
    """The 21 decoded points, taken back from the crop to the image, lie on the drawn
    hand (measured: every point inside the box grown 1.5 times, their mean 0.09-0.11
    of the box's side from its centre at the median, 0.21 at most)."""
    import yaml

    from pointing_gesture.detection.landmarks import HandLandmarker

    pytest.importorskip("onnxruntime")
    model = HandLandmarker(os.path.join(MODELS, hand_model + ".onnx"))
    drawn = yaml.safe_load(open(BOXES))["d435_pointing"]["frames"]
    offsets = []
    for name in sorted(drawn)[::4]:
        image = cv2.imread(os.path.join(TESTDATA, "d435_pointing", "color", name + ".png"))
        for corners in drawn[name]["hands"].values():
            b = Box.from_corners(*corners)
            side = 1.6 * max(b.width, b.height)
            hand = max((model.landmarks(image, RotatedSquare(b.cx, b.cy, side, ux, uy))
                        for ux, uy in ((0, -1), (1, 0), (-1, 0), (0, 1))),
                       key=lambda h: h.presence)
            assert hand.points.shape == (21, 2)
            assert all(b.contains(x, y, 1.5) for x, y in hand.points), (name, hand.points)
            centre = hand.points.mean(axis=0)
            offsets.append(math.hypot(centre[0] - b.cx, centre[1] - b.cy)
                           / max(b.width, b.height))
    assert np.median(offsets) <= 0.15 and max(offsets) <= 0.3, offsets


@real
@pytest.mark.parametrize("hand_model", HAND_MODELS)
def test_palm_crop_shows_the_hand_landmark_model_a_hand_on_real_palm_boxes(hand_model):
    """mediapipe Hands' crop from the palm model's own boxes and keypoints (palm_check)
    on the 64 drawn hands of d435_pointing: each hand landmark model sees a hand in
    nearly all (measured: the palm model finds 61, presence >= 0.25 in 60 of them with
    the lite model, 61 with the full one, median 0.99), nothing on the sofa beside
    them (< 0.002)."""
    import yaml

    from pointing_gesture.detection.landmarks import HandLandmarker
    from pointing_gesture.detection.mediapipe import (PALM, PALM_KEYPOINTS, SsdModel,
                                                      palm_crop)

    pytest.importorskip("onnxruntime")
    manifest = json.load(open(os.path.join(MODELS, "manifest.json")))["models"]
    palm = SsdModel(os.path.join(MODELS, "palm_detection_full.onnx"), PALM,
                    tuple(manifest["palm_detection_full"]["input_range"]), 1, PALM_KEYPOINTS)
    model = HandLandmarker(os.path.join(MODELS, hand_model + ".onnx"))
    drawn = yaml.safe_load(open(BOXES))["d435_pointing"]["frames"]
    hands, sofa = [], []
    for name in sorted(drawn):
        image = cv2.imread(os.path.join(TESTDATA, "d435_pointing", "color", name + ".png"))
        for corners in drawn[name]["hands"].values():
            b = Box.from_corners(*corners)
            boxes, scores = palm.run(image, Region(b.cx, b.cy, 4.0 * max(b.width, b.height)),
                                     0.35)
            on_hand = [row for row in boxes if b.contains(row[0], row[1], 1.5)]
            if on_hand:
                hands.append(model.landmarks(image, palm_crop(on_hand[0])).presence)
        sofa.append(model.landmarks(image, palm_crop(np.array(
            [500, 150, 30, 30, 500, 165, 0, 0, 500, 135]))).presence)
    assert len(hands) >= 55, hands
    assert np.mean(np.array(hands) >= 0.25) >= 0.9 and np.median(hands) >= 0.9, hands
    assert max(sofa) < 0.1, sofa


def test_manifest_lists_every_converted_model_verified():
    path = os.path.join(MODELS, "manifest.json")
    if not os.path.isfile(path):
        pytest.skip("no converted models: run `make models`")
    models = json.load(open(path))["models"]
    for name in ("pose_detection", "pose_landmark_full", "hand_landmark_lite",
                 "hand_landmark_full", "palm_detection_full",
                 "face_detection_full_range_sparse"):
        assert name in models
        assert models[name]["max_scaled_error"] <= 1e-3


def test_pose_landmark_model_gives_only_the_outputs_the_landmarker_reads():
    """The converter leaves out BlazePose's segmentation mask, heatmap and world
    landmarks (60 % of its time): the model must give the landmarks and the person flag,
    and nothing else to compute."""
    path = os.path.join(MODELS, "pose_landmark_full.onnx")
    if not os.path.isfile(path):
        pytest.skip("no converted models: run `make models`")
    import onnxruntime as ort

    session = ort.InferenceSession(path, providers=["CPUExecutionProvider"])
    shapes = [tuple(o.shape) for o in session.get_outputs()]
    assert shapes == [(1, 195), (1, 1)], shapes
    manifest = json.load(open(os.path.join(MODELS, "manifest.json")))["models"]
    assert manifest["pose_landmark_full"]["outputs"] == [o.name for o in session.get_outputs()]


def test_a_landmark_hand_on_a_tracked_hand_keeps_the_track_in_place():
    """Where the palm model finds a hand on some frames only, the landmark hand must
    not pull the track to its own, slightly different place on the others."""
    body = body_at({"right_wrist": (50, 100), "right_index": (56, 100),
                    "right_pinky": (56, 106), "left_wrist": (150, 100),
                    "left_index": (156, 100), "left_pinky": (156, 106)})
    tracked = Box(58.0, 104.0, 30.0, 30.0)
    # The landmark hands at the three landmarks' mean (hand_centre as before 2026-12-21).
    options = BodyOptions(hand_centre=2.0 / 3.0)
    out = with_body_hands([], [body], options, tracked=[tracked])
    assert len(out) == 2 and tracked in [d.box for d in out]   # the left hand: its own
    assert any(d.box.cx == pytest.approx((150 + 156 + 156) / 3) for d in out)
    elsewhere = Box(500.0, 500.0, 30.0, 30.0)
    out = with_body_hands([], [body], options, tracked=[elsewhere])
    assert sorted(d.box.cx for d in out) == pytest.approx([(50 + 56 + 56) / 3,
                                                           (150 + 156 + 156) / 3])


def test_pipeline_knows_the_hands_only_when_every_tracked_face_has_both_wrists():
    from pointing_gesture.detection.pipeline import DetectionPipeline

    pipeline = DetectionPipeline.__new__(DetectionPipeline)   # no models needed
    pipeline.body_options = BodyOptions()
    face = Detection(FACE, Box(100.0, 50.0, 30.0, 30.0), 0.9, 1)
    wrists = {"nose": (102, 52), "left_wrist": (60, 150), "right_wrist": (140, 150)}
    seen = body_at(wrists)
    pipeline.hints = [face]
    assert pipeline.wrists_seen([seen])
    one_wrist = body_at(wrists)
    one_wrist.visibility[LANDMARK["right_wrist"]] = 0.1
    assert not pipeline.wrists_seen([one_wrist])
    elsewhere = body_at({**wrists, "nose": (600, 52)}, crop=RotatedSquare(600.0, 100.0, 300.0))
    assert not pipeline.wrists_seen([elsewhere])
    # A second tracked person the body stage does not see (outside the body's crop):
    # the palm model is needed; a second track inside the crop is the same person's.
    assert abs(BODY_CROP.cx - 400.0) > BODY_CROP.side / 2
    pipeline.hints = [face, Detection(FACE, Box(400.0, 50.0, 30.0, 30.0), 0.9, 2)]
    assert not pipeline.wrists_seen([seen])
    inside = (BODY_CROP.cx + 0.3 * BODY_CROP.side, BODY_CROP.cy)
    pipeline.hints = [face, Detection(FACE, Box(*inside, 30.0, 30.0), 0.9, 2)]
    assert pipeline.wrists_seen([seen])
    pipeline.hints = []
    assert not pipeline.wrists_seen([seen])


def test_interleave_wrists_sets_how_many_visible_wrists_let_the_body_stand_in():
    """A tracked person with one wrist hidden (a seated man's, by the sofa): with
    `interleave_wrists` 2 (both) the palm model is still needed every frame; 1 lets
    that body stand in; 0 any body read; never a face on no body."""
    from pointing_gesture.detection.pipeline import DetectionPipeline

    pipeline = DetectionPipeline.__new__(DetectionPipeline)   # no models needed
    face = Detection(FACE, Box(100.0, 50.0, 30.0, 30.0), 0.9, 1)
    wrists = {"nose": (102, 52), "left_wrist": (60, 150), "right_wrist": (140, 150)}
    one_hidden, none_visible = body_at(wrists), body_at(wrists)
    one_hidden.visibility[LANDMARK["right_wrist"]] = 0.1
    none_visible.visibility[LANDMARK["left_wrist"]] = 0.1
    none_visible.visibility[LANDMARK["right_wrist"]] = 0.1
    pipeline.hints = [face]
    known = {}
    for need in (2, 1, 0):
        pipeline.body_options = BodyOptions(interleave_wrists=need)
        known[need] = (pipeline.wrists_seen([one_hidden]), pipeline.wrists_seen([none_visible]))
    assert known == {2: (False, False), 1: (True, False), 0: (True, True)}
    elsewhere = body_at({**wrists, "nose": (600, 52)}, crop=RotatedSquare(600.0, 100.0, 300.0))
    assert not pipeline.wrists_seen([elsewhere])           # the face is on no body
    with pytest.raises(ValueError):
        BodyOptions(interleave_wrists=3)


THIRD_FRAME = TrackerOptions(hand_min_hits=3)   # hands born on their third frame


def test_pipeline_asks_the_palm_check_only_with_the_body_stage_and_off_the_wrists():
    """A palm box the detector's second look rejects is not born, unless it lies on a
    landmark hand (it stands for that hand, which the palm box kept out); without the
    body stage nothing is asked."""
    from pointing_gesture.detection.pipeline import DetectionPipeline
    from pointing_gesture.tracking import TrackerBank

    image = np.zeros((480, 640, 3), np.uint8)
    body = body_at({"right_wrist": (50, 100), "right_index": (56, 100),
                    "right_pinky": (56, 106), "nose": (100, 20)})
    body.visibility[LANDMARK["left_wrist"]] = 0.0    # one hand in view
    on_wrist, off_body = Box(53, 102, 30, 30), Box(500, 400, 30, 30)

    def born(options, bodies, boxes=(on_wrist, off_body), check=None):
        palms = Boxes(boxes, hand=False)
        pipeline = DetectionPipeline(palms, TrackerBank(THIRD_FRAME), options, check)
        for i in range(5):
            out = pipeline.process(image, i / 30.0, bodies)
        return sorted(round(d.box.cx) for d in out if d.label == HAND), palms.asked

    hands, asked = born(BodyOptions(), [body])
    assert hands == [53] and asked == 3          # the off-body box asked at each frame
    hands, asked = born(BodyOptions(), [])       # the stage on, nobody seen: asked
    assert hands == [] and asked == 6
    hands, asked = born(BodyOptions(body=False), [])
    assert hands == [53, 500] and asked == 0


def test_pipeline_asks_the_hand_check_of_landmark_hands_at_birth_only():
    """A landmark hand the hand check does not see waits unborn, asked again at each
    match; one it sees is born and not asked again; a palm box on the wrist is not
    asked (two sources saw it)."""
    from pointing_gesture.detection.pipeline import DetectionPipeline
    from pointing_gesture.tracking import TrackerBank

    image = np.zeros((480, 640, 3), np.uint8)
    body = body_at(dict(TORSO, right_elbow=(100, 150), right_wrist=(100, 200),
                        right_index=(100, 210), right_pinky=(96, 210)))
    body.visibility[LANDMARK["left_wrist"]] = 0.0    # one hand in view, hanging

    def born(presence, boxes=()):
        check = hand_check(presence)
        pipeline = DetectionPipeline(Boxes(boxes), TrackerBank(THIRD_FRAME),
                                     BodyOptions(), check)
        for i in range(6):
            out = pipeline.process(image, i / 30.0, [body])
        return len([d for d in out if d.label == HAND]), len(check.model.crops)

    assert born(0.1) == (0, 4)         # asked at frames 3-6, never born
    assert born(0.9) == (1, 1)         # born at its third frame, asked once
    assert born(0.1, [Box(100, 205, 30, 30)]) == (1, 0)   # a palm box on it
    pipeline = DetectionPipeline(Boxes([]), TrackerBank(THIRD_FRAME), BodyOptions(), None)
    for i in range(3):                 # no hand check: born as before
        out = pipeline.process(image, i / 30.0, [body])
    assert len([d for d in out if d.label == HAND]) == 1


def test_with_quick_birth_a_landmark_hand_the_hand_check_saw_is_born_at_once():
    """quick_birth: a landmark hand whose hand check (the body stage's run) saw a
    hand is born on its first match; one it saw no hand at, or not yet looked at,
    and the palm model's own boxes wait for their matches as before."""
    from pointing_gesture.detection.pipeline import DetectionPipeline
    from pointing_gesture.tracking import TrackerBank

    image = np.zeros((480, 640, 3), np.uint8)

    def first_frame_reported(presence, quick=True, boxes=()):
        body = body_at(dict(TORSO, right_elbow=(100, 150), right_wrist=(100, 200),
                            right_index=(100, 210), right_pinky=(96, 210)))
        body.visibility[LANDMARK["left_wrist"]] = 0.0
        if presence is not None:
            body.hand_presence["right"] = presence
        pipeline = DetectionPipeline(Boxes(boxes), TrackerBank(THIRD_FRAME),
                                     BodyOptions(quick_birth=quick), hand_check(0.9))
        for i in range(5):
            out = pipeline.process(image, i / 30.0, [body] if not boxes else [])
            if any(d.label == HAND for d in out):
                return i
        return None

    assert first_frame_reported(0.9) == 0
    assert first_frame_reported(0.9, quick=False) == 2
    assert first_frame_reported(0.1) is None          # hanging, no hand seen: waits
    assert first_frame_reported(None) == 2            # not looked at in the run
    assert first_frame_reported(None, boxes=[Box(300, 300, 30, 30)]) == 2   # palm box


def test_a_palm_box_the_palm_check_is_sure_of_is_born_at_once():
    """A palm box the detector's closer look is sure of (is_sure_hand:
    quick_palm_presence) is born on its first match, and still vetted (is_hand);
    one it is not sure of, or without the body stage (no vet), waits for its third,
    asked on the track's first match only (a look a palm track, not a frame)."""
    from pointing_gesture.detection.pipeline import DetectionPipeline
    from pointing_gesture.tracking import TrackerBank

    class Sure(Boxes):
        def __init__(self, sure, hand=True):
            super().__init__([Box(300, 300, 30, 30)], hand=hand)
            self.sure, self.sure_asked = sure, 0

        def is_sure_hand(self, detection):
            self.sure_asked += 1
            return self.sure

    image = np.zeros((480, 640, 3), np.uint8)
    body = body_at(dict(TORSO))

    def first_frame_reported(detector, body_stage=True):
        pipeline = DetectionPipeline(detector, TrackerBank(THIRD_FRAME),
                                     BodyOptions(body=body_stage))
        for i in range(5):
            out = pipeline.process(image, i / 30.0, [body])
            if any(d.label == HAND and d.box.contains(300, 300) for d in out):
                return i   # the palm box's track (not the body's own left hand)
        return None

    assert first_frame_reported(Sure(True)) == 0
    unsure = Sure(False)
    assert first_frame_reported(unsure) == 2 and unsure.sure_asked == 1
    assert first_frame_reported(Sure(True, hand=False)) is None   # vetted still
    assert first_frame_reported(Sure(True), body_stage=False) == 2


def test_a_sure_palm_box_on_a_reported_hand_or_beside_two_waits_unlooked_at():
    """quick_palm_presence's limits: a new palm box on a reported hand (either box on
    the other's centre: the palm model's box jumping off its track), or any new one
    while two hands are reported for every face, is not asked is_sure_hand and waits
    for its matches; a sure one off them, with a face's hand to spare, is born on its
    first."""
    from pointing_gesture.detection.pipeline import DetectionPipeline
    from pointing_gesture.tracking import TrackerBank

    face = Box(100, 20, 30, 30)
    fist, jumped, other = Box(300, 300, 30, 30), Box(306, 300, 90, 90), Box(500, 60, 30, 30)
    third = Box(560, 400, 30, 30)

    class Jumps(Boxes):
        def __init__(self):
            super().__init__([fist])
            self.sure, self.sure_asked = False, []

        def detect(self, image, hints=(), hands_known=False):
            return [Detection(FACE, face, 0.9)] + super().detect(image, hints, hands_known)

        def is_sure_hand(self, detection):
            self.sure_asked.append(detection.box)
            return self.sure

    image = np.zeros((480, 640, 3), np.uint8)
    detector = Jumps()
    # The body stage on (the palm boxes' vet) with no body read: no landmark hands.
    pipeline = DetectionPipeline(detector, TrackerBank(THIRD_FRAME), BodyOptions())

    def hands_at(frame):
        out = pipeline.process(image, frame / 30.0, [])
        return [d.box for d in out if d.label == HAND]

    for i in range(3):
        hands = hands_at(i)
    assert len(hands) == 1 and hands[0].contains(300, 300)      # the fist, on its third
    detector.boxes, detector.sure, detector.sure_asked = [fist, jumped, other], True, []
    hands = hands_at(3)
    assert any(b.contains(500, 60) for b in hands)              # sure, off the fist: born
    assert not any(b.width > 60 for b in hands)                 # the jumped box waits
    assert detector.sure_asked == [other]
    detector.boxes = [fist, other, third]                       # two hands for one face
    hands = hands_at(4)
    assert not any(b.contains(560, 400) for b in hands)
    assert detector.sure_asked == [other]


def test_the_body_stage_is_given_each_face_from_its_first_frame():
    """faces_seen: every face track, born or not yet, so the body stage's search for a
    new face's person (`new_face_search`) starts on the face's first frame rather than
    after its birth on the third."""
    from pointing_gesture.detection.pipeline import DetectionPipeline
    from pointing_gesture.tracking import TrackerBank

    class Fixed(Detector):
        def __init__(self, found):
            self.found = found

        def detect(self, image, hints=(), hands_known=False):
            return list(self.found)

    image = np.zeros((480, 640, 3), np.uint8)
    face = Detection(FACE, Box(300.0, 100.0, 20.0, 20.0), 0.9)
    hand = Detection(HAND, Box(100.0, 300.0, 20.0, 20.0), 0.9)
    pipeline = DetectionPipeline(Fixed([face]), TrackerBank(THIRD_FRAME), BodyOptions())
    assert pipeline.faces_seen() == []
    out = pipeline.process(image, 0.0)
    assert out == [] and len(pipeline.faces_seen()) == 1       # seen, not yet born
    assert (pipeline.faces_seen()[0].cx, pipeline.faces_seen()[0].cy) == pytest.approx(
        (300.0, 100.0))
    pipeline.detector.found = [face, hand]
    pipeline.process(image, 1 / 30.0)
    assert len(pipeline.faces_seen()) == 1                     # faces only
    out = pipeline.process(image, 2 / 30.0)
    assert [d.label for d in out] == [FACE] and len(pipeline.faces_seen()) == 1


FACE_AT = {"nose": (100, 60), "left_eye": (106, 54), "right_eye": (94, 54),
           "mouth_left": (104, 68), "mouth_right": (96, 68)}


def test_a_body_gives_a_face_where_the_face_model_found_none():
    body = body_at(FACE_AT)
    options = BodyOptions()
    faces = faces_of([body], options)
    assert len(faces) == 1 and faces[0].label == FACE
    assert (faces[0].box.cx, faces[0].box.cy) == pytest.approx((100.0, 60.8))
    assert faces[0].box.width == pytest.approx(0.083 * 400)
    # Added where no face covers it; a detected face there wins; a tracked face there
    # keeps its box; off the image or with the eyes unseen: none.
    assert [d.label for d in with_body_faces([], [body], options)] == [FACE]
    detected = Detection(FACE, Box(101, 59, 30, 30), 0.9)
    assert with_body_faces([detected], [body], options) == [detected]
    tracked = Box(102.0, 62.0, 36.0, 36.0)
    assert with_body_faces([], [body], options, tracked=[tracked])[0].box == tracked
    assert with_body_faces([], [body], options, width=80) == []
    blind = body_at(FACE_AT)
    blind.visibility[LANDMARK["left_eye"]] = 0.2
    assert faces_of([blind], options) == []
    # A hand box does not count as the face.
    hand = Detection(HAND, Box(100, 60, 30, 30), 0.9)
    assert [d.label for d in with_body_faces([hand], [body], options)] == [HAND, FACE]


def test_palm_model_runs_in_one_blocked_layout():
    """The converter writes PReLU and the channel-widening PADs as operators that
    onnxruntime keeps in its blocked (NCHWc) layout: a native PRelu or Pad cost two
    reorders each, a quarter of the palm model's time. Only the four output heads are
    reordered back (and none where onnxruntime has no blocked layout, e.g. ARM)."""
    path = os.path.join(MODELS, "palm_detection_full.onnx")
    if not os.path.isfile(path):
        pytest.skip("no converted models: run `make models`")
    import onnx
    import onnxruntime as ort

    kinds = [n.op_type for n in onnx.load(path).graph.node]
    assert "PRelu" not in kinds and "Pad" not in kinds
    options = ort.SessionOptions()
    options.optimized_model_filepath = os.path.join(
        os.environ.get("TMPDIR", "/tmp"), "palm_optimised_%d.onnx" % os.getpid())
    try:
        ort.InferenceSession(path, options, providers=["CPUExecutionProvider"])
        optimised = [n.op_type for n in onnx.load(options.optimized_model_filepath).graph.node]
    finally:
        if os.path.exists(options.optimized_model_filepath):
            os.remove(options.optimized_model_filepath)
    assert optimised.count("ReorderInput") == 0, optimised
    assert optimised.count("ReorderOutput") <= 4, optimised


def test_a_hand_born_on_its_arm_alone_ends_once_a_newer_run_has_the_arm_bent_and_no_hand():
    """pose_recheck: a landmark hand born because its arm points (the hand model saw
    no hand) is looked at again at each newer body run, and its track ends once that
    run has the arm out of pointing and the hand model still sees no hand; the arm
    still pointing, or the hand model seeing a hand, keeps it."""
    from pointing_gesture.detection.pipeline import DetectionPipeline
    from pointing_gesture.tracking import TrackerBank

    image = np.zeros((480, 640, 3), np.uint8)
    hand = dict(right_wrist=(20, 120), right_index=(12, 121), right_pinky=(12, 126))
    options = BodyOptions()

    def pointing():
        return body_at(dict(TORSO, right_elbow=(60, 110), **hand))

    def bent():   # the same wrist, the elbow dropped: 0.72 straight
        return body_at(dict(TORSO, right_elbow=(60, 150), **hand))

    assert arm_points(pointing(), "right", options) and not arm_points(bent(), "right", options)

    def reported(later, presence=0.1, recheck=True):
        """Hands reported on each frame: three of a pointing body (one run), then
        three of `later` (a newer run)."""
        check = hand_check(presence)
        pipeline = DetectionPipeline(Boxes(), TrackerBank(THIRD_FRAME),
                                     BodyOptions(pose_recheck=recheck), check)
        first, second = pointing(), later()
        for body in (first, second):
            body.visibility[LANDMARK["left_wrist"]] = 0.0     # one hand in view
        counts = []
        for i in range(6):
            out = pipeline.process(image, i / 30.0, [first if i < 3 else second])
            counts.append(len([d for d in out if d.label == HAND]))
        return counts, len(check.model.crops)

    # Born on the third frame on its arm (one look), looked at again on the newer run.
    assert reported(pointing) == ([0, 0, 1, 1, 1, 1], 2)   # still points: kept
    assert reported(bent) == ([0, 0, 1, 0, 0, 0], 2)       # ended; a new track, unborn
    assert reported(bent, presence=0.9) == ([0, 0, 1, 1, 1, 1], 2)   # the model sees it
    assert reported(bent, recheck=False) == ([0, 0, 1, 1, 1, 1], 1)



def test_new_face_search_looks_for_a_face_on_nobody_once_at_once():
    """With `new_face_search`, a tracked face on no crop that the last person search
    did not have starts a search at the next run, not `redetect_period` later; the
    same face still on nobody after that search does not start another. Without it,
    the search waits for `redetect_period`."""

    people = [RotatedSquare(x, 240.0, 200.0) for x in (100.0, 320.0, 540.0)]
    faces = [Box(x, 180.0, 30.0, 30.0) for x in (100.0, 320.0, 540.0)]

    def searches(steps, new_face_search):
        """(searches so far, people read or standing in) after each (stamp, faces,
        people findable) step."""
        detector = FirstPeople(people)
        tracker = tracker_without_models(
            BodyOptions(**NO_PERSON_TILES, hand_check=False, upright=False, body_people=2,
                        body_people_kept=3, new_face_search=new_face_search,
                        read_new_first=False),   # its own test below
            detector, BodyEverywhere())
        out = []
        for stamp, seen, count in steps:
            detector.findable = count   # how many of `people` it finds now
            bodies = tracker.update(np.zeros((480, 640, 3), np.uint8), stamp, seen)
            out.append((detector.runs, len(bodies)))
        return out

    # The first search, before any face is tracked, finds two; the third face comes.
    arriving = [(0.0, [], 2), (0.1, faces, 3), (0.2, faces, 3), (0.3, faces, 3)]
    assert searches(arriving, True) == [(1, 2), (2, 2), (2, 3), (2, 3)]
    assert searches(arriving, False) == [(1, 2), (1, 2), (1, 2), (1, 2)]
    # A face whose person the detector does not find: one search for it, not one a run.
    unfound = [(0.0, [], 2), (0.1, faces, 2), (0.2, faces, 2), (0.3, faces, 2)]
    assert searches(unfound, True) == [(1, 2), (2, 2), (2, 2), (2, 2)]
    # Each redetect_period as before.
    assert searches([(0.0, [], 2), (1.0, faces, 3)], False) == [(1, 2), (2, 2)]


def test_read_new_first_reads_the_person_a_search_found_in_that_run():
    """With `read_new_first`, the first person a search finds beside two tracked ones
    is read in that run, with the first tracked one (the other's landmarks of the run
    before stand in); without it, the two tracked are read and the new one waits."""

    people = [RotatedSquare(x, 240.0, 200.0) for x in (100.0, 320.0, 540.0)]
    faces = [Box(x, 180.0, 30.0, 30.0) for x in (100.0, 320.0, 540.0)]
    detector = FirstPeople(people)

    class Landmarker:
        read = []

        def landmarks(self, image, crop):
            Landmarker.read.append(people.index(crop))
            return body_on(crop)

    def reads(read_new_first):
        tracker = tracker_without_models(
            BodyOptions(**NO_PERSON_TILES, hand_check=False, upright=False, body_people=2,
                        body_people_kept=3, new_face_search=True,
                        read_new_first=read_new_first),
            detector, Landmarker())
        out = []
        for stamp, seen, count in [(0.0, [], 2), (0.1, faces, 3), (0.2, faces, 3)]:
            detector.findable = count
            Landmarker.read = []
            bodies = tracker.update(np.zeros((480, 640, 3), np.uint8), stamp, seen)
            out.append((Landmarker.read, sorted(people.index(b.crop) for b in bodies)))
        return out

    assert reads(True) == [([0, 1], [0, 1]), ([2, 0], [0, 1, 2]), ([1, 2], [0, 1, 2])]
    assert reads(False) == [([0, 1], [0, 1]), ([0, 1], [0, 1]), ([2, 0], [0, 1, 2])]


def test_new_face_square_searches_only_the_square_nearest_a_new_face():
    """With `new_face_square`, the search a new face starts beside people read runs
    the person detector once, on the person square whose centre is nearest that
    face, and finds the newcomer there; the periodic search (`redetect_period`) keeps
    its clock. Without it, the new face's search is the whole image and, the face on
    nobody, every square, and the periodic clock starts again from it."""
    from pointing_gesture.detection.body import person_regions

    people = [RotatedSquare(x, 360.0, 300.0) for x in (200.0, 640.0, 1080.0)]
    faces = [Box(x, 250.0, 40.0, 40.0) for x in (200.0, 640.0, 1080.0)]
    options = BodyOptions(person_tiles_from=1000, person_tiles_overlap=0.5,
                          hand_check=False, upright=False, body_people=2,
                          body_people_kept=3, new_face_search=True)
    _, *squares = person_regions(1280, 720, options.person_tiles_from,
                                 options.person_tiles_aspect, options.person_tiles_overlap)
    assert len(squares) == 3

    class Detector:
        regions = []

        def detect(self, image, region=None):
            Detector.regions.append(region)
            if region is None:   # the whole image: only the two at the sides
                return [(0.9, None, people[0]), (0.9, None, people[2])]
            return [(0.9, None, p) for p in people
                    if abs(p.cx - region.cx) <= region.side / 2]

        def crop_of(self, crop):
            return crop

    def runs(new_face_square):
        """The regions the person detector saw in each run and who was read or
        standing in after it; and the stamp of the last periodic-clock search."""
        tracker = tracker_without_models(replace(options, new_face_square=new_face_square),
                                         Detector(), BodyEverywhere())
        out = []
        for stamp, seen in [(0.0, [faces[0], faces[2]]), (0.1, faces), (0.2, faces)]:
            Detector.regions = []
            bodies = tracker.update(np.zeros((720, 1280, 3), np.uint8), stamp, seen)
            out.append((list(Detector.regions), sorted(people.index(b.crop) for b in bodies)))
        return out, tracker.last_detect

    middle = min(squares, key=lambda s: abs(s.cx - 640.0))
    assert isinstance(middle, Region) and abs(middle.cx - 640.0) < 1.0
    (first, arrival, after), clock = runs(True)
    assert first == ([None], [0, 2])
    assert arrival == ([middle], [0, 1, 2])   # one run, on the middle square: found
    assert after == ([], [0, 1, 2])            # nothing new: no search
    assert clock == 0.0
    # Without it: the whole image, then (the newcomer on nobody) all three squares.
    (first, arrival, after), clock = runs(False)
    assert arrival == ([None] + squares, [0, 1, 2]) and clock == 0.1
