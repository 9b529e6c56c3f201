"""Detector recall on the labelled real frames, at the real size and shrunk onto a
640x480 canvas to stand for a person farther away (the seated man is 2.15 m away,
so a shrink by f stands for about 2.15 f metres)."""
from __future__ import annotations

import dataclasses
import itertools
import json
import os
import time
from dataclasses import dataclass, field
from typing import Callable, Dict, Iterable, Iterator, List, Optional, Sequence, Tuple

import cv2
import numpy as np
import yaml

from ..boxes import FACE, HAND, Box, Detection
from ..datasets import D435_STREAMS, paste_centred
from .base import Detector
from .body import BodyOptions, BodyTracker, RunSchedule, hands_of
from .landmarks import BodyLandmarks
from .pipeline import DetectionPipeline
from ..tracking import TrackerBank

SEATED_DISTANCE = 2.15  # metres, d435_pointing


def shrink(image: np.ndarray, factor: float, canvas_name: Optional[str] = None):
    """The image shrunk by `factor`, pasted at the centre of a black canvas of the
    same size, or of a D435 colour stream `canvas_name` (CANVASES: also scaled by its
    focal length over the 640x480 stream's, so the person looks `factor` times as far
    as in the 640x480 frame); returns it and the (scale, dx, dy) that maps original
    pixels to it."""
    if factor == 1.0 and canvas_name is None:
        return image, (1.0, 0.0, 0.0)
    h, w = image.shape[:2]
    width, height = w, h
    if canvas_name is not None:
        width, height, focal = CANVASES[canvas_name]
        factor = factor * CANVASES["640x480"][2] / focal
    small = cv2.resize(image, (int(round(w / factor)), int(round(h / factor))),
                       interpolation=cv2.INTER_AREA)
    canvas, x0, y0 = paste_centred(small, width, height)
    return canvas, (1.0 / factor, float(x0), float(y0))


def moved(box: Box, transform) -> Box:
    s, dx, dy = transform
    return Box((box.cx + 0.5) * s - 0.5 + dx, (box.cy + 0.5) * s - 0.5 + dy,
               box.width * s, box.height * s)


def found(truth: Box, detections: List[Detection], label: int) -> bool:
    """A detection of `label` whose centre falls inside the truth box."""
    return any(d.label == label and truth.contains(d.box.cx, d.box.cy) for d in detections)


def play(detector: Detector, image: np.ndarray, frames: int,
         body: Optional[BodyTracker] = None) -> Iterator[Tuple[List[Detection], list]]:
    """(detections, body landmarks the frame used) for each of `frames` frames of the
    same image at 30 Hz, as when a person holds a pose in front of the camera."""
    return play_sequence(detector, itertools.repeat(image, frames), body)


@dataclass(frozen=True)
class NodeTiming:
    """The detector node's body stage in time, for `play_sequence`: a run costs each
    of its model calls' time on the two shared cores and `start_ms` from its image to
    its start; its landmarks are of use from the first frame after that, and the next
    run starts no sooner (RunSchedule asks at each frame, as the node does, and a run
    starts on the newest image it asked for). The times: through the nodes, traced on
    2026-12-23 with everything running (test/data/people's tuning arrivals), a
    person-detector run took 20-60 ms, a landmark read 15-40, a hand check 6-20, a
    newcomer's run 100-250 ms in all. A model of the nodes' delays without their
    noise, each call's time the same from run to run: not a measurement of them."""
    person_ms: float = 25.0
    landmarks_ms: float = 20.0
    hand_ms: float = 10.0
    start_ms: float = 30.0
    frame_ms: float = 1000.0 / 30.0

    def frames(self, calls: Dict[str, int]) -> int:
        """Frames from a run's image to the first frame its landmarks are of use."""
        spent = (self.start_ms + self.person_ms * calls.get("person", 0)
                 + self.landmarks_ms * calls.get("landmarks", 0)
                 + self.hand_ms * calls.get("hand", 0))
        return max(1, int(np.ceil(spent / self.frame_ms - 1e-9)))


class ModelCalls:
    """Counts a body stage's model calls (its person detector's, landmark model's and
    hand check's) while it is in use; `stop` puts the models back as they were."""

    def __init__(self, body: BodyTracker):
        self.counts: Dict[str, int] = {}
        self.patched = []
        models = [(body.detector, "detect", "person"), (body.landmarker, "landmarks", "landmarks")]
        if body.hand_check is not None:
            models.append((body.hand_check.model, "landmarks", "hand"))
        for model, method, name in models:
            self.patched.append((model, method))
            setattr(model, method, self.counted(getattr(model, method), name))

    def counted(self, call, name):
        def counting(*args, **kwargs):
            self.counts[name] = self.counts.get(name, 0) + 1
            return call(*args, **kwargs)
        return counting

    def stop(self) -> None:
        for model, method in self.patched:
            delattr(model, method)   # the class's method again
        self.patched = []


def play_sequence(detector: Detector, images: Iterable[np.ndarray],
                  body: Optional[BodyTracker] = None, timing: Optional[NodeTiming] = None
                  ) -> Iterator[Tuple[List[Detection], list]]:
    """(detections, body landmarks the frame used) for each of `images` at 30 Hz, from
    a cold start. With a body stage, as the detector node runs it: at its rate from the
    first frame, each result used from the frame after the one it was read from (the
    node starts it once that frame's detections are out, in the gap before the next
    frame; where a run outlasts the gap, the node uses it a frame later than this).
    With `timing`, as the node schedules it (RunSchedule) and each run's landmarks
    used as late as `timing` says its model calls take (NodeTiming)."""
    detector.reset()
    if body is not None:
        body.reset()
    options = body.options if body is not None else BodyOptions(body=False)
    pipeline = DetectionPipeline(detector, TrackerBank(), options,
                                 body.hand_check if body is not None else None)
    every = max(1, int(round(30.0 / options.body_rate)))
    bodies: list = []
    if body is not None and timing is not None:
        yield from play_timed(pipeline, images, body, timing)
        return
    for i, image in enumerate(images):
        detections = pipeline.process(image, i / 30.0, bodies)
        yield detections, bodies
        if body is not None and i % every == 0:
            bodies = body.update(image, i / 30.0, pipeline.faces_seen(),
                                 [d.box for d in detections if d.label == HAND])


def play_timed(pipeline: DetectionPipeline, images: Iterable[np.ndarray],
               body: BodyTracker, timing: NodeTiming
               ) -> Iterator[Tuple[List[Detection], list]]:
    """play_sequence's frames with the body stage on NodeTiming's clock: a run due
    (RunSchedule) waits for the one before to be of use, then reads the newest image
    it was due on; its landmarks are of use as late as their model calls say, and, as
    in the node, not once older than `body_max_age`."""
    o = body.options
    schedule = RunSchedule(o.body_rate)
    calls = ModelCalls(body)
    try:
        newest: Tuple[int, list] = (0, [])        # (its image's frame, landmarks)
        ready: List[Tuple[int, int, list]] = []   # (first frame of use, image's, landmarks)
        wanted = None                             # the newest image a run was due on
        free_from = 0                             # the frame the running run ends on
        for i, image in enumerate(images):
            while ready and ready[0][0] <= i:
                newest = ready.pop(0)[1:]
            young = (i - newest[0]) / 30.0 <= o.body_max_age
            bodies = newest[1] if young else []
            detections = pipeline.process(image, i / 30.0, bodies)
            yield detections, bodies
            faces = pipeline.faces_seen()
            if schedule.due(i / 30.0, faces, newest[1]):
                wanted = (image, i, faces, [d.box for d in detections if d.label == HAND])
            if wanted is None or i < free_from:
                continue
            run_image, j, run_faces, run_hands = wanted
            wanted, calls.counts = None, {}
            result = body.update(run_image, j / 30.0, run_faces, run_hands)
            free_from = i + timing.frames(calls.counts)
            ready.append((free_from, j, result))   # runs are one at a time: in order
    finally:
        calls.stop()


def stream(detector: Detector, image: np.ndarray, frames: int,
           body: Optional[BodyTracker] = None) -> List[Detection]:
    """What the tracking pipeline reports after `frames` frames of the same image."""
    out: List[Detection] = []
    for detections, _ in play(detector, image, frames, body):
        out = detections
    return out


def first_found(truth: Box, outputs: Sequence[List[Detection]], label: int) -> Optional[int]:
    """The first frame (1 = the first) whose detections find `truth`, or None."""
    return next((i + 1 for i, out in enumerate(outputs) if found(truth, out, label)), None)


def within(frame: Optional[int], frames: int) -> bool:
    return frame is not None and frame <= frames


# Issue 9's acquisition targets: a raised pointing hand reported within 6 frames of
# its first frame, a newly arrived person's face within 10.
HAND_WITHIN = 6
FACE_WITHIN = 10
RESTING_FRAMES = 30   # 1 s of the person resting, tracked, before the hand is raised


@dataclass
class Recall:
    factor: float
    frames: int = 0
    faces: int = 0
    faces_quick: int = 0
    pointing: int = 0
    fists: int = 0
    fists_quick: int = 0
    fists_raised: int = 0
    false_hands: int = 0
    both_faces_frames: int = 0
    both_faces: int = 0
    times: List[float] = field(default_factory=list)
    raised_after: List[Optional[int]] = field(default_factory=list)

    @property
    def distance(self) -> float:
        return SEATED_DISTANCE * self.factor

    def row(self) -> Dict[str, float]:
        return {"factor": self.factor, "distance": self.distance,
                "face_recall": self.faces / max(self.frames, 1),
                "face_within_10": self.faces_quick / max(self.frames, 1),
                "fist_recall": self.fists / max(self.pointing, 1),
                "fist_within_6": self.fists_quick / max(self.pointing, 1),
                "raised_within_6": self.fists_raised / max(self.pointing, 1),
                "false_hands_per_frame": self.false_hands / max(self.frames, 1),
                "two_faces": self.both_faces / max(self.both_faces_frames, 1)}


def resting_before(labels: Dict[str, dict], name: str) -> Optional[str]:
    """The last frame of the recording before `name` where the man rests."""
    return max((n for n, label in labels.items() if n < name and label["state"] == "rest"),
               default=None)


def evaluate(detector_factory: Callable[[], Detector], testdata: str, boxes_path: str,
             factor: float, frames: int = 15, body: Optional[BodyTracker] = None,
             canvas: Optional[str] = None, raised: bool = True) -> Recall:
    """At one shrink factor (on a `canvas` of CANVASES, or on 640x480), each frame a
    `frames`-frame stream from a cold start: face recall and pointing-fist recall on
    d435_pointing after the stream and within FACE_WITHIN / HAND_WITHIN frames of its
    start, two-face recall on d435_two_people, false hands per frame; and (`raised`)
    each pointing frame after RESTING_FRAMES of the last resting frame before it, the
    frames until its fist is reported (the hand raised at once, the person tracked)."""
    with open(boxes_path) as f:
        drawn = yaml.safe_load(f)
    result = Recall(factor)
    folder = os.path.join(testdata, "d435_pointing")
    with open(os.path.join(folder, "labels.json")) as f:
        labels = json.load(f)["frames"]

    def read(recording: str, name: str):
        path = os.path.join(testdata, recording, "color", name + ".png")
        return shrink(cv2.imread(path), factor, canvas)

    resting_images: Dict[str, np.ndarray] = {}   # two resting frames serve all 14

    for name, boxes in sorted(drawn["d435_pointing"]["frames"].items()):
        image, transform = read("d435_pointing", name)
        t0 = time.perf_counter()
        outputs = [out for out, _ in play(detector_factory(), image, frames, body)]
        result.times.append((time.perf_counter() - t0) / frames)
        out = outputs[-1]
        hands = {k: moved(Box.from_corners(*v), transform) for k, v in boxes["hands"].items()}
        face = moved(Box.from_corners(*boxes["face"]), transform)
        result.frames += 1
        result.faces += found(face, out, FACE)
        result.faces_quick += within(first_found(face, outputs, FACE), FACE_WITHIN)
        result.false_hands += sum(
            1 for d in out if d.label == HAND and not any(found(t, [d], HAND)
                                                           for t in hands.values()))
        if labels[name]["state"] != "pointing":
            continue
        fist = hands[labels[name]["arm"]]
        result.pointing += 1
        result.fists += found(fist, out, HAND)
        result.fists_quick += within(first_found(fist, outputs, HAND), HAND_WITHIN)
        resting = resting_before(labels, name)
        if raised and resting is not None:
            if resting not in resting_images:
                resting_images[resting] = read("d435_pointing", resting)[0]
            sequence = [resting_images[resting]] * RESTING_FRAMES + [image] * frames
            outputs = [out for out, _ in play_sequence(detector_factory(), sequence, body)]
            after = first_found(fist, outputs[RESTING_FRAMES:], HAND)
            result.raised_after.append(after)
            result.fists_raised += within(after, HAND_WITHIN)
    for name, boxes in sorted(drawn["d435_two_people"]["frames"].items()):
        faces = [Box.from_corners(*b) for b in boxes["faces"].values() if b]
        if len(faces) < 2:
            continue
        image, transform = read("d435_two_people", name)
        out = stream(detector_factory(), image, frames, body)
        result.both_faces_frames += 1
        result.both_faces += all(found(moved(b, transform), out, FACE) for b in faces)
    return result


# Issue 9's other people (test/data/people): canvases as a D435 colour stream gives
# them, with its horizontal focal length in pixels, and distances by face size.
CANVASES = D435_STREAMS
PEOPLE_DISTANCES = (1.5, 2.5, 3.5, 4.5, 5.5)   # metres, by face size
FACE_HEIGHT = 0.21   # metres, forehead to chin (the drawn boxes' extent)


# Where a labelled hand is, in face heights below the centre of the face nearest it:
# raised by the face (above the shoulders), at chest to waist height (where
# d435_pointing's pointing fists are, 1.2-2.8 below), lower (hanging at the side).
HAND_HEIGHTS = (("by the face", -np.inf, 1.0), ("chest to waist", 1.0, 3.0),
                ("lower", 3.0, np.inf))


# Why a labelled hand was not reported at the end of its stream, first cause first:
# a hand box was near it but its centre off the drawn box (placing); the body stage
# put a visible wrist's hand on it and nothing was reported (the hand check or the
# tracker held it back); the body of its person (whose face is nearest the hand) was
# read but no visible wrist of it is near (BlazePose put the wrist elsewhere or
# thought it hidden); bodies were read, none of them its person's (a second person
# merged into the first or never found); no body was read on that frame.
MISSES = ("hand box near, off the drawn box", "wrist on it, not reported",
          "its body read, no wrist near", "others' bodies read, not its own",
          "no body read")
NEAR = 1.25   # hand sizes, centre to centre, each way


def why_missed(hand: Box, out: Sequence[Detection], bodies: Sequence[BodyLandmarks],
               options: BodyOptions, faces: Sequence[Box] = ()) -> str:
    """The MISSES cause of a hand `out` (the frame's detections) did not find;
    `faces`: the drawn faces, of which the nearest is the hand's person's (none: any
    body read counts as its own)."""
    def near(box: Box) -> bool:
        return (abs(box.cx - hand.cx) <= NEAR * hand.width
                and abs(box.cy - hand.cy) <= NEAR * hand.height)

    if any(d.label == HAND and near(d.box) for d in out):
        return MISSES[0]
    if any(near(d.box) for d in hands_of(bodies, options)):
        return MISSES[1]
    if not bodies:
        return MISSES[4]
    if faces:
        face = nearest(hand, faces)
        if not any(nose_on(body, face) for body in bodies):
            return MISSES[3]
    return MISSES[2]


def nearest(hand: Box, faces: Sequence[Box]) -> Box:
    """The face whose centre is nearest the hand's: its person's, as far as the
    labels tell (they do not pair hands with faces)."""
    return min(faces, key=lambda f: (f.cx - hand.cx) ** 2 + (f.cy - hand.cy) ** 2)


def nose_on(body: BodyLandmarks, face: Box) -> bool:
    """The body's nose lies within the face box widened to twice its size: this body
    is that face's person."""
    x, y = body.point("nose")
    return abs(x - face.cx) <= face.width and abs(y - face.cy) <= face.height


def hand_height(hand: Box, faces: Sequence[Box]) -> str:
    """The HAND_HEIGHTS band `hand` is in, measured from the face nearest it."""
    face = nearest(hand, faces)
    below = (hand.cy - face.cy) / face.height
    return next(name for name, low, high in HAND_HEIGHTS if low <= below < high)


@dataclass
class PeopleRecall:
    faces: int = 0
    faces_found: int = 0
    faces_quick: int = 0
    hands: int = 0
    hands_found: int = 0
    hands_quick: int = 0
    frames: int = 0
    false_hands: int = 0
    false_faces: int = 0
    # HAND_HEIGHTS band: [hands, found at the end, found within HAND_WITHIN frames]
    by_height: Dict[str, List[int]] = field(default_factory=dict)
    # MISSES cause: hands not found at the end (with a body stage only)
    missed: Dict[str, int] = field(default_factory=dict)
    # frame (1 = a stream's first) each hand was first found on: hands found by then
    hand_first: Dict[int, int] = field(default_factory=dict)

    def add(self, other: "PeopleRecall") -> None:
        """Add `other`'s counts to these (the dicts' counts key by key)."""
        for f in dataclasses.fields(self):
            mine, theirs = getattr(self, f.name), getattr(other, f.name)
            if not isinstance(mine, dict):
                setattr(self, f.name, mine + theirs)
                continue
            for key, counts in theirs.items():
                if isinstance(counts, list):
                    total = mine.setdefault(key, [0] * len(counts))
                    total[:] = [a + b for a, b in zip(total, counts)]
                else:
                    mine[key] = mine.get(key, 0) + counts

    def found_by(self, frame: int) -> float:
        """The share of the hands first found on or before `frame`."""
        return sum(n for k, n in self.hand_first.items() if k <= frame) / max(self.hands, 1)

    def height_row(self, band: str) -> Dict[str, float]:
        hands, hands_found, hands_quick = self.by_height.get(band, (0, 0, 0))
        return {"hands": hands, "hand_recall": hands_found / max(hands, 1),
                "hand_within_6": hands_quick / max(hands, 1)}

    def row(self) -> Dict[str, float]:
        return {"face_recall": self.faces_found / max(self.faces, 1),
                "face_within_10": self.faces_quick / max(self.faces, 1),
                "hand_recall": self.hands_found / max(self.hands, 1),
                "hand_within_6": self.hands_quick / max(self.hands, 1),
                "false_hands_per_frame": self.false_hands / max(self.frames, 1),
                "false_faces_per_frame": self.false_faces / max(self.frames, 1),
                "faces": self.faces, "hands": self.hands, "frames": self.frames}


def height_table(rows: Sequence[Tuple[str, PeopleRecall]]) -> List[str]:
    """A markdown table of hands, recall and recall within HAND_WITHIN frames by
    HAND_HEIGHTS band, a row for each (name, counts) of `rows`."""
    lines = ["| canvas | " + " | ".join("%s: hands, recall, within %d frames"
                                       % (name, HAND_WITHIN) for name, _, _ in HAND_HEIGHTS)
             + " |", "|---|" + "---|" * len(HAND_HEIGHTS)]
    for name, counts in rows:
        cells = []
        for band, _, _ in HAND_HEIGHTS:
            row = counts.height_row(band)
            cells.append("%d, %.0f %%, %.0f %%" % (row["hands"], 100 * row["hand_recall"],
                                                   100 * row["hand_within_6"]))
        lines.append("| %s | %s |" % (name, " | ".join(cells)))
    return lines


ACQUISITION_FRAMES = (1, 2, 3, 4, 5, 6, 8, 10, 15)


def acquisition_table(rows: Sequence[Tuple[str, PeopleRecall]],
                      frames: Sequence[int] = ACQUISITION_FRAMES) -> List[str]:
    """A markdown table of the share of hands first found by each of `frames` (30 Hz
    frames from a stream's first), a row for each (name, counts) of `rows`."""
    lines = ["| | " + " | ".join("by frame %d (%.0f ms)" % (f, 1000.0 * (f - 1) / 30.0)
                                 for f in frames) + " |",
             "|---|" + "---:|" * len(frames)]
    for name, counts in rows:
        lines.append("| %s | %s |" % (name, " | ".join("%.0f %%" % (100 * counts.found_by(f))
                                                      for f in frames)))
    return lines


def placement_scale(boxes: Dict[str, List[Box]], canvas: str, distance: float) -> float:
    """How much `place` scales a photo: its faces (their median height) to the height
    of a FACE_HEIGHT face at `distance` on `canvas`."""
    focal = CANVASES[canvas][2]
    return focal * FACE_HEIGHT / distance / float(np.median([b.height for b in boxes["faces"]]))


def placeable(boxes: Dict[str, List[Box]], canvas: str, distance: float,
              largest_enlargement: Optional[float]) -> bool:
    """Whether a photo stands at `distance` on `canvas` enlarged no more than
    `largest_enlargement` (None: no limit)."""
    return (largest_enlargement is None
            or placement_scale(boxes, canvas, distance) <= largest_enlargement)


def place(image: np.ndarray, boxes: Dict[str, List[Box]], canvas: str, distance: float,
          mirror: bool):
    """The image scaled so its faces are as large as at `distance` on `canvas`, the
    people centred on it (cropped where they do not fit, black around), mirrored if
    asked; and its boxes moved the same way (those whose centre leaves the canvas
    dropped)."""
    width, height, _ = CANVASES[canvas]
    scale = placement_scale(boxes, canvas, distance)
    everything = boxes["faces"] + boxes["hands"]
    cx = (min(b.cx - b.width / 2 for b in everything)
          + max(b.cx + b.width / 2 for b in everything)) / 2.0
    cy = (min(b.cy - b.height / 2 for b in everything)
          + max(b.cy + b.height / 2 for b in everything)) / 2.0
    h, w = image.shape[:2]
    if mirror:
        image = image[:, ::-1]
        cx = w - 1 - cx
    # Pixel centres: canvas (u + 0.5) = scale * (x + 0.5) + offset.
    dx = width / 2.0 - scale * (cx + 0.5)
    dy = height / 2.0 - scale * (cy + 0.5)
    m = np.array([[scale, 0.0, dx + 0.5 * scale - 0.5], [0.0, scale, dy + 0.5 * scale - 0.5]])
    out = cv2.warpAffine(np.ascontiguousarray(image), m, (width, height),
                         flags=cv2.INTER_AREA if scale < 1 else cv2.INTER_LINEAR,
                         borderMode=cv2.BORDER_CONSTANT, borderValue=(0, 0, 0))

    def move(b: Box) -> Box:
        x = (w - 1 - b.cx) if mirror else b.cx
        return Box(scale * (x + 0.5) + dx - 0.5, scale * (b.cy + 0.5) + dy - 0.5,
                   b.width * scale, b.height * scale)

    moved_boxes = {k: [move(b) for b in v] for k, v in boxes.items()}
    inside = {k: [b for b in v if 0 <= b.cx < width and 0 <= b.cy < height]
              for k, v in moved_boxes.items()}
    # A hand cut by the canvas edge (its centre outside) is neither to find nor false.
    inside["ignore"] += [b for b in moved_boxes["hands"] if b not in inside["hands"]
                         and b.cx + b.width / 2 > 0 and b.cx - b.width / 2 < width
                         and b.cy + b.height / 2 > 0 and b.cy - b.height / 2 < height]
    return out, inside


SIDE_BY_SIDE = 3   # people a side-by-side composite puts in one image


def side_by_side(photos, canvas: str, distance: float, mirror: bool):
    """Several photos in one image: each placed as `place` does (at `distance` on
    `canvas`, mirrored if asked), the middle of it, an equal share of the canvas's
    width, set beside the others left to right; and their boxes moved the same way. A
    box whose centre leaves its share is ignored where it still shows (a person cut by
    a neighbour, as by the image's edge). A composite of people photographed apart,
    not a photo of a group: augmentation, not more people."""
    width, height, _ = CANVASES[canvas]
    share = width // len(photos)
    x0 = (width - share) // 2          # where each share is taken from its placed photo
    image = np.zeros((height, width, 3), np.uint8)
    truth: Dict[str, List[Box]] = {"faces": [], "hands": [], "ignore": []}
    for slot, (photo, boxes) in enumerate(photos):
        placed, inside = place(photo, boxes, canvas, distance, mirror)
        left = slot * share
        image[:, left:left + share] = placed[:, x0:x0 + share]
        for key, kept in inside.items():
            for b in kept:
                moved_box = Box(b.cx + left - x0, b.cy, b.width, b.height)
                if key != "ignore" and x0 <= b.cx < x0 + share:
                    truth[key].append(moved_box)
                elif b.cx + b.width / 2 > x0 and b.cx - b.width / 2 < x0 + share:
                    truth["ignore"].append(moved_box)
    return image, truth


def side_by_side_groups(people, count: int = SIDE_BY_SIDE) -> List[list]:
    """The photos of `people` (load_people's) in name order, `count` to a group, those
    left over unused."""
    photos = list(people.values())
    return [photos[i:i + count] for i in range(0, len(photos) - count + 1, count)]


def evaluate_side_by_side(detector: Detector, body: Optional[BodyTracker], people,
                          canvas: str, distance: float, count: int = SIDE_BY_SIDE,
                          frames: int = 15) -> PeopleRecall:
    """`evaluate_people` on composites of `count` photos side by side (`side_by_side`;
    the photos in name order, each `count` in a row one composite, those left over
    unused), mirrored and not: several people before the camera at once."""
    total = PeopleRecall()
    for photos in side_by_side_groups(people, count):
        for mirror in (False, True):
            image, truth = side_by_side(photos, canvas, distance, mirror)
            played = list(play(detector, image, frames, body))
            total.add(score_stream(truth, [out for out, _ in played], played[-1][1],
                                   body.options if body is not None else None))
    return total


# Someone arriving beside people already read (issue 9's "a newly arrived person"):
# the side-by-side composite with its middle photo's share black until ARRIVE_FRAME
# (0-based), three frames after the body stage's periodic search at 1 s
# (redetect_period), the newcomer's worst moment to come, then ARRIVAL_FRAMES frames of
# everyone.
ARRIVE_FRAME = 33
ARRIVAL_FRAMES = 30
ARRIVAL_MARKS = (6, 10, 15, 30)   # frames after the newcomer's first, counted by


@dataclass
class ArrivalRecall:
    """The newcomers' faces and hands, and how many of each were first found by
    ARRIVAL_MARKS frames of their arrival (1 = its first frame)."""
    faces: int = 0
    hands: int = 0
    faces_by: Dict[int, int] = field(default_factory=dict)
    hands_by: Dict[int, int] = field(default_factory=dict)

    def add(self, other: "ArrivalRecall") -> None:
        self.faces += other.faces
        self.hands += other.hands
        for mine, theirs in ((self.faces_by, other.faces_by), (self.hands_by, other.hands_by)):
            for mark, count in theirs.items():
                mine[mark] = mine.get(mark, 0) + count


def arrival(photos, canvas: str, distance: float, mirror: bool,
            arrive: int = ARRIVE_FRAME, after: int = ARRIVAL_FRAMES):
    """The frames of someone arriving: `side_by_side` of `photos`, the middle one's
    share black for the first `arrive` frames, then `after` frames of the composite;
    and the newcomer's boxes (faces and hands of that share)."""
    image, truth = side_by_side(photos, canvas, distance, mirror)
    share = CANVASES[canvas][0] // len(photos)
    left = (len(photos) // 2) * share
    before = image.copy()
    before[:, left:left + share] = 0
    mine = {k: [b for b in truth[k] if left <= b.cx < left + share]
            for k in ("faces", "hands")}
    return [before] * arrive + [image] * after, mine


def arrival_streams(people, canvas: str, distance: float, count: int = SIDE_BY_SIDE,
                    arrive: int = ARRIVE_FRAME, after: int = ARRIVAL_FRAMES
                    ) -> Iterator[Tuple[List[np.ndarray], Dict[str, List[Box]]]]:
    """`arrival`'s (frames, newcomer's boxes) of each side-by-side composite of
    `people` (side_by_side_groups), mirrored and not, in that order."""
    for photos in side_by_side_groups(people, count):
        for mirror in (False, True):
            yield arrival(photos, canvas, distance, mirror, arrive, after)


def score_arrival(newcomer: Dict[str, List[Box]], outputs: Sequence[List[Detection]]
                  ) -> ArrivalRecall:
    """The newcomer's faces and hands first found by each ARRIVAL_MARKS frame of
    `outputs` (the detections of the arrival's frames, from its first)."""
    r = ArrivalRecall(faces=len(newcomer["faces"]), hands=len(newcomer["hands"]))
    for key, label, by in (("faces", FACE, r.faces_by), ("hands", HAND, r.hands_by)):
        firsts = [first_found(b, outputs, label) for b in newcomer[key]]
        for mark in ARRIVAL_MARKS:
            by[mark] = sum(within(f, mark) for f in firsts)
    return r


def arrival_header() -> List[str]:
    """The header lines of a markdown table whose rows end in `arrival_cells`, after a
    canvas and a distance column."""
    marks = " | ".join("by %d" % m for m in ARRIVAL_MARKS)
    return ["| canvas | distance | faces | %s | hands | %s |" % (marks, marks),
            "|---|---:|---:|%s---:|%s" % ("---:|" * len(ARRIVAL_MARKS),
                                         "---:|" * len(ARRIVAL_MARKS))]


def arrival_cells(r: ArrivalRecall, reference: Optional[ArrivalRecall] = None) -> str:
    """Markdown cells of `r`: faces, the share found by each ARRIVAL_MARKS frame, hands,
    the same; with `reference`'s shares in brackets after each."""
    def share(x: ArrivalRecall, key: str, mark: int) -> float:
        return 100.0 * getattr(x, key + "_by").get(mark, 0) / max(getattr(x, key), 1)

    cells = []
    for key in ("faces", "hands"):
        cells.append("%d" % getattr(r, key))
        for mark in ARRIVAL_MARKS:
            cell = "%.0f %%" % share(r, key, mark)
            if reference is not None:
                cell += " (%.0f %%)" % share(reference, key, mark)
            cells.append(cell)
    return " | ".join(cells)


def arrival_counts(r: ArrivalRecall) -> str:
    """`r`'s counts in words: faces and hands, and how many were found by each mark."""
    return "faces %d (%s), hands %d (%s)" % (
        r.faces, ", ".join("%d by %d" % (r.faces_by.get(m, 0), m) for m in ARRIVAL_MARKS),
        r.hands, ", ".join("%d by %d" % (r.hands_by.get(m, 0), m) for m in ARRIVAL_MARKS))


def evaluate_arrival(detector: Detector, body: Optional[BodyTracker], people, canvas: str,
                     distance: float, count: int = SIDE_BY_SIDE,
                     arrive: int = ARRIVE_FRAME, after: int = ARRIVAL_FRAMES,
                     timing: Optional[NodeTiming] = None) -> ArrivalRecall:
    """`arrival` on each side-by-side composite of `people`, mirrored and not, from a
    cold start: the newcomer's faces and hands first found by each ARRIVAL_MARKS
    frame after their arrival (`timing`: play_sequence's)."""
    total = ArrivalRecall()
    for frames, newcomer in arrival_streams(people, canvas, distance, count, arrive, after):
        outputs = [out for out, _ in play_sequence(detector, frames, body, timing)][arrive:]
        total.add(score_arrival(newcomer, outputs))
    return total


# How a placed photo may look besides as photographed (issue 9's augmentations: the
# same photos, not more people). Dim: a room with a third of the light, the camera's
# gain raised threefold to make up for it (its read noise, 2 grey levels, and the
# quantisation come up with it). Motion blur: the camera turning at 19 deg/s (a robot
# turning in place) during a 33 ms exposure, the whole image smeared sideways (10 px at
# 1280x720, 7 at 640x480, 5 at 640x360; as much as a person 3 m away crossing at 1 m/s).
LOOKS = ("as photographed", "dim", "motion blur")
DIM_LIGHT = 1.0 / 3.0
DIM_READ_NOISE = 2.0       # grey levels, before the gain
BLUR_TURN_RATE = 1.0 / 3.0  # rad/s
EXPOSURE = 0.033           # s


def degrade(image: np.ndarray, look: str, focal: float, seed: int = 0) -> np.ndarray:
    """`image` (BGR, uint8) as a camera of horizontal focal length `focal` px would
    give it in `look` (LOOKS); the same `seed`, the same noise."""
    if look == "as photographed":
        return image
    if look == "dim":
        noise = np.random.default_rng(seed).normal(0.0, DIM_READ_NOISE, image.shape)
        raw = np.clip(np.rint(image * DIM_LIGHT + noise), 0, 255)
        return np.clip(raw / DIM_LIGHT, 0, 255).astype(np.uint8)
    if look == "motion blur":
        length = max(1, int(round(focal * BLUR_TURN_RATE * EXPOSURE)))
        kernel = np.full((1, length), 1.0 / length, np.float32)
        return cv2.filter2D(image, -1, kernel, borderType=cv2.BORDER_REPLICATE)
    raise ValueError("look must be one of %s, not %r" % (LOOKS, look))


def false_boxes(out: List[Detection], label: int, truths: List[Box], ignore: List[Box]
                ) -> int:
    """Detections of `label` on no truth box of theirs and off every ignored region."""
    return sum(1 for d in out if d.label == label
               and not any(found(t, [d], label) for t in truths)
               and not any(overlaps(d.box, t) for t in ignore))


def overlaps(a: Box, b: Box) -> bool:
    return (abs(a.cx - b.cx) < (a.width + b.width) / 2
            and abs(a.cy - b.cy) < (a.height + b.height) / 2)


SPLITS = ("tuning", "held-out")
# Issue 9's sets of other people, test/data/<name> (their READMEs say whence).
PEOPLE_SETS = {"people": "other people, places and poses, none pointing",
               "hagrid": "forty people in their rooms, each a hand raised by the face",
               "hagrid_samples": "twenty-eight more people in their rooms, tuning only, "
                                 "for hands hanging at the side",
               "hagrid_example": "forty-four more people in their rooms, small photos, "
                                 "held-out only, for reporting (never to judge)"}
# The most a set's photo may be enlarged to stand at a distance (placement_scale): a
# 128 px photo of someone far back is not a near person, enlarged 11x. A set not named
# here is placed at every distance.
LARGEST_ENLARGEMENT = {"hagrid_example": 2.0}
# Sets run with the defaults only, to report them: never to judge a choice, so the
# benches refuse them with an option other than its default.
REPORT_ONLY = ("hagrid_example",)


def not_side_by_side(people_set: str) -> Optional[str]:
    """Why test/data/<people_set> is not set side by side (a composite would enlarge
    each photo to its distance, past the set's limit), or None where it may be."""
    if people_set not in LARGEST_ENLARGEMENT:
        return None
    return ("test/data/%s is placed one photo at a time, each only where enlarged at "
            "most %gx (evaluation.LARGEST_ENLARGEMENT): not side by side"
            % (people_set, LARGEST_ENLARGEMENT[people_set]))


def load_people(folder: str, split: Optional[str] = None):
    """(image, {"faces", "hands", "ignore": [Box]}) per labelled photo of `folder`, of
    one `split` (tuning or held-out) or all of them. An entry is the image file of its
    name, or, with `image` and `region` ([x0, y0, x1, y1]), that rectangle of that
    file (a photo of a collage, its boxes in the photo's own pixels)."""
    if split is not None and split not in SPLITS:
        raise ValueError("split must be one of %s, not %r" % (SPLITS, split))
    with open(os.path.join(folder, "labels.yaml")) as f:
        labels = yaml.safe_load(f)
    files: Dict[str, np.ndarray] = {}
    out = {}
    for name, entry in sorted(labels.items()):
        if entry.get("split") not in SPLITS:
            raise ValueError("%s: split must be one of %s" % (name, SPLITS))
        if split is not None and entry["split"] != split:
            continue
        path = os.path.join(folder, entry.get("image", name))
        if path not in files:
            files[path] = cv2.imread(path)
            if files[path] is None:
                raise FileNotFoundError(path)
        image = files[path]
        if "region" in entry:
            x0, y0, x1, y1 = (int(v) for v in entry["region"])
            if not (0 <= x0 < x1 <= image.shape[1] and 0 <= y0 < y1 <= image.shape[0]):
                raise ValueError("%s: region %s is not inside %s" % (name, entry["region"], path))
            image = image[y0:y1, x0:x1].copy()
        out[name] = (image, {k: [Box.from_corners(*c) for c in entry.get(k) or []]
                             for k in ("faces", "hands", "ignore")})
    return out


def evaluate_people(detector: Detector, body: Optional[BodyTracker], people, canvas: str,
                    distance: float, frames: int = 15, look: str = "as photographed",
                    largest_enlargement: Optional[float] = None) -> PeopleRecall:
    """Face and hand recall and false hands on the labelled photos, each mirrored and
    not, placed on `canvas` at `distance` (and made to `look` so), each a
    `frames`-frame stream from a cold start: recall after it, and within FACE_WITHIN /
    HAND_WITHIN frames of its start. With `largest_enlargement`, a photo that would be
    enlarged more to stand there is left out (the result's `frames` counts the
    streams played)."""
    total = PeopleRecall()
    for index, (image, boxes) in enumerate(people.values()):
        if not placeable(boxes, canvas, distance, largest_enlargement):
            continue
        for mirror in (False, True):
            placed, truth = place(image, boxes, canvas, distance, mirror)
            placed = degrade(placed, look, CANVASES[canvas][2], seed=2 * index + mirror)
            played = list(play(detector, placed, frames, body))
            total.add(score_stream(truth, [out for out, _ in played], played[-1][1],
                                   body.options if body is not None else None))
    return total


def score_stream(truth: Dict[str, List[Box]], outputs: Sequence[List[Detection]],
                 bodies: Sequence[BodyLandmarks] = (),
                 body_options: Optional[BodyOptions] = None) -> PeopleRecall:
    """One placed photo's stream scored: recall on its last frame's detections, and
    within FACE_WITHIN / HAND_WITHIN frames of its start (`outputs`: each frame's
    detections, [] for a frame that gave none), false boxes on the last frame; with
    `body_options`, why each hand was missed, from the `bodies` that frame used."""
    out = outputs[-1] if outputs else []
    r = PeopleRecall(faces=len(truth["faces"]), hands=len(truth["hands"]), frames=1)
    r.faces_found = sum(found(b, out, FACE) for b in truth["faces"])
    r.faces_quick = sum(within(first_found(b, outputs, FACE), FACE_WITHIN)
                        for b in truth["faces"])
    for b in truth["hands"]:
        hit = found(b, out, HAND)
        first = first_found(b, outputs, HAND)
        quick = within(first, HAND_WITHIN)
        if first is not None:
            r.hand_first[first] = r.hand_first.get(first, 0) + 1
        r.hands_found += hit
        r.hands_quick += quick
        if body_options is not None and not hit:
            cause = why_missed(b, out, bodies, body_options, truth["faces"])
            r.missed[cause] = r.missed.get(cause, 0) + 1
        if not truth["faces"]:
            continue   # no face on the canvas to measure from
        counts = r.by_height.setdefault(hand_height(b, truth["faces"]), [0, 0, 0])
        counts[0] += 1
        counts[1] += hit
        counts[2] += quick
    r.false_hands = false_boxes(out, HAND, truth["hands"], truth["ignore"])
    r.false_faces = false_boxes(out, FACE, truth["faces"], truth["ignore"])
    return r
