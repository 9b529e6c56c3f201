import numpy as np
import pytest

onnx = pytest.importorskip("onnx")
pytest.importorskip("onnxruntime")
from onnx import TensorProto, helper, numpy_helper  # noqa: E402

from pointing_gesture.detection.base import ModelError, Region, model_input, nms  # noqa: E402
from pointing_gesture.detection.mediapipe import (FACE_FULL_RANGE, FACE_SHORT_RANGE,  # noqa: E402
                                                  PALM, decode, ssd_anchor_centres)
from pointing_gesture.detection.yolo import YoloDetector, YoloOptions  # noqa: E402
from pointing_gesture.boxes import FACE, HAND  # noqa: E402


def constant_model(path, output: np.ndarray, size=64):
    """An ONNX model whose output is `output` whatever its [1, 3, size, size] input."""
    const = numpy_helper.from_array(output.astype(np.float32), "raw")
    x = helper.make_tensor_value_info("images", TensorProto.FLOAT, [1, 3, size, size])
    y = helper.make_tensor_value_info("output0", TensorProto.FLOAT, list(output.shape))
    zero = numpy_helper.from_array(np.zeros(1, np.float32), "zero")
    # output = raw + 0 * mean(images): the input is used, the result is exact.
    nodes = [helper.make_node("ReduceMean", ["images"], ["m"], keepdims=0),
             helper.make_node("Mul", ["m", "zero"], ["z"]),
             helper.make_node("Add", ["raw", "z"], ["output0"])]
    graph = helper.make_graph(nodes, "constant", [x], [y], [const, zero])
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 13)])
    model.ir_version = 8
    onnx.save(model, str(path))
    return str(path)


IMAGE = np.zeros((480, 640, 3), np.uint8)  # letterboxed into 640 x 640: scale 10 at 64 px


def to_image(cx, cy):
    # The square of side 640 centred on (319.5, 239.5): its edges at x = -0.5, y = -80.5.
    return cx * 10.0 - 0.5, cy * 10.0 - 80.5


def test_yolo_v8_layout_decoded_exactly(tmp_path):
    # 4 + 2 classes (hand, face) x 3 boxes; the second box is a duplicate of the first.
    out = np.zeros((1, 6, 3), np.float32)
    out[0, :, 0] = [20, 30, 4, 6, 0.9, 0.1]      # hand
    out[0, :, 1] = [20.5, 30, 4, 6, 0.8, 0.05]   # the same hand, weaker: suppressed
    out[0, :, 2] = [40, 12, 8, 8, 0.2, 0.7]      # face
    det = YoloDetector(YoloOptions(model=constant_model(tmp_path / "v8.onnx", out)))
    found = det.detect(IMAGE)
    hands = [d for d in found if d.label == HAND]
    faces = [d for d in found if d.label == FACE]
    assert len(hands) == 1 and len(faces) == 1
    assert (hands[0].box.cx, hands[0].box.cy) == pytest.approx(to_image(20, 30))
    assert (hands[0].box.width, hands[0].box.height) == pytest.approx((40, 60))
    assert hands[0].score == pytest.approx(0.9)
    assert (faces[0].box.cx, faces[0].box.cy) == pytest.approx(to_image(40, 12))


def test_yolo_v5_layout_multiplies_objectness(tmp_path):
    out = np.zeros((1, 4, 7), np.float32)
    out[0, 0] = [10, 10, 4, 4, 0.5, 0.9, 0.1]   # hand, score 0.45
    out[0, 1] = [50, 50, 4, 4, 0.3, 0.1, 0.9]   # face, score 0.27 < threshold 0.4
    path = constant_model(tmp_path / "v5.onnx", out)
    found = YoloDetector(YoloOptions(model=path, layout="v5")).detect(IMAGE)
    assert [(d.label, round(d.score, 3)) for d in found] == [(HAND, 0.45)]


def test_yolo_class_map_and_bad_models(tmp_path):
    out = np.zeros((1, 7, 2), np.float32)   # 3 classes: person, face, hand
    out[0, :, 0] = [20, 20, 4, 4, 0.9, 0.0, 0.0]
    out[0, :, 1] = [40, 40, 4, 4, 0.0, 0.0, 0.8]
    path = constant_model(tmp_path / "three.onnx", out)
    found = YoloDetector(YoloOptions(model=path, class_labels=("", "face", "hand"))).detect(IMAGE)
    assert [d.label for d in found] == [HAND]
    with pytest.raises(ModelError, match="expected"):
        YoloDetector(YoloOptions(model=path)).detect(IMAGE)
    with pytest.raises(ModelError, match="does not exist"):
        YoloDetector(YoloOptions(model=str(tmp_path / "missing.onnx")))
    junk = tmp_path / "junk.onnx"
    junk.write_bytes(b"not a model")
    with pytest.raises(ModelError, match="not a usable"):
        YoloDetector(YoloOptions(model=str(junk)))
    with pytest.raises(ValueError):
        YoloDetector(YoloOptions(model=path, class_labels=("", "face", "hand"))).detect(
            np.zeros((8, 8, 3), np.uint8))


def test_anchor_counts_match_the_models():
    assert len(ssd_anchor_centres(FACE_FULL_RANGE)) == 2304
    assert len(ssd_anchor_centres(FACE_SHORT_RANGE)) == 896
    palm = ssd_anchor_centres(PALM)
    assert len(palm) == 2016
    assert palm[0] == pytest.approx([0.5 / 24, 0.5 / 24])
    assert palm[1] == pytest.approx(palm[0])          # 2 anchors per stride-8 cell
    assert palm[1152] == pytest.approx([0.5 / 12, 0.5 / 12])


def test_ssd_decode_and_weighted_nms():
    anchors = ssd_anchor_centres(FACE_FULL_RANGE)
    raw = np.zeros((1, 2304, 16), np.float32)
    logits = np.full((1, 2304, 1), -10.0, np.float32)
    raw[0, 100, :4] = [19.2, -9.6, 38.4, 57.6]  # offsets in input pixels (192)
    logits[0, 100, 0] = 2.0
    boxes, scores = decode(raw, logits, anchors, FACE_FULL_RANGE, 0.5)
    assert len(boxes) == 1
    assert boxes[0] == pytest.approx([anchors[100][0] + 0.1, anchors[100][1] - 0.05, 0.2, 0.3])
    assert scores[0] == pytest.approx(1 / (1 + np.exp(-2.0)))
    b, s = nms(np.array([[10, 10, 4, 4], [12, 10, 4, 4], [50, 50, 4, 4]], float),
               np.array([0.9, 0.3, 0.5]), 0.3, weighted=True)
    assert s.tolist() == [0.9, 0.5]
    assert b[0][0] == pytest.approx((10 * 0.9 + 12 * 0.3) / 1.2)


def test_ssd_decode_keeps_the_keypoints_asked_for():
    anchors = ssd_anchor_centres(PALM)
    raw = np.zeros((1, 2016, 18), np.float32)
    logits = np.full((1, 2016, 1), -10.0, np.float32)
    raw[0, 7, :8] = [0, 0, 48, 48, 9.6, 19.2, -19.2, 0]   # box, then keypoints 0 and 1
    logits[0, 7, 0] = 3.0
    boxes, _ = decode(raw, logits, anchors, PALM, 0.5, keypoints=2)
    assert boxes.shape == (1, 8)
    ax, ay = anchors[7]
    assert boxes[0] == pytest.approx([ax, ay, 0.25, 0.25, ax + 0.05, ay + 0.1, ax - 0.1, ay])
    assert decode(raw, logits, anchors, PALM, 0.5)[0].shape == (1, 4)


def test_palm_crop_is_mediapipe_hands_crop():
    """Turned by the wrist-to-middle-knuckle keypoints, shifted half the box's height
    fingerward, 2.6 times its longer side."""
    from pointing_gesture.detection.mediapipe import palm_crop

    upright = palm_crop(np.array([100, 200, 40, 30, 100, 215, 0, 0, 100, 185]))
    assert (upright.cx, upright.cy, upright.side) == pytest.approx((100, 185, 104))
    assert (upright.up_x, upright.up_y) == pytest.approx((0, -1))
    # Fingers to the image's right: the crop's top points right, shifted that way.
    right = palm_crop(np.array([100, 200, 30, 40, 80, 200, 0, 0, 120, 200]))
    assert (right.cx, right.cy, right.side) == pytest.approx((120, 200, 104))
    assert (right.up_x, right.up_y) == pytest.approx((1, 0))


def test_region_round_trip():
    r = Region(99.5, 49.5, 80.0)  # exactly image pixels 60..139 x 10..89
    assert r.to_image(np.array([[0.5, 0.5, 0.25, 0.5]])) == pytest.approx(
        np.array([[99.5, 49.5, 20.0, 40.0]]))
    image = np.zeros((120, 160, 3), np.uint8)
    image[50, 100] = 255
    patch = r.sample(image, 80)  # side 80 -> 80: pixel for pixel
    assert patch.shape == (80, 80, 3) and patch[40, 40].max() == 255
    assert patch[40, 39].max() == 0 and patch[39, 40].max() == 0


def bare_detector(options=None):
    """A MediapipeDetector with no models loaded, at its first frame: its looks and
    crops need none (`options`: the defaults where None)."""
    from pointing_gesture.detection.mediapipe import MediapipeDetector, MediapipeOptions

    detector = MediapipeDetector.__new__(MediapipeDetector)
    detector.options = MediapipeOptions() if options is None else options
    detector.frame, detector.pending_streak, detector.palm_checker = 0, 0, None
    return detector


def test_mediapipe_without_models_says_how_to_get_them(tmp_path):
    from pointing_gesture.detection.mediapipe import MediapipeDetector, MediapipeOptions

    with pytest.raises(ModelError, match="make models"):
        MediapipeDetector(MediapipeOptions(models_dir=str(tmp_path)))


def test_the_hand_crops_hold_raised_palms_pointing_fists_and_a_fist_under_the_chin():
    """A hand crop wholly holds a palm (half a face size: what the palm model finds)
    raised level with the face a face width beside it (other people's raised hands),
    and one where d435_pointing's pointing fists are (1.3-2.5 beside, 1.2-2.8 below),
    on either side; and a palm's centre under the chin (d435 frame 00044) lies 0.1
    face sizes inside a crop, not on its edge. The crops of 3.8 face sizes at (1.9,
    2.0) began 0.1 below the face's centre and ended on its centre line."""
    from pointing_gesture.boxes import Box

    detector = bare_detector()
    face = Box(320.0, 200.0, 40.0, 40.0)
    crops = detector.person_regions(face)[1]

    def held(dx: float, dy: float, half: float = 0.25) -> bool:
        x, y = face.cx + dx * 40.0, face.cy + dy * 40.0
        return any(abs(x - c.cx) + half * 40.0 <= c.side / 2
                   and abs(y - c.cy) + half * 40.0 <= c.side / 2 for c in crops)

    for side in (-1.0, 1.0):
        assert held(side * 1.0, 0.0)                     # raised, level with the face
        assert held(side * 1.9, 0.0)                     # out to 1.9 beside
        for dx in (1.3, 2.5):
            for dy in (1.2, 2.8):
                assert held(side * dx, dy), (side, dx, dy)
    assert held(0.0, 1.5, half=0.1)                      # under the chin
    assert not held(0.0, -1.0)                           # above the head: no crop


def test_a_hand_not_yet_confirmed_keeps_its_crop_for_a_few_frames():
    """The palm model goes round the hand crops one a frame; a crop holding a hand the
    tracker has seen but not confirmed is looked at again, up to PENDING_LOOKS frames
    in a row, then the round resumes (so a flickering false hand cannot hog it)."""
    from pointing_gesture.boxes import Box, Detection
    from pointing_gesture.detection.mediapipe import (PENDING_LOOKS)

    detector = bare_detector()
    face = Detection(FACE, Box(320.0, 200.0, 40.0, 40.0), 0.9, 1)
    left, right = detector.person_regions(face.box)[1]
    new_hand = Detection(HAND, Box(right.cx, right.cy, 30.0, 30.0), 0.8, 0)
    chosen = []
    for _ in range(PENDING_LOOKS + 2):
        _, hands = detector.looks(640, 480, [face], [new_hand])
        detector.frame += 1
        chosen.append("right" if hands[0] == right else "left")
    assert chosen[:PENDING_LOOKS] == ["right"] * PENDING_LOOKS
    assert "left" in chosen[PENDING_LOOKS:]
    # Once confirmed (an id), the crops are taken in turn again.
    born = Detection(HAND, new_hand.box, 0.8, 7)
    turns = []
    for _ in range(4):
        _, hands = detector.looks(640, 480, [face], [born])
        detector.frame += 1
        turns.append(hands[0])
    assert left in turns and right in turns


def test_interleave_alternates_face_and_hand_looks_while_someone_is_tracked():
    from pointing_gesture.boxes import Box, Detection
    from pointing_gesture.detection.mediapipe import MediapipeOptions

    detector = bare_detector(MediapipeOptions(interleave=True))
    born = Detection(FACE, Box(320.0, 200.0, 40.0, 40.0), 0.9, 1)
    newcomer = Detection(FACE, Box(100.0, 200.0, 40.0, 40.0), 0.9, 0)
    counts = []
    for _ in range(4):
        faces, hands = detector.looks(640, 480, [born])
        detector.frame += 1
        counts.append((len(faces), len(hands)))
    assert counts == [(2, 0), (1, 1), (2, 0), (1, 1)]
    # The hand frames' face look is the scan (newcomers), or the crop of a face not
    # yet confirmed.
    detector.frame = 1
    faces, _ = detector.looks(640, 480, [born])
    assert faces[0] in detector.scan_regions(640, 480)
    faces, hands = detector.looks(640, 480, [born, newcomer])
    assert len(hands) == 1 and len(faces) == 1
    assert faces[0] == detector.person_regions(newcomer.box)[0]   # the newcomer's crop
    # Nobody tracked yet: the full scan, every frame.
    detector.frame = 1
    faces, hands = detector.looks(640, 480, [newcomer])
    assert len(faces) == 2 and len(hands) == 1
    # Off (the default): both every frame.
    detector.options = MediapipeOptions()
    assert [len(r) for r in detector.looks(640, 480, [born])] == [2, 1]


def test_body_interleave_halves_hand_looks_only_while_the_body_stage_has_the_hands():
    from pointing_gesture.boxes import Box, Detection
    from pointing_gesture.detection.mediapipe import MediapipeOptions

    detector = bare_detector()                  # body_interleave: true
    born = Detection(FACE, Box(320.0, 200.0, 40.0, 40.0), 0.9, 1)

    def counts(hands_known):
        detector.frame, detector.pending_streak = 0, 0
        out = []
        for _ in range(4):
            faces, hands = detector.looks(640, 480, [born], hands_known=hands_known)
            detector.frame += 1
            out.append((len(faces), len(hands)))
        return out

    assert counts(True) == [(2, 0), (1, 1), (2, 0), (1, 1)]
    assert counts(False) == [(2, 1)] * 4       # a person without landmarks: every frame
    detector.options = MediapipeOptions(body_interleave=False)
    assert counts(True) == [(2, 1)] * 4


def test_scan_tiles_follow_the_image_size():
    from pointing_gesture.detection.mediapipe import MediapipeOptions

    def regions(width, height, **options):
        detector = bare_detector(MediapipeOptions(**options))
        return detector.scan_regions(width, height)

    assert len(regions(640, 480)) == 1 + 4        # the whole frame and 2x2, as before
    wide = regions(640, 360)                      # 2x2 would be 366 px, over its height
    assert len(wide) == 1 + 9 and max(r.side for r in wide[1:]) <= 360.0
    assert all(r.side <= 240 for r in regions(424, 240)[1:])
    assert len(regions(256, 192)) == 1 + 4        # small images still get 2x2
    big = regions(1280, 720)
    assert len(big) == 1 + 9 and max(r.side for r in big[1:]) <= 512.0
    assert len(regions(1920, 1080)) == 1 + 25
    assert len(regions(1280, 720, tiles=0)) == 1 and len(regions(640, 480, tiles=3)) == 10
    assert MediapipeOptions().tiles_for(640, 0) == 2   # an empty image: max_tile alone
    with pytest.raises(ValueError):
        MediapipeOptions(tiles=-2)


def test_the_scan_with_nobody_tracked_takes_the_whole_frame_and_tiles_in_turn():
    """scan_looks: the whole frame on every frame and scan_looks - 1 tiles in turn,
    all of them within a few frames; images of 2x2 tiles get the whole scan each
    frame; 0: every tile every frame."""
    from pointing_gesture.detection.mediapipe import MediapipeOptions

    def scans(width, height, frames=3, **options):
        detector = bare_detector(MediapipeOptions(**options))
        detector.frame, out = 0, []
        for _ in range(frames):
            faces, hands = detector.looks(width, height, [])
            assert hands == []
            out.append(faces)
            detector.frame += 1
        return out, detector.scan_regions(width, height)

    looks, regions = scans(1280, 720)
    assert [len(f) for f in looks] == [5, 5, 5]
    assert all(f[0] == regions[0] for f in looks)                 # the whole frame
    assert {r for f in looks for r in f} == set(regions)          # all 9 tiles by frame 3
    assert {r for f in looks[:2] for r in f} != set(regions)
    looks, regions = scans(640, 480)
    assert all(f == regions for f in looks) and len(regions) == 5   # the whole scan
    looks, regions = scans(1280, 720, scan_looks=0)
    assert all(f == regions for f in looks) and len(regions) == 10
    with pytest.raises(ValueError):
        MediapipeOptions(scan_looks=1)


@pytest.mark.parametrize("low, high", [(-1.0, 1.0), (0.0, 1.0)])
def test_model_input_is_rgb_nchw_in_the_models_range(low, high):
    patch = np.zeros((4, 6, 3), np.uint8)
    patch[..., 0], patch[..., 1], patch[..., 2] = 0, 51, 255   # B, G, R
    patch[1, 2] = (255, 0, 51)
    x = model_input(patch, low, high)
    assert x.shape == (1, 3, 4, 6) and x.dtype == np.float32
    span = high - low
    assert x[0, :, 0, 0] == pytest.approx([high, low + 0.2 * span, low], abs=1e-6)
    assert x[0, :, 1, 2] == pytest.approx([low + 0.2 * span, low, high], abs=1e-6)


class _FixedModel:
    """A stand-in SSD model: the same boxes (image pixels; `columns` a row: 4, or 10
    with the palm model's three keypoints) wherever it looks."""

    def __init__(self, boxes, columns: int = 4):
        self.boxes = np.array(boxes, float).reshape(-1, columns)

    def run(self, image, region, threshold):
        return self.boxes, np.full(len(self.boxes), 0.9)


def test_newcomer_slot_gives_a_newcomer_beside_a_crowd_the_last_crop():
    """With more faces than `max_people`, the confirmed ones biggest first fill the
    crops and a newcomer gets none; `newcomer_slot` gives the last to the biggest
    face not yet confirmed. With room for all, both keep every face."""
    from pointing_gesture.boxes import Box, Detection
    from pointing_gesture.detection.mediapipe import MediapipeOptions

    detector = bare_detector()
    crowd = [Detection(FACE, Box(100.0 * i, 200.0, 50.0 - i, 50.0 - i), 0.9, i)
             for i in range(1, 5)]
    small_newcomer = Detection(FACE, Box(300.0, 350.0, 20.0, 20.0), 0.7, 0)
    newcomer = Detection(FACE, Box(500.0, 350.0, 30.0, 30.0), 0.8, 0)
    faces = [small_newcomer] + crowd + [newcomer]

    detector.options = MediapipeOptions(max_people=4, newcomer_slot=False)
    assert detector.faces_looked(faces) == crowd
    detector.options = MediapipeOptions(max_people=4, newcomer_slot=True)
    assert detector.faces_looked(faces) == crowd[:3] + [newcomer]
    # Room for everyone: the same faces, confirmed first, either way.
    for slot in (False, True):
        detector.options = MediapipeOptions(max_people=6, newcomer_slot=slot)
        assert detector.faces_looked(faces) == crowd + [newcomer, small_newcomer]
    # A crop already held by a face not yet confirmed: nothing moves.
    detector.options = MediapipeOptions(max_people=4, newcomer_slot=True)
    assert detector.faces_looked(crowd[:3] + [newcomer, small_newcomer]) == \
        crowd[:3] + [newcomer]


def test_a_tracked_face_looked_at_and_not_found_does_not_drop_a_palm_box():
    """The face model takes a raised fist for a face on some frames; when this frame's
    face look finds no face there, the fist's palm box stays. A tracked face this
    frame did not look at still drops palm boxes on it (the palm model's mistake)."""
    from pointing_gesture.boxes import Box, Detection
    from pointing_gesture.detection.mediapipe import MediapipeOptions

    detector = bare_detector(MediapipeOptions(body_interleave=False, face_looks=2))
    face = Detection(FACE, Box(320.0, 150.0, 40.0, 40.0), 0.9, 1)
    fist_face = Detection(FACE, Box(420.0, 200.0, 30.0, 30.0), 0.6, 2)   # a fist
    detector.face = detector.face_crop = _FixedModel([[320.0, 150.0, 40.0, 40.0]])  # the face
    detector.palm = _FixedModel([[420.0, 200.0, 24.0, 24.0]])           # the fist
    image = np.zeros((480, 640, 3), np.uint8)

    def hands_found():
        out = detector.detect(image, [face, fist_face])
        return [d for d in out if d.label == HAND]

    # Frame 0 looks at both faces' crops (face_looks 2: the two tracked faces).
    assert len(detector.looks(640, 480, [face, fist_face])[0]) == 2
    detector.reset()     # the rounds from their start again
    assert len(hands_found()) == 1
    # A frame whose face looks do not include the fist's crop: its track stands.
    detector.options = MediapipeOptions(body_interleave=False, face_looks=1)
    detector.reset()
    looked, _ = detector.looks(640, 480, [face, fist_face])
    assert detector.person_regions(fist_face.box)[0] not in looked
    detector.reset()
    assert hands_found() == []


class _RegionLog(_FixedModel):
    """A stand-in SSD model that finds nothing and keeps the regions it was run on."""

    def __init__(self):
        super().__init__([])
        self.regions = []

    def run(self, image, region, threshold):
        self.regions.append(region)
        return super().run(image, region, threshold)


def test_the_crop_around_a_tracked_face_goes_to_face_crop_model_and_the_scan_to_face_model():
    """The crop around each tracked face (4 face sizes) is looked at by the crop's
    face model (`face_crop_model`) and the scans for newcomers by `face_model`."""
    from pointing_gesture.boxes import Box, Detection
    from pointing_gesture.detection.mediapipe import MediapipeOptions

    detector = bare_detector(MediapipeOptions(body_interleave=False))
    detector.face, detector.face_crop, detector.palm = _RegionLog(), _RegionLog(), _RegionLog()
    face = Detection(FACE, Box(320.0, 150.0, 40.0, 40.0), 0.9, 1)
    image = np.zeros((480, 640, 3), np.uint8)
    for _ in range(3):   # face_looks 2 a frame, in turn: the crop, the scan, ...
        detector.detect(image, [face])
    crop = detector.person_regions(face.box)[0]
    assert detector.face_crop.regions and all(r == crop for r in detector.face_crop.regions)
    scans = detector.scan_regions(640, 480)
    assert detector.face.regions and all(r in scans for r in detector.face.regions)
    assert len(detector.face.regions) + len(detector.face_crop.regions) == 6
    assert len(detector.palm.regions) == 3
    # Nobody tracked: the scan alone, all of it with face_model.
    detector.face.regions, detector.face_crop.regions = [], []
    detector.detect(image, [])
    assert detector.face_crop.regions == [] and detector.face.regions == scans


def test_three_face_looks_give_two_tracked_faces_and_the_scan_a_look_every_frame():
    """`face_looks` 3: with two faces tracked, both crops and the scan's next region
    each frame (the scan going round its regions); with one, its crop and the scan
    (two to go round); with two looks (the default), a frame in three leaves each out."""
    from pointing_gesture.boxes import Box, Detection
    from pointing_gesture.detection.mediapipe import MediapipeOptions

    assert MediapipeOptions().face_looks == 2
    detector = bare_detector()
    faces = [Detection(FACE, Box(200.0, 200.0, 40.0, 40.0), 0.9, 1),
             Detection(FACE, Box(450.0, 200.0, 40.0, 40.0), 0.9, 2)]
    crops = [detector.person_regions(f.box)[0] for f in faces]

    def looked(faces, **options):
        detector.options = MediapipeOptions(body_interleave=False, **options)
        detector.frame, detector.pending_streak = 0, 0
        scans = detector.scan_regions(640, 480)
        out = []
        for _ in range(6):
            regions, _ = detector.looks(640, 480, faces)
            detector.frame += 1
            out.append((sum(c in regions for c in crops), [scans.index(r) for r in regions
                                                           if r in scans]))
        return out

    three = looked(faces, face_looks=3)
    assert [n for n, _ in three] == [2] * 6 and all(len(s) == 1 for _, s in three)
    # The scan going round its regions (640x480: the whole frame and 2x2 tiles).
    assert {s[0] for _, s in three} == set(range(len(detector.scan_regions(640, 480))))
    assert [n for n, _ in looked(faces[:1], face_looks=3)] == [1] * 6
    two = looked(faces)
    assert sorted(n for n, _ in two) == [1, 1, 1, 1, 2, 2]


class _FixedChecker:
    """A stand-in hand landmark model: the same presence wherever it looks; counts its
    runs."""

    def __init__(self, presence):
        self.presence, self.runs = presence, 0

    def landmarks(self, image, crop):
        self.runs += 1
        return type("HandLandmarks", (), {"presence": self.presence})()


def test_palm_check_asks_the_hand_landmark_model_of_palm_boxes_only():
    """is_hand: a palm box of the last frame is a hand if the hand landmark model sees
    one in it (presence at least palm_presence); any other box, or palm_check off,
    without a look."""
    from pointing_gesture.boxes import Box, Detection
    from pointing_gesture.detection.mediapipe import MediapipeOptions

    detector = bare_detector(MediapipeOptions(body_interleave=False, palm_check=True,
                                              palm_presence=0.5))
    face = Detection(FACE, Box(320.0, 150.0, 40.0, 40.0), 0.9, 1)
    detector.face = detector.face_crop = _FixedModel([[320.0, 150.0, 40.0, 40.0]])
    palm = [[420.0, 200.0, 24.0, 24.0, 420.0, 210.0, 0.0, 0.0, 420.0, 190.0]]
    detector.palm = _FixedModel(palm, columns=10)
    image = np.zeros((480, 640, 3), np.uint8)
    for presence, is_hand in ((0.2, False), (0.9, True)):
        detector.palm_checker = _FixedChecker(presence)
        hand, = [d for d in detector.detect(image, [face]) if d.label == HAND]
        assert detector.is_hand(hand) is is_hand and detector.palm_checker.runs == 1
        assert detector.is_hand(Detection(HAND, Box(100, 100, 30, 30))) is True  # not a palm box
        assert detector.palm_checker.runs == 1
    detector.palm_checker = None                           # palm_check off
    hand, = [d for d in detector.detect(image, [face]) if d.label == HAND]
    assert detector.is_hand(hand) is True
    with pytest.raises(ValueError):
        MediapipeOptions(palm_presence=1.5)


def test_quick_palm_presence_is_sure_of_a_palm_box_the_check_sees_plainly():
    """is_sure_hand: with quick_palm_presence, a palm box of the last frame whose
    palm check presence is at least it (one look a box a frame, shared with
    is_hand); off (0), or any other box, never sure and no look."""
    from pointing_gesture.boxes import Box, Detection
    from pointing_gesture.detection.mediapipe import MediapipeOptions

    face = Detection(FACE, Box(320.0, 150.0, 40.0, 40.0), 0.9, 1)
    palm = [[420.0, 200.0, 24.0, 24.0, 420.0, 210.0, 0.0, 0.0, 420.0, 190.0]]
    image = np.zeros((480, 640, 3), np.uint8)
    for quick, presence, sure in ((0.8, 0.9, True), (0.8, 0.5, False), (0.0, 0.99, False)):
        detector = bare_detector(MediapipeOptions(body_interleave=False, palm_check=True,
                                                  quick_palm_presence=quick))
        detector.face = detector.face_crop = _FixedModel([[320.0, 150.0, 40.0, 40.0]])
        detector.palm = _FixedModel(palm, columns=10)
        detector.palm_checker = _FixedChecker(presence)
        hand, = [d for d in detector.detect(image, [face]) if d.label == HAND]
        assert detector.is_sure_hand(hand) is sure
        assert detector.is_hand(hand) is True
        assert detector.palm_checker.runs == 1
        assert detector.is_sure_hand(Detection(HAND, Box(100, 100, 30, 30))) is False
        detector.detect(image, [face])          # a new frame: a new look
        detector.is_hand(hand)
        assert detector.palm_checker.runs == 2
    with pytest.raises(ValueError):
        MediapipeOptions(quick_palm_presence=1.2)


def test_tracker_asks_vet_before_a_birth_and_again_while_it_says_no():
    from pointing_gesture.boxes import Box, Detection
    from pointing_gesture.tracking import TrackerBank, TrackerOptions

    asked = []

    def vet(detection):
        asked.append(detection)
        return detection.score > 0.5

    hand = Detection(HAND, Box(100.0, 100.0, 30.0, 30.0), 0.9)
    knee = Detection(HAND, Box(300.0, 300.0, 30.0, 30.0), 0.4)
    bank = TrackerBank(TrackerOptions(min_hits=3, hand_min_hits=0))
    outs = [bank.update([hand, knee], i / 30.0, vet) for i in range(7)]
    assert [len(o) for o in outs] == [0, 0, 1, 1, 1, 1, 1]   # the hand, born on frame 3
    assert all(o[0].box.cx == pytest.approx(100.0) for o in outs[2:])
    # Asked of each at its third frame, and of the knee at each frame after (it stays
    # unborn); never of a born track.
    assert [d.score for d in asked] == [0.9] + [0.4] * 5
    # A track waiting, not matched this frame, is not asked (its detection is old).
    bank.update([hand], 7 / 30.0, vet)
    assert len(asked) == 6
    assert TrackerBank().update([knee], 0.0, vet) == []


