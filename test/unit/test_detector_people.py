"""The default detector (face, palm and body stage) on other people (test/data/people:
photos from Apache-2.0 repositories; test/data/hagrid: forty people with a hand
raised; boxes drawn by hand, each set split into tuning and held-out photos; the
floors are measured on held-out ones), each mirrored and not, on 1280x720, 640x480
and 640x360 canvases at the face sizes of 1.5-5.5 m.
The floors are what it reaches (bench/bench_detector.py prints the whole table against
issue 9's targets, which are not all met)."""
import os

import cv2
import numpy as np
import pytest

from conftest import REPO

pytest.importorskip("onnxruntime")
pytest.importorskip("filterpy")
from pointing_gesture.detection.base import Detector  # noqa: E402
from pointing_gesture.detection.body import BodyOptions, BodyTracker  # noqa: E402
from pointing_gesture.boxes import FACE, HAND, Box, Detection  # noqa: E402
from pointing_gesture.detection.evaluation import (  # noqa: E402
    CANVASES, LARGEST_ENLARGEMENT, LOOKS, MISSES, PEOPLE_DISTANCES, REPORT_ONLY, PeopleRecall,
    acquisition_table, degrade, evaluate_people, evaluate_side_by_side, false_boxes,
    first_found, hand_height, load_people, not_side_by_side, place, placeable,
    placement_scale, resting_before, score_stream, side_by_side, why_missed, within)
from pointing_gesture.detection.mediapipe import MediapipeDetector, MediapipeOptions  # noqa: E402

MODELS = os.path.join(REPO, ".models")
PEOPLE = os.path.join(REPO, "test", "data", "people")
HAGRID = os.path.join(REPO, "test", "data", "hagrid")
HAGRID_SAMPLES = os.path.join(REPO, "test", "data", "hagrid_samples")
HAGRID_EXAMPLE = os.path.join(REPO, "test", "data", "hagrid_example")
# The first three held-out photos, on which the floors below were measured.
FIRST = ("arms_out_beach.jpg", "seated_street.jpg", "three_people.jpg")


def test_the_photos_and_their_boxes_place_onto_canvases():
    people = load_people(PEOPLE)
    assert len(people) == 15
    assert len(load_people(PEOPLE, "held-out")) == 9
    assert set(load_people(PEOPLE, "tuning")) == {
        "boy_doughnut.jpg", "frisbee.jpg", "multi_skiing.jpg", "soccer.png",
        "tennis_standing.jpg", "two_on_bench.jpg"}
    with pytest.raises(ValueError):
        load_people(PEOPLE, "test")
    image, boxes = people["three_people.jpg"]
    placed, truth = place(image, boxes, "640x480", 2.5, mirror=True)
    assert placed.shape == (480, 640, 3)
    # Faces as large as a 0.21 m face 2.5 m from a D435 at 640x480 (fx 615).
    for face in truth["faces"]:
        assert face.height == pytest.approx(615.0 * 0.21 / 2.5, rel=0.25)
    assert len(truth["faces"]) == 3 and len(truth["hands"]) == 2


def test_the_forty_hagrid_people_split_as_declared_with_boxes_on_their_photos():
    people = load_people(HAGRID)
    assert len(people) == 40
    tuning, held_out = load_people(HAGRID, "tuning"), load_people(HAGRID, "held-out")
    assert len(tuning) == len(held_out) == 20 and not set(tuning) & set(held_out)
    # The rule fixed before labelling: in each folder, by file name, alternately.
    for folder in ("call", "four", "none", "rock"):
        names = sorted(n for n in people if n.startswith(folder + "/"))
        assert len(names) == 10
        assert [n in tuning for n in names] == [True, False] * 5
    for name, (image, boxes) in people.items():
        h, w = image.shape[:2]
        assert len(boxes["faces"]) == 1, name   # one person each
        for box in boxes["faces"] + boxes["hands"] + boxes["ignore"]:
            assert 0 <= box.cx - box.width / 2 and box.cx + box.width / 2 <= w, name
            assert 0 <= box.cy - box.height / 2 and box.cy + box.height / 2 <= h, name
        # The raised hand (the highest; one is half behind the head, ignored) is
        # beside the face, not across the room.
        raised = min(boxes["hands"] + boxes["ignore"], key=lambda b: b.cy)
        face = boxes["faces"][0]
        assert abs(raised.cy - face.cy) < 2.0 * face.height, name


def test_the_28_photos_of_the_hagrid_collage_are_cut_out_with_their_boxes_all_tuning():
    people = load_people(HAGRID_SAMPLES)
    assert len(people) == 28 and set(load_people(HAGRID_SAMPLES, "tuning")) == set(people)
    assert load_people(HAGRID_SAMPLES, "held-out") == {}
    collage = cv2.imread(os.path.join(HAGRID_SAMPLES, "hagrid_samples.jpg"))
    image, boxes = people["r0c1"]   # its region: [741, 6, 1046, 417]
    assert image.shape == (411, 305, 3)
    assert np.array_equal(image, collage[6:417, 741:1046])
    for name, (image, boxes) in people.items():
        h, w = image.shape[:2]
        assert len(boxes["faces"]) == 1 and boxes["hands"], name
        for box in boxes["faces"] + boxes["hands"] + boxes["ignore"]:
            assert 0 <= box.cx - box.width / 2 and box.cx + box.width / 2 <= w, name
            assert 0 <= box.cy - box.height / 2 and box.cy + box.height / 2 <= h, name
    # In the lowest band (more than 3 face heights below the face): three hands hanging
    # at the side and one on a desk.
    lower = [n for n, (_, b) in people.items() for hand in b["hands"]
             if hand_height(hand, b["faces"]) == "lower"]
    assert sorted(lower) == ["r0c0", "r1c1", "r2c2", "r3c5"]


def test_the_44_small_photos_of_the_hagrid_example_are_its_squares_all_held_out():
    people = load_people(HAGRID_EXAMPLE)
    assert len(people) == 44 and set(load_people(HAGRID_EXAMPLE, "held-out")) == set(people)
    assert load_people(HAGRID_EXAMPLE, "tuning") == {}
    collage = cv2.imread(os.path.join(HAGRID_EXAMPLE, "example.jpeg"))
    assert collage.shape == (640, 1280, 3)   # 10 x 5 photos of 128 px, no lines between
    image, _ = people["r2c3"]
    assert np.array_equal(image, collage[256:384, 384:512])
    # The six left out (no face to place by) are the labels' closing comments.
    with open(os.path.join(HAGRID_EXAMPLE, "labels.yaml")) as f:
        left_out = [line.split(":")[0][2:] for line in f if line.startswith("# r")]
    assert len(left_out) == 6 and not set(left_out) & set(people)
    assert set(left_out) | set(people) == {"r%dc%d" % (r, c) for r in range(5)
                                           for c in range(10)}
    for name, (image, boxes) in people.items():
        assert image.shape == (128, 128, 3), name
        assert len(boxes["faces"]) == 1, name
        for box in boxes["faces"] + boxes["hands"] + boxes["ignore"]:
            assert 0 <= box.cx - box.width / 2 and box.cx + box.width / 2 <= 128, name
            assert 0 <= box.cy - box.height / 2 and box.cy + box.height / 2 <= 128, name
    assert sum(len(b["hands"]) for _, b in people.values()) == 48


def test_small_photos_are_placed_only_where_enlarged_no_more_than_their_limit():
    people = load_people(HAGRID_EXAMPLE)
    largest = LARGEST_ENLARGEMENT["hagrid_example"]
    # r0c4's face is 12 px: at 640x480 a 0.21 m face is 23 px at 5.5 m, 86 px at 1.5 m.
    boxes = people["r0c4"][1]
    assert placement_scale(boxes, "640x480", 5.5) == pytest.approx(615 * 0.21 / 5.5 / 12)
    assert placeable(boxes, "640x480", 5.5, largest)
    assert not placeable(boxes, "640x480", 1.5, largest)
    assert placeable(boxes, "640x480", 1.5, None)
    # The photos evaluate_people shows are the placeable ones, each mirrored and not.
    for canvas, distance in (("640x480", 1.5), ("1280x720", 3.5), ("640x360", 5.5)):
        detector = Seen()
        r = evaluate_people(detector, None, people, canvas, distance, frames=1,
                            largest_enlargement=largest)
        fits = [n for n, (_, b) in people.items() if placeable(b, canvas, distance, largest)]
        assert r.frames == 2 * len(fits) == len(detector.images), (canvas, distance)
        assert 0 < len(fits) < len(people) or distance == 5.5
        assert r.faces == 2 * len(fits)   # one face a photo, mirrored and not
    # The other sets are placed everywhere and set side by side; this one is not.
    assert set(LARGEST_ENLARGEMENT) == {"hagrid_example"}
    assert not_side_by_side("people") is None and not_side_by_side("hagrid") is None
    assert "at most 2x" in not_side_by_side("hagrid_example")


def test_the_benches_place_the_small_photos_one_at_a_time_where_they_fit(monkeypatch,
                                                                          capsys):
    import sys
    sys.path.insert(0, os.path.join(REPO, "bench"))
    import bench_detector
    import bench_people_topics

    people = load_people(HAGRID_EXAMPLE)
    largest = LARGEST_ENLARGEMENT["hagrid_example"]
    played = bench_people_topics.streams(people, ["640x480"], False, largest)
    assert len(played) == 2 * sum(placeable(b, "640x480", d, largest)
                                  for _, b in people.values() for d in PEOPLE_DISTANCES)
    asked = []

    def fake_evaluate(detector, body, people, canvas, distance, frames=15,
                      look="as photographed", largest_enlargement=None):
        asked.append(largest_enlargement)
        return PeopleRecall(faces=1, faces_found=1, frames=2)

    monkeypatch.setattr(bench_detector, "evaluate_people", fake_evaluate)
    bench_detector.people_table(None, object(), "hagrid_example", "held-out", ["640x480"],
                                default_only=True)
    assert asked == [largest] * len(PEOPLE_DISTANCES)
    out = capsys.readouterr().out
    assert "where enlarged at most 2x" in out
    assert "| 640x480 | 5.5 m | face + palm + body (default) | 100 % |" in out
    assert out.count(" | 2 |\n") == len(PEOPLE_DISTANCES)   # the streams column
    # Not set side by side: the composites would enlarge each photo to its distance.
    assert bench_detector.composite_people("hagrid_example", "held-out")[1] == 0
    assert "not side by side" in capsys.readouterr().out
    for asked in ("--side-by-side", "--arrival"):   # refused before any node starts
        monkeypatch.setattr(sys, "argv", ["bench_people_topics.py", "--people-set",
                                          "hagrid_example", asked])
        assert bench_people_topics.main() == 1
        assert "not side by side" in capsys.readouterr().out


def test_the_report_only_set_is_refused_to_a_run_with_options_not_the_defaults(
        monkeypatch, capsys):
    """hagrid_example reports the defaults and never judges a choice: an A/B run
    (--detector, --body) is refused it by name and leaves it out of all sets."""
    import sys
    sys.path.insert(0, os.path.join(REPO, "bench"))
    import bench_detector
    import bench_people_topics

    assert "hagrid_example" in REPORT_ONLY
    for argv in (["bench_people_topics.py", "--people-set", "hagrid_example",
                  "--detector", "palm_check=false"],):
        monkeypatch.setattr(sys, "argv", argv)
        with pytest.raises(SystemExit):
            bench_people_topics.main()
        assert "report only" in capsys.readouterr().err
    for option in (["--detector", "palm_check=false"], ["--body", "hand_check=false"]):
        monkeypatch.setattr(sys, "argv", ["bench_detector.py", "--people-only",
                                          "--people-set", "hagrid_example"] + option)
        with pytest.raises(SystemExit):
            bench_detector.main()
        assert "report only" in capsys.readouterr().err
    # Every set asked, with an option: the report-only one left out, and said so.
    tables = []
    monkeypatch.setattr(bench_detector, "people_table",
                        lambda detector, body, people_set, *a: tables.append(people_set))
    monkeypatch.setattr(bench_detector, "MediapipeDetector", lambda options: None)
    monkeypatch.setattr(bench_detector, "BodyTracker", lambda options, models: None)
    monkeypatch.setattr(sys, "argv", ["bench_detector.py", "--people-only", "--split",
                                      "held-out", "--detector", "palm_check=false"])
    assert bench_detector.main() == 0
    assert "hagrid_example" not in tables and set(tables) == {"people", "hagrid",
                                                                "hagrid_samples"}
    assert "left out" in capsys.readouterr().out
    monkeypatch.setattr(sys, "argv", ["bench_detector.py", "--people-only", "--split",
                                      "held-out"])
    tables.clear()
    assert bench_detector.main() == 0 and "hagrid_example" in tables   # the defaults


def test_a_region_outside_its_image_is_refused(tmp_path):
    cv2.imwrite(str(tmp_path / "collage.png"), np.zeros((40, 60, 3), np.uint8))
    (tmp_path / "labels.yaml").write_text(
        "a:\n  image: collage.png\n  region: [0, 0, 61, 40]\n  split: tuning\n"
        "  faces: []\n  hands: []\n")
    with pytest.raises(ValueError, match="not inside"):
        load_people(str(tmp_path))


def test_hands_are_banded_by_height_below_the_nearest_face_and_bands_add_up():
    faces = [Box(100.0, 100.0, 40.0, 40.0), Box(400.0, 300.0, 20.0, 20.0)]
    assert hand_height(Box(140.0, 110.0, 30.0, 30.0), faces) == "by the face"
    assert hand_height(Box(130.0, 180.0, 30.0, 30.0), faces) == "chest to waist"  # 2 below
    assert hand_height(Box(110.0, 240.0, 30.0, 30.0), faces) == "lower"           # 3.5
    # Measured from the nearest face, in its own face heights: 1.5 below the small one.
    assert hand_height(Box(400.0, 330.0, 10.0, 10.0), faces) == "chest to waist"
    total = PeopleRecall()
    total.add(PeopleRecall(hands=2, by_height={"by the face": [2, 1, 1]}))
    total.add(PeopleRecall(hands=3, by_height={"by the face": [1, 1, 0], "lower": [2, 0, 0]}))
    assert total.hands == 5 and total.by_height == {"by the face": [3, 2, 1], "lower": [2, 0, 0]}
    assert total.height_row("by the face")["hand_recall"] == pytest.approx(2 / 3)
    assert total.height_row("chest to waist") == {"hands": 0, "hand_recall": 0.0,
                                                  "hand_within_6": 0.0}


def test_a_missed_hand_is_put_down_to_its_first_cause_and_causes_add_up():
    from pointing_gesture.detection.landmarks import LANDMARK, BodyLandmarks, RotatedSquare

    hand = Box(200.0, 200.0, 40.0, 40.0)
    points = np.zeros((33, 2))
    visibility = np.zeros(33)
    for name in ("left_wrist", "left_index", "left_pinky"):
        points[LANDMARK[name]] = (230.0, 210.0)      # 0.75 hand sizes off: near
        visibility[LANDMARK[name]] = 1.0
    body = BodyLandmarks(points, np.zeros(33), visibility, np.ones(33), 1.0,
                         RotatedSquare(200.0, 300.0, 400.0))
    options = BodyOptions()
    off = Detection(HAND, Box(245.0, 200.0, 40.0, 40.0), 0.9, 1)   # near, off the box
    face = Detection(FACE, Box(200.0, 200.0, 40.0, 40.0), 0.9, 2)  # a face is no hand box
    assert why_missed(hand, [off], [body], options) == MISSES[0]
    assert why_missed(hand, [face], [body], options) == MISSES[1]
    hidden = BodyLandmarks(points, np.zeros(33), np.zeros(33), np.ones(33), 1.0, body.crop)
    assert why_missed(hand, [face], [hidden], options) == MISSES[2]   # wrist not visible
    # The nose is the person's: on the nearest drawn face, the body is its own.
    points[LANDMARK["nose"]] = (205.0, 95.0)
    own_face, other_face = Box(200.0, 100.0, 40.0, 40.0), Box(420.0, 100.0, 40.0, 40.0)
    assert why_missed(hand, [face], [hidden], options, [own_face, other_face]) == MISSES[2]
    points[LANDMARK["nose"]] = (415.0, 105.0)                        # the other person's
    assert why_missed(hand, [face], [hidden], options, [own_face, other_face]) == MISSES[3]
    assert why_missed(hand, [face], [hidden], options) == MISSES[2]   # no faces drawn
    far = Detection(HAND, Box(260.0, 200.0, 40.0, 40.0), 0.9, 1)     # 1.5 hand sizes off
    assert why_missed(hand, [far], [], options, [own_face]) == MISSES[4]
    total = PeopleRecall()
    total.add(PeopleRecall(missed={MISSES[0]: 2}))
    total.add(PeopleRecall(missed={MISSES[0]: 1, MISSES[4]: 4}))
    assert total.missed == {MISSES[0]: 3, MISSES[4]: 4}


def test_the_looks_dim_and_blur_as_their_constants_say_and_leave_the_photo_alone():
    grey = np.full((90, 120, 3), 120, np.uint8)
    assert degrade(grey, "as photographed", 910.0) is grey
    dim = degrade(grey, "dim", 910.0, seed=1)
    # A third of the light with 2 grey levels of read noise, then a gain of 3: as
    # bright as before, in steps of 3, the noise 6 levels.
    assert dim.dtype == np.uint8 and abs(dim.mean() - 120) < 1.0
    assert np.all(dim % 3 == 0) and 5.0 < dim.astype(float).std() < 7.0
    assert np.array_equal(dim, degrade(grey, "dim", 910.0, seed=1))
    assert not np.array_equal(dim, degrade(grey, "dim", 910.0, seed=2))
    # Motion blur: a vertical line spread sideways only, as far as the image turns in
    # 33 ms at 1/3 rad/s.
    line = np.zeros((40, 100, 3), np.uint8)
    line[:, 50] = 255
    for canvas, length in (("1280x720", 10), ("640x480", 7), ("640x360", 5)):
        blurred = degrade(line, "motion blur", CANVASES[canvas][2])
        lit = np.flatnonzero(blurred[20, :, 0])
        assert len(lit) == length, (canvas, lit)
        assert np.all(blurred[0] == blurred[39])                 # nothing moved vertically
        assert abs(int(blurred[20, :, 0].astype(int).sum()) - 255) <= length
    with pytest.raises(ValueError):
        degrade(grey, "fog", 910.0)


class Seen(Detector):
    """A detector that finds nothing and keeps each image it was shown."""

    def __init__(self):
        self.images = []

    def detect(self, image, hints=(), hands_known=False):
        self.images.append(image)
        return []


def test_evaluate_people_shows_the_detector_the_photos_in_the_look_asked():
    people = {k: v for k, v in load_people(PEOPLE, "held-out").items() if k in FIRST[:1]}
    shown = {}
    for look in ("as photographed", "dim", "motion blur"):
        detector = Seen()
        r = evaluate_people(detector, None, people, "640x480", 3.5, frames=2, look=look)
        assert r.frames == 2 and r.faces_found == 0 and len(detector.images) == 4
        shown[look] = detector.images[0]
    placed, _ = place(*people[FIRST[0]], "640x480", 3.5, False)
    assert np.array_equal(shown["as photographed"], placed)
    assert np.array_equal(shown["dim"], degrade(placed, "dim", 615.0, seed=0))
    assert np.array_equal(shown["motion blur"], degrade(placed, "motion blur", 615.0))


def test_photos_side_by_side_are_the_middles_of_their_placings_with_their_boxes():
    tuning = load_people(PEOPLE, "tuning")
    photos = [tuning[n] for n in ("boy_doughnut.jpg", "frisbee.jpg", "tennis_standing.jpg")]
    image, truth = side_by_side(photos, "1280x720", 3.5, mirror=True)
    assert image.shape == (720, 1280, 3)
    share, x0 = 1280 // 3, (1280 - 1280 // 3) // 2
    kept = {"faces": 0, "hands": 0}
    for slot, (photo, boxes) in enumerate(photos):
        placed, inside = place(photo, boxes, "1280x720", 3.5, mirror=True)
        assert np.array_equal(image[:, slot * share:(slot + 1) * share],
                              placed[:, x0:x0 + share])
        for key in kept:
            kept[key] += sum(x0 <= b.cx < x0 + share for b in inside[key])
            # Each box kept lies where its placing's share went, moved with it.
            moved = [Box(b.cx + slot * share - x0, b.cy, b.width, b.height)
                     for b in inside[key] if x0 <= b.cx < x0 + share]
            assert all(m in truth[key] for m in moved)
    assert len(truth["faces"]) == kept["faces"] == 3 and len(truth["hands"]) == kept["hands"]
    for key in ("faces", "hands"):
        slots = [int(b.cx // share) for b in truth[key]]
        assert all(0 <= s < 3 for s in slots)
    # A box whose centre leaves its share but still shows is ignored, not to be found.
    # (A face in the middle, hands at both edges: placed at 5.5 m on 640x480, x0.47,
    # the hands' centres land 2-3 px outside the middle 213 px, their sides inside.)
    wide = ({"faces": [Box.from_corners(240, 100, 260, 150)],
             "hands": [Box.from_corners(0, 120, 40, 150), Box.from_corners(460, 120, 500, 150)],
             "ignore": []})
    blank = np.full((300, 500, 3), 128, np.uint8)
    _, cut = side_by_side([(blank, wide)] * 3, "640x480", 5.5, mirror=False)
    assert len(cut["faces"]) == 3 and not cut["hands"] and len(cut["ignore"]) == 6


def test_evaluate_side_by_side_plays_each_composite_mirrored_and_not():
    people = load_people(PEOPLE, "tuning")          # 6 photos: two composites of three
    detector = Seen()
    r = evaluate_side_by_side(detector, None, people, "640x360", 4.5, frames=2)
    assert r.frames == 4 and len(detector.images) == 8 and r.faces_found == 0
    names = sorted(people)
    first, _ = side_by_side([people[n] for n in names[:3]], "640x360", 4.5, mirror=False)
    assert np.array_equal(detector.images[0], first)
    faces = sum(len(side_by_side([people[n] for n in names[i:i + 3]], "640x360", 4.5, m)[1]
                    ["faces"]) for i in (0, 3) for m in (False, True))
    assert r.faces == faces

def test_the_bench_people_table_plays_only_the_canvases_and_stages_asked(monkeypatch,
                                                                          capsys):
    """bench_detector.py --people-canvas: the people table's cells, looks and 'all'
    rows are of the canvases asked only (a judge of a choice that changes one canvas
    runs that one); --default-only: the default stages as photographed only."""
    import sys
    sys.path.insert(0, os.path.join(REPO, "bench"))
    import bench_detector

    played = []

    def fake_evaluate(detector, body, people, canvas, distance, frames=15,
                      look="as photographed", largest_enlargement=None):
        assert largest_enlargement is None   # these sets are placed at every distance
        played.append((canvas, look, body is None))
        return PeopleRecall(faces=1, faces_found=1, hands=2, hands_found=1, frames=1)

    monkeypatch.setattr(bench_detector, "evaluate_people", fake_evaluate)
    one_photo = {"a.jpg": (None, {"faces": [], "hands": [], "ignore": []})}
    monkeypatch.setattr(bench_detector, "load_people", lambda folder, split: {})
    bench_detector.people_table(None, object(), "hagrid_samples", "held-out")
    assert played == [] and "test/data/hagrid_samples has no held-out photos" in (
        capsys.readouterr().out)                  # a split with no photos plays nothing
    monkeypatch.setattr(bench_detector, "load_people", lambda folder, split: one_photo)
    bench_detector.people_table(None, object(), "people", "tuning", ["640x480"])
    assert {canvas for canvas, _, _ in played} == {"640x480"}
    assert len(played) == len(PEOPLE_DISTANCES) * (2 + len(LOOKS) - 1), played
    out = capsys.readouterr().out
    rows = [line for line in out.splitlines() if line.startswith("| ")]
    assert not any(line.startswith(("| 1280x720", "| 640x360")) for line in rows)
    assert any(line.startswith("| 640x480") for line in rows)
    # The counts of all cells, for judges: 5 cells of 1 face, 2 hands, 1 found, 1 frame.
    assert ("- face + palm + body (default): faces 5 of 5 (0 within 10 frames), hands 5 of "
            "10 (0 within 6 frames), false hands 0 and false faces 0 in 5 frames") in out
    played.clear()
    bench_detector.people_table(None, object(), "people", "tuning")
    assert {canvas for canvas, _, _ in played} == set(CANVASES)
    played.clear()   # --default-only: the body stage as photographed, nothing else
    bench_detector.people_table(None, object(), "people", "tuning", default_only=True)
    assert len(played) == len(CANVASES) * len(PEOPLE_DISTANCES), played
    assert {(look, no_body) for _, look, no_body in played} == {(LOOKS[0], False)}



def test_the_bench_side_by_side_table_plays_each_cell_or_says_too_few(monkeypatch, capsys):
    import sys
    sys.path.insert(0, os.path.join(REPO, "bench"))
    import bench_detector

    played = []

    def fake_evaluate(detector, body, people, canvas, distance):
        played.append((canvas, distance))
        return PeopleRecall(faces=3, faces_found=3, hands=4, hands_found=3, frames=2)

    monkeypatch.setattr(bench_detector, "evaluate_side_by_side", fake_evaluate)
    two = {n: (None, {}) for n in ("a.jpg", "b.jpg")}
    monkeypatch.setattr(bench_detector, "load_people", lambda folder, split: two)
    bench_detector.side_by_side_table(None, object(), "people", "held-out")
    assert played == [] and "too few held-out photos to set 3 side by side" in (
        capsys.readouterr().out)
    three = dict(two, **{"c.jpg": (None, {})})
    monkeypatch.setattr(bench_detector, "load_people", lambda folder, split: three)
    bench_detector.side_by_side_table(None, object(), "people", "tuning", ["640x360"])
    assert played == [("640x360", d) for d in PEOPLE_DISTANCES]
    out = capsys.readouterr().out
    assert "3 side by side in each of 1 images" in out
    assert ("counts, all cells: faces 15 of 15 (0 within 10 frames), hands 15 of 20 (0 "
            "within 6 frames), false hands 0 and false faces 0 in 10 frames") in out


def test_the_topics_bench_streams_photos_alone_or_side_by_side_as_in_process():
    import sys
    sys.path.insert(0, os.path.join(REPO, "bench"))
    import bench_people_topics

    people = load_people(PEOPLE, "tuning")           # 6 photos
    alone = bench_people_topics.streams(people, ["640x360"])
    assert len(alone) == 6 * 2 * len(PEOPLE_DISTANCES)
    image, boxes = next(iter(people.values()))
    placed, truth = place(image, boxes, "640x360", PEOPLE_DISTANCES[0], False)
    assert alone[0][:2] == ("640x360", PEOPLE_DISTANCES[0])
    assert np.array_equal(alone[0][2], placed) and alone[0][3] == truth
    together = bench_people_topics.streams(people, ["640x360"], together=True)
    assert len(together) == 2 * 2 * len(PEOPLE_DISTANCES)
    first, truth = side_by_side(list(people.values())[3:6], "640x360",
                                PEOPLE_DISTANCES[0], True)
    assert np.array_equal(together[3][2], first) and together[3][3] == truth
    assert bench_people_topics.streams(dict(list(people.items())[:2]), ["640x360"],
                                       together=True) == []

def test_false_boxes_are_of_their_label_on_no_truth_and_off_the_ignored():
    face = Box.from_corners(100, 100, 140, 150)
    ignored = Box.from_corners(300, 300, 400, 400)
    out = [Detection(FACE, Box(120, 125, 40, 50)),      # on the face
           Detection(FACE, Box(200, 125, 40, 50)),      # beside it: false
           Detection(FACE, Box(350, 350, 30, 30)),      # someone ignored
           Detection(HAND, Box(500, 125, 20, 20))]      # a hand, not a face
    assert false_boxes(out, FACE, [face], [ignored]) == 1
    assert false_boxes(out, HAND, [], [ignored]) == 1
    assert false_boxes(out, FACE, [], []) == 3


def test_acquisition_counts_the_first_frame_a_box_is_found_on():
    hand = Box.from_corners(100, 100, 140, 140)
    on, off = [Detection(HAND, Box(120, 120, 30, 30))], [Detection(HAND, Box(300, 120, 30, 30))]
    outputs = [off, [], off, on, [], on]
    assert first_found(hand, outputs, HAND) == 4       # frames count from 1
    assert first_found(hand, outputs, FACE) is None    # the label matters
    assert within(4, 6) and within(6, 6) and not within(7, 6) and not within(None, 6)
    # Found on frame 4 and lost on frame 5 still counts as found within 6 frames.
    assert within(first_found(hand, outputs[:5], HAND), 6)


def test_the_acquisition_curve_counts_each_hand_at_its_first_frame_and_adds_up():
    hand, other = Box.from_corners(100, 100, 140, 140), Box.from_corners(300, 100, 340, 140)
    on, off = [Detection(HAND, Box(120, 120, 30, 30))], [Detection(HAND, Box(500, 120, 30, 30))]
    truth = {"faces": [], "hands": [hand, other], "ignore": []}
    r = score_stream(truth, [off, on, [], on])          # `other` never found
    assert r.hand_first == {2: 1} and r.hands == 2
    assert (r.found_by(1), r.found_by(2), r.found_by(15)) == (0.0, 0.5, 0.5)
    total = PeopleRecall()
    total.add(r)
    total.add(score_stream({"faces": [], "hands": [hand], "ignore": []}, [on]))
    assert total.hand_first == {1: 1, 2: 1} and total.found_by(2) == pytest.approx(2 / 3)
    table = acquisition_table([("all", total)], frames=(1, 2))
    assert table[0] == "| | by frame 1 (0 ms) | by frame 2 (33 ms) |"
    assert table[2] == "| all | 33 % | 67 % |"


def test_the_resting_frame_before_a_pointing_frame_is_the_last_one_before_it():
    labels = {"00000": {"state": "rest"}, "00002": {"state": "rest"},
              "00004": {"state": "transition"}, "00006": {"state": "pointing"},
              "00008": {"state": "rest"}}
    assert resting_before(labels, "00006") == "00002"
    assert resting_before(labels, "00000") is None


@pytest.mark.skipif(not os.path.isfile(os.path.join(MODELS, "pose_landmark_full.onnx")),
                    reason="no converted models: run `make models`")
def test_faces_hands_and_false_hands_on_other_people():
    """Measured: faces 38/40, hands 36/48 (75 %), false hands 0.13 a frame (3 in 24;
    0.08 and 37/48 before the hand check at birth, 0.13 before the palm check); the
    palm model alone finds 22/48 hands. With the hand crops up to the face (1acbcf0):
    faces 38, hands 37, false hands 3."""
    detector = MediapipeDetector(MediapipeOptions(models_dir=MODELS))
    body = BodyTracker(BodyOptions(), MODELS)
    people = {k: v for k, v in load_people(PEOPLE, "held-out").items() if k in FIRST}
    total = PeopleRecall()
    for canvas in ("1280x720", "640x480"):
        for distance in (2.5, 4.5):
            total.add(evaluate_people(detector, body, people, canvas, distance))
    row = total.row()
    assert row["face_recall"] >= 0.95, row
    assert row["hand_recall"] >= 0.75, row
    assert row["false_hands_per_frame"] <= 0.15, row


@pytest.mark.skipif(not os.path.isfile(os.path.join(MODELS, "pose_landmark_full.onnx")),
                    reason="no converted models: run `make models`")
def test_every_held_out_photo_on_every_canvas_and_distance():
    """The README's held-out table, all nine photos, three canvases, 1.5-5.5 m,
    mirrored and not (270 streams): the guard for a choice, as the first three's
    24 frames cannot tell one box from a change. Set before the next choice from the
    defaults of 9130038: faces 339/360 (94 %), hands 341/446 (76 %), 313 within 6
    frames (70 %), false hands 65 and false faces 11 in 270 frames (0.24, 0.04).
    With the fifth session's (the hand check at birth, person tiles): faces 338,
    hands 348 (78 %), 319 within 6 frames (72 %), false hands 37 (0.14), false
    faces 12 (0.04). With the hand crops up to the face (1acbcf0): faces 338, hands
    353 (79 %), 335 within 6 (75 %), false hands 27 (0.10), false faces 13 (0.05).
    With the scan tiles no taller than the image (640x360 3x3; 2026-12-20, another
    host): faces 344 (96 %), hands 349 (78 %), 340 within 6 (76 %), false hands 28
    (0.10), false faces 10 (0.04); the old scan on that host 338, 351, 336, 29, 12."""
    detector = MediapipeDetector(MediapipeOptions(models_dir=MODELS))
    body = BodyTracker(BodyOptions(), MODELS)
    people = load_people(PEOPLE, "held-out")
    total = PeopleRecall()
    for canvas in ("1280x720", "640x480", "640x360"):
        for distance in PEOPLE_DISTANCES:
            total.add(evaluate_people(detector, body, people, canvas, distance))
    row = total.row()
    assert row["frames"] == 270, row
    assert row["face_recall"] >= 0.93, row
    assert row["hand_recall"] >= 0.75, row
    assert row["hand_within_6"] >= 0.69, row
    assert row["false_hands_per_frame"] <= 0.25, row
    assert row["false_faces_per_frame"] <= 0.05, row


@pytest.mark.skipif(not os.path.isfile(os.path.join(MODELS, "pose_landmark_full.onnx")),
                    reason="no converted models: run `make models`")
def test_the_twenty_held_out_hagrid_people():
    """The twenty held-out people of test/data/hagrid, each with a hand raised by the
    face, mirrored and not, at 2.5 m on 640x480 and 4.5 m on 1280x720 (80 streams).
    Measured with the defaults of a448000 (the first to see them; one face box
    redrawn since): faces 80/80, hands 71/100, 66 within 6 frames, 11 false hands in
    80 frames. The floors are two boxes under that (CPUs' float differences flip a
    box or two); issue 9's targets (85 % of hands, 85 % within 6) are not met. With
    the hand crops up to the face (1acbcf0): faces 80, hands 73, 66 within 6, 9 false
    hands; the hands' and false hands' floors were raised to two boxes from those.
    With pose_recheck (2026-12-22, an AMD Zen 3 host where 12 false hands had failed
    it): faces 80, hands 77, 77 within 6, 11 false hands."""
    detector = MediapipeDetector(MediapipeOptions(models_dir=MODELS))
    body = BodyTracker(BodyOptions(), MODELS)
    people = load_people(HAGRID, "held-out")
    total = PeopleRecall()
    for canvas, distance in (("640x480", 2.5), ("1280x720", 4.5)):
        total.add(evaluate_people(detector, body, people, canvas, distance))
    assert (total.frames, total.faces, total.hands) == (80, 80, 100), total
    assert total.faces_found >= 78, total
    assert total.hands_found >= 71, total
    assert total.hands_quick >= 64, total
    assert total.false_hands <= 11, total


def arrival_tracks(**detector_options) -> list:
    """The pipeline's tracks, frame by frame, on someone arriving beside two people
    (tuning photos, 1280x720 at 2.5 m: scan, face and palm looks), the body stage read
    every third frame, with the mediapipe backend's defaults but `detector_options`."""
    from pointing_gesture.detection.evaluation import arrival
    from pointing_gesture.detection.pipeline import DetectionPipeline
    from pointing_gesture.tracking import TrackerBank, TrackerOptions

    tuning = load_people(PEOPLE, "tuning")
    frames, _ = arrival([tuning[n] for n in sorted(tuning)[:3]], "1280x720", 2.5, False,
                        arrive=4, after=8)
    body = BodyTracker(BodyOptions(), MODELS)
    detector = MediapipeDetector(MediapipeOptions(models_dir=MODELS, **detector_options))
    pipeline = DetectionPipeline(detector, TrackerBank(TrackerOptions()), body.options,
                                 body.hand_check)
    bodies, tracks = [], []
    for i, image in enumerate(frames):
        found = pipeline.process(image, i / 30.0, bodies)
        tracks.append(found)
        if i % 3 == 0:
            bodies = body.update(image, i / 30.0, pipeline.faces_seen(),
                                 [d.box for d in found if d.label == HAND])
    assert sum(d.label == FACE for d in tracks[-1]) >= 2
    return tracks


@pytest.mark.skipif(not os.path.isfile(os.path.join(MODELS, "pose_landmark_full.onnx")),
                    reason="no converted models: run `make models`")
def test_the_palm_models_threads_give_the_same_tracks_on_the_shipped_models():
    """`palm_threads` is where the palm model's time goes, not what it finds: one
    thread and two give the same tracks, frame by frame."""
    assert arrival_tracks(palm_threads=1) == arrival_tracks(palm_threads=2)


def test_someone_arriving_is_the_middle_photo_black_until_their_first_frame():
    """evaluation.arrival: the side-by-side composite with the middle photo's share
    black for `arrive` frames, then the composite; the newcomer's boxes are that
    share's."""
    from pointing_gesture.detection.evaluation import arrival

    tuning = load_people(PEOPLE, "tuning")
    photos = [tuning[n] for n in sorted(tuning)[:3]]
    frames, newcomer = arrival(photos, "640x480", 2.5, False, arrive=4, after=3)
    image, truth = side_by_side(photos, "640x480", 2.5, False)
    share = 640 // 3
    assert len(frames) == 7
    assert all(np.array_equal(f, image) for f in frames[4:])
    for f in frames[:4]:
        assert not f[:, share:2 * share].any()
        assert np.array_equal(f[:, :share], image[:, :share])
        assert np.array_equal(f[:, 2 * share:], image[:, 2 * share:])
    for key in ("faces", "hands"):
        assert newcomer[key] == [b for b in truth[key] if share <= b.cx < 2 * share]
    assert newcomer["faces"]


def test_evaluate_arrival_counts_from_the_newcomers_first_frame():
    """A detector that sees the newcomer's face as soon as their share shows: through
    the tracker (three hits before a track is reported) it is found on the 3rd frame
    of the arrival, so by 6, 10, 15 and 30 frames, mirrored and not; no hand at all."""
    from pointing_gesture.detection.evaluation import ARRIVAL_MARKS, arrival, evaluate_arrival

    tuning = load_people(PEOPLE, "tuning")
    people = {n: tuning[n] for n in sorted(tuning)[:3]}
    shown = {}   # the composite once the newcomer is there -> the newcomer's faces
    for mirror in (False, True):
        frames, newcomer = arrival(list(people.values()), "640x360", 3.5, mirror)
        shown[frames[-1].tobytes()] = newcomer

    class SeesNewcomer(Detector):
        def detect(self, image, hints=(), hands_known=False):
            newcomer = shown.get(image.tobytes())
            return [Detection(FACE, b) for b in newcomer["faces"]] if newcomer else []

    r = evaluate_arrival(SeesNewcomer(), None, people, "640x360", 3.5, arrive=5, after=8)
    faces = sum(len(n["faces"]) for n in shown.values())
    assert faces >= 2 and r.faces == faces
    assert r.hands == sum(len(n["hands"]) for n in shown.values())
    assert r.faces_by == {m: faces for m in ARRIVAL_MARKS}
    assert r.hands_by == {m: 0 for m in ARRIVAL_MARKS}
    # Found on the arrival's 3rd frame: not by its 2nd.
    short = evaluate_arrival(SeesNewcomer(), None, people, "640x360", 3.5, arrive=5, after=2)
    assert short.faces_by == {m: 0 for m in ARRIVAL_MARKS}


def test_the_bench_arrival_table_plays_each_cell_and_counts_by_each_mark(monkeypatch,
                                                                          capsys):
    import sys
    sys.path.insert(0, os.path.join(REPO, "bench"))
    import bench_detector
    from pointing_gesture.detection.evaluation import ARRIVAL_MARKS, ArrivalRecall

    played = []

    def fake_evaluate(detector, body, people, canvas, distance, arrive=33, timing=None):
        played.append((canvas, distance, arrive))
        return ArrivalRecall(faces=2, hands=4, faces_by={m: 2 for m in ARRIVAL_MARKS},
                             hands_by={m: int(m >= 10) for m in ARRIVAL_MARKS})

    monkeypatch.setattr(bench_detector, "evaluate_arrival", fake_evaluate)
    three = {n: (None, {}) for n in ("a.jpg", "b.jpg", "c.jpg")}
    monkeypatch.setattr(bench_detector, "load_people", lambda folder, split: three)
    bench_detector.arrival_table(None, object(), "hagrid", "held-out", ["640x480"])
    assert played == [("640x480", d, 33) for d in PEOPLE_DISTANCES]
    out = capsys.readouterr().out
    assert "| all |  | 10 | 100 % | 100 % | 100 % | 100 % | 20 | 0 % | 25 % | 25 % | 25 % |" in out
    assert ("counts, all cells: faces 10 (10 by 6, 10 by 10, 10 by 15, 10 by 30), hands 20 "
            "(0 by 6, 5 by 10, 5 by 15, 5 by 30)") in out
    # Two arrival frames: each cell's streams of both, summed.
    played.clear()
    bench_detector.arrival_table(None, object(), "hagrid", "held-out", ["640x480"],
                                 arrive_frames=[33, 40])
    assert played == [("640x480", d, a) for d in PEOPLE_DISTANCES for a in (33, 40)]
    out = capsys.readouterr().out
    assert "black for 33 or 40 frames" in out
    assert ("counts, all cells: faces 20 (20 by 6, 20 by 10, 20 by 15, 20 by 30), hands 40 "
            "(0 by 6, 10 by 10, 10 by 15, 10 by 30)") in out


def test_node_timing_uses_each_body_run_as_late_as_its_model_calls_take():
    """play_sequence with NodeTiming: runs as RunSchedule asks (each frame, at
    body_rate), one at a time, each on the newest image it was due on; its landmarks
    used from the frame its model calls' time says (2 person-detector runs and a read
    at 35 and 25 ms, 30 + 70 + 25 ms: 4 frames on), not once older than body_max_age;
    the models' methods put back after."""
    from pointing_gesture.detection.base import Detector
    from pointing_gesture.detection.body import BodyOptions
    from pointing_gesture.detection.evaluation import NodeTiming, play_sequence
    from pointing_gesture.detection.landmarks import BodyLandmarks, RotatedSquare

    class Nothing(Detector):
        def detect(self, image, hints=(), hands_known=False):
            return []

    class Model:
        def detect(self, *args):
            return []

        def landmarks(self, *args):
            return None

    class Stage:            # a body stage whose runs call the models as a search does
        def __init__(self):
            self.options = BodyOptions()
            self.detector, self.landmarker, self.hand_check = Model(), Model(), None
            self.runs = []

        def reset(self):
            self.runs = []

        def update(self, image, stamp, faces=(), hands=()):
            self.detector.detect(image)
            self.detector.detect(image)
            self.landmarker.landmarks(image, None)
            self.runs.append(round(stamp * 30))
            # Nothing visible; the crop's centre tells which image it read.
            return [BodyLandmarks(np.zeros((33, 2)), np.zeros(33), np.zeros(33), np.ones(33),
                                  1.0, RotatedSquare(stamp * 30, 0.0, 100.0))]

    assert NodeTiming().frames({}) == 1 and NodeTiming().frames({"person": 1}) == 2
    assert NodeTiming().frames({"person": 2, "landmarks": 1}) == 3
    slow = NodeTiming(person_ms=35.0, landmarks_ms=25.0)      # 4 frames on
    stage = Stage()
    images = [np.zeros((48, 64, 3), np.uint8)] * 16
    used = [round(bodies[0].crop.cx) if bodies else None
            for _, bodies in play_sequence(Nothing(), images, stage, slow)]
    assert used == [None] * 4 + [0] * 4 + [3] * 3 + [None] + [6] * 2 + [None] * 2
    assert stage.runs == [0, 3, 6, 10]      # 9 / 30 - 6 / 30 falls a hair short of 0.1 s
    assert "detect" not in vars(stage.detector) and "landmarks" not in vars(stage.landmarker)
    untimed = [round(bodies[0].crop.cx) if bodies else None
               for _, bodies in play_sequence(Nothing(), images[:7], stage)]
    assert untimed == [None, 0, 0, 0, 3, 3, 3]      # without it: from the next frame


def test_score_arrival_counts_each_box_by_the_first_frame_that_finds_it():
    from pointing_gesture.detection.evaluation import (ARRIVAL_MARKS, ArrivalRecall,
                                                       arrival_cells, score_arrival)

    face, hand = Box(50, 50, 20, 20), Box(100, 100, 10, 10)
    newcomer = {"faces": [face], "hands": [hand, Box(300, 300, 10, 10)]}
    outputs = [[] for _ in range(30)]
    outputs[6] = [Detection(FACE, face)]                 # the 7th frame: after 6
    for out in outputs[11:]:
        out.append(Detection(HAND, hand))                # from the 12th: by 15
    r = score_arrival(newcomer, outputs)
    assert (r.faces, r.hands) == (1, 2)
    assert r.faces_by == {6: 0, 10: 1, 15: 1, 30: 1}
    assert r.hands_by == {6: 0, 10: 0, 15: 1, 30: 1}
    assert set(r.faces_by) == set(ARRIVAL_MARKS)
    half = ArrivalRecall(faces=2, hands=2, faces_by={m: 1 for m in ARRIVAL_MARKS},
                         hands_by={m: 2 for m in ARRIVAL_MARKS})
    assert arrival_cells(r) == "1 | 0 % | 100 % | 100 % | 100 % | 2 | 0 % | 0 % | 50 % | 50 %"
    assert arrival_cells(r, half) == ("1 | 0 % (50 %) | 100 % (50 %) | 100 % (50 %) | "
                                      "100 % (50 %) | 2 | 0 % (100 %) | 0 % (100 %) | "
                                      "50 % (100 %) | 50 % (100 %)")


def test_the_topics_bench_arrival_scores_the_answers_from_the_newcomers_first_frame(
        monkeypatch, capsys, tmp_path):
    """bench_people_topics.py --arrival: each stream's answers scored from frame
    ARRIVE_FRAME + 1, a frame not answered counting as not found; the streams played
    in evaluation.arrival_streams' order, cell by cell."""
    import argparse
    import sys
    sys.path.insert(0, os.path.join(REPO, "bench"))
    import bench_people_topics
    from pointing_gesture.detection.evaluation import ARRIVAL_FRAMES, ARRIVE_FRAME

    face, hand = Box(50, 50, 20, 20), Box(100, 100, 10, 10)
    streamed = []

    def fake_streams(people, canvas, distance):
        for _mirror in (False, True):
            before, after = np.zeros((4, 4, 3), np.uint8), np.ones((4, 4, 3), np.uint8)
            yield ([before] * ARRIVE_FRAME + [after] * ARRIVAL_FRAMES,
                   {"faces": [face], "hands": [hand]})

    def fake_through_nodes(detector_params, warm, played):
        assert detector_params == [] and warm[:2] == ("640x360", PEOPLE_DISTANCES[0])
        stamps, answers, lags, runs = [], {}, {}, []
        for canvas, distance, frames in played:
            streamed.append((canvas, distance))
            first = len(stamps) * 1000
            stamps.append([first + i for i in range(len(frames))])
            for i in range(len(frames)):
                k = i - ARRIVE_FRAME + 1          # frame of the arrival, 1 = its first
                if k == 2:
                    continue                      # dropped: the face is found on 3
                answers[first + i] = ([Detection(FACE, face)] if k >= 2 else []) + (
                    [Detection(HAND, hand)] if k >= 12 else [])
                lags[first + i] = 20.0 + k
            # A body run on the arrival's frame 3 that came before its frame 6.
            runs.append((first + ARRIVE_FRAME + 2, first + ARRIVE_FRAME + 4, 1))
        return bench_people_topics.Run(stamps, answers, lags, np.array([]), runs, 0, {},
                                       10.0, 10.0)

    monkeypatch.setattr(bench_people_topics, "arrival_streams", fake_streams)
    monkeypatch.setattr(bench_people_topics, "through_nodes", fake_through_nodes)
    details = tmp_path / "details.jsonl"
    args = argparse.Namespace(people_set="people", split="held-out", detector=[],
                              no_in_process=True, details=str(details))
    three = {n: (None, {}) for n in ("a.jpg", "b.jpg", "c.jpg")}
    assert bench_people_topics.arrival_through_nodes(args, three, ["640x360"]) == 0
    assert streamed == [("640x360", d) for d in PEOPLE_DISTANCES for _ in range(2)]
    out = capsys.readouterr().out
    assert "10 streams, 10 of the arrivals' frames not answered (dropped)" in out
    assert "| all | | 10 | 100 % | 100 % | 100 % | 100 % | 10 | 0 % | 0 % | 100 % | 100 % |" in out
    assert ("counts, all cells, through the nodes: faces 10 (10 by 6, 10 by 10, 10 by 15, "
            "10 by 30), hands 10 (0 by 6, 0 by 10, 10 by 15, 10 by 30)") in out
    # Each arrival frame's lag is 20 + its frame: 21, 23 ... 50 over the 29 answered.
    assert ("the arrivals' frames, by canvas: 640x360 36 / 49 ms, 10 dropped") in out
    # --details: a line a stream, in the streams' order, each box's first-found frame.
    import json
    lines = [json.loads(line) for line in details.read_text().splitlines()]
    assert [(d["canvas"], d["distance"]) for d in lines] == streamed
    assert all(d["faces"] == [3] and d["hands"] == [12] for d in lines)
    # Each arrival frame's lag, None where dropped, and the body runs as arrival frames.
    assert all(d["lag_ms"] == [21.0, None] + [20.0 + k for k in range(3, ARRIVAL_FRAMES + 1)]
               and d["body_runs"] == [[3, 6, 1]] and d["body_read"] == [3, 6]
               for d in lines)
    assert bench_people_topics.arrival_through_nodes(args, dict(list(three.items())[:2]),
                                                     ["640x360"]) == 1


def test_the_topics_bench_finds_the_first_body_run_that_read_the_newcomer():
    """bench_people_topics.newcomer_read: the first run from the arrival's first frame
    giving more bodies than the last run before it, as arrival frames (1 = the first)
    of its image and of the first frame after its landmarks came."""
    import sys
    sys.path.insert(0, os.path.join(REPO, "bench"))
    import bench_people_topics

    stamps = [1000 * i for i in range(10)]           # the newcomer from index 4 (4000)
    runs = [(1000, 1500, 2), (5000, 6500, 2), (6000, 8200, 3), (12000, 12500, 3)]
    assert bench_people_topics.newcomer_read(runs, stamps, 4) == (3, 6)
    assert bench_people_topics.newcomer_read(runs[:2] + runs[3:], stamps, 4) is None
    # No run before the arrival: any body is more than none.
    assert bench_people_topics.newcomer_read(runs[1:], stamps, 4) == (2, 4)
    # runs_in: the runs whose image is one of the frames, as (image, first use, bodies).
    assert bench_people_topics.runs_in(runs, stamps[4:]) == [(2, 4, 2), (3, 6, 3)]
    assert bench_people_topics.runs_in(runs, stamps[:4]) == [(2, 3, 2)]
    assert bench_people_topics.runs_in(runs[:1], stamps[4:]) == []
