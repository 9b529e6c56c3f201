"""The face and palm detectors of the mediapipe wheel, as ONNX (`make models`), with
our own decoding: SSD anchors, sigmoid scores, box decoding, weighted NMS, and the
region-to-image transform.

To reach people far away these models need the person large in their 192x192 input,
so the detector looks in three ways (see `MediapipeDetector.detect`): the whole frame,
overlapping tiles of it (for faces too small in the whole frame), and, for each
tracked face, a crop around it for the face and crops at arm's reach for the hands.
"""
from __future__ import annotations

import json
import math
import os
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

from ..boxes import FACE, HAND, Box, Detection
from .base import (Detector, ModelError, Region, SsdSpec, check_image, model_input, nms,
                   onnx_session, ssd_anchor_centres)
from .changes import ChangedRegions
from .landmarks import HandLandmarker, RotatedSquare, unit


FACE_FULL_RANGE = SsdSpec(192, (4,), interpolated_scale_aspect_ratio=0.0, num_coords=16)
FACE_SHORT_RANGE = SsdSpec(128, (8, 16, 16, 16), num_coords=16)
PALM = SsdSpec(192, (8, 16, 16, 16), num_coords=18)


def decode(raw_boxes: np.ndarray, raw_scores: np.ndarray, anchors: np.ndarray,
           spec: SsdSpec, threshold: float, keypoints: int = 0
           ) -> Tuple[np.ndarray, np.ndarray]:
    """Boxes (cx, cy, w, h, normalised to the model input), followed by the first
    `keypoints` keypoints (x, y each), and sigmoid scores of the anchors scoring at
    least `threshold`."""
    logits = np.clip(raw_scores.reshape(-1), -100.0, 100.0)  # mediapipe's score clipping
    scores = 0.5 * (1.0 + np.tanh(0.5 * logits))              # the sigmoid, overflow-free
    keep = scores >= threshold
    raw = raw_boxes.reshape(-1, spec.num_coords)[keep]
    boxes = raw[:, :4 + 2 * keypoints] / spec.input_size
    boxes[:, :2] += anchors[keep]
    boxes[:, 4::2] += anchors[keep][:, :1]
    boxes[:, 5::2] += anchors[keep][:, 1:]
    return boxes.astype(np.float32), scores[keep]


class SsdModel:
    """One ONNX SSD model (input [1, 3, S, S]) with its decoding."""

    def __init__(self, path: str, spec: SsdSpec, value_range: Tuple[float, float],
                 threads: int = 2, keypoints: int = 0):
        self.session = onnx_session(path, threads)
        self.keypoints = keypoints
        shape = self.session.get_inputs()[0].shape
        if list(shape[1:]) != [3, spec.input_size, spec.input_size]:
            raise ModelError("%s takes input %s, expected [1, 3, %d, %d]"
                             % (path, shape, spec.input_size, spec.input_size))
        self.spec = spec
        self.anchors = ssd_anchor_centres(spec)
        self.low, self.high = value_range
        self.input_name = self.session.get_inputs()[0].name

    def run(self, image: np.ndarray, region: Region, threshold: float
            ) -> Tuple[np.ndarray, np.ndarray]:
        """Boxes (image pixels; each followed by its `keypoints` keypoints) and scores
        found in one region of a BGR image."""
        x = model_input(region.sample(image, self.spec.input_size), self.low, self.high)
        raw_boxes, raw_scores = self.session.run(None, {self.input_name: x})
        boxes, scores = decode(raw_boxes, raw_scores, self.anchors, self.spec, threshold,
                               self.keypoints)
        return region.to_image(boxes), scores


CHANGE_REST = 30    # frames a change's look leaves its cells out of changes (scan_change)
PENDING_LOOKS = 4   # frames in a row a not-yet-confirmed hand's crop may take
PALM_KEYPOINTS = 3  # palm keypoints kept: wrist, index and middle finger knuckles


def hand_centre(palm: np.ndarray, shift: float) -> Tuple[float, float]:
    """The centre of the hand a palm detection (cx, cy, w, h, then its keypoints; image
    pixels) is the palm of: `shift` times its longer side from its centre toward the
    fingers (from the wrist's keypoint toward the middle finger's knuckle); one
    without those keypoints (a box alone), its centre."""
    if len(palm) < 4 + 2 * PALM_KEYPOINTS:
        return float(palm[0]), float(palm[1])
    up = fingerward(palm)
    reach = shift * max(float(palm[2]), float(palm[3]))
    return float(palm[0]) + reach * float(up[0]), float(palm[1]) + reach * float(up[1])


def fingerward(palm: np.ndarray) -> np.ndarray:
    """A palm detection's direction from its wrist's keypoint to its middle finger's
    knuckle (image up where they meet)."""
    return unit(np.asarray(palm[8:10], dtype=float) - np.asarray(palm[4:6], dtype=float))[0]


def palm_crop(palm: np.ndarray) -> RotatedSquare:
    """The hand landmark model's crop for a palm detection (cx, cy, w, h, then its
    keypoints; image pixels), as mediapipe Hands makes it: turned so that the wrist's
    keypoint lies below the middle finger's, shifted half the box's height toward the
    fingers, and 2.6 times its longer side."""
    cx, cy, w, h = (float(v) for v in palm[:4])
    up = fingerward(palm)
    centre = np.array([cx, cy]) + 0.5 * h * up
    return RotatedSquare(float(centre[0]), float(centre[1]), 2.6 * max(w, h),
                         float(up[0]), float(up[1]))


@dataclass(frozen=True)
class MediapipeOptions:
    models_dir: str = ""                # .models from `make models`
    face_model: str = "face_detection_full_range_sparse"
    # The face model for the crop around a tracked face (4 face sizes, the face a
    # quarter of it: the short-range model's selfie scale, 1.7 against 4.3 ms a run);
    # empty: face_model. The scans for newcomers keep face_model. The short-range one
    # was judged and not made the default: held-out false faces over a guard's
    # ceiling, one d435 pointing side wrong (README, "Two people in every frame").
    face_crop_model: str = ""
    palm_model: str = "palm_detection_full"  # finds more sideways fists than the lite one
    face_threshold: float = 0.5
    palm_threshold: float = 0.35
    nms_iou: float = 0.3
    # onnxruntime threads for the palm model (`threads` until 2026-12-23, which stays
    # the yolo backend's); with `parallel_looks` one, beside the face looks', so two
    # cores hold two model threads, not three. One alone was judged on 2026-12-24 and
    # not kept: less of a core and a shorter tail under load, but one run over 40 ms
    # (README, "The palm model on one thread"); with scan_change 10 too, the same
    # (README, "One palm thread and the scan where the image changed").
    palm_threads: int = 2
    # Its threads while another stage holds a core (Detector.cores_taken: the node's
    # body stage mid-run); 0: palm_threads. On two cores beside a body run, the palm
    # model's second thread waited for a core, and the run for it (README, "One palm
    # thread while the body stage runs").
    busy_palm_threads: int = 0
    # The face model is small: one thread runs it faster than two (3.0 against 3.4 ms).
    face_threads: int = 1
    hand_scale: float = 1.3             # palm box to hand box
    # The hand box's centre moved from the palm box's this many palm sides toward the
    # fingers (from the wrist keypoint toward the middle finger's knuckle), as mediapipe
    # Hands shifts its hand crop (drawn hands of the tuning photos: a median 0.40-0.43
    # sides along that axis); 0: the palm box's centre. 0.3 with hand_cover_nearest was
    # judged and not made the default: held-out false hands 10 % fewer, but 5 hands of
    # 1196 fewer (README, "The hand box toward the fingers").
    hand_shift: float = 0.0
    # Tiles per side of the scan for small (far) faces; 0: none; -1: from the image
    # size, the fewest whose side is at most max_tile pixels and the image's height.
    # The full-range face model finds faces down to ~15 px of its 192 px input, so a
    # 512 px tile finds 40 px faces (women 4.7 m away in 1280x720 frames: 93 % with
    # 3x3 tiles, 70 % with 2x2, which are 853 px). 640x480 2x2, 640x360 3x3, 1280x720
    # 3x3, 1920x1080 5x5.
    tiles: int = -1
    max_tile: float = 512.0
    tile_overlap: float = 0.25
    # Face-model runs a frame of that scan while nobody is tracked: the whole frame
    # and `scan_looks` - 1 tiles in turn; 0: every tile every frame. Up to 2x2 tiles
    # (896 px wide) the whole scan, as before; at 1280x720 its ten runs took 47 ms
    # on this host's slower phases, over a 30 Hz frame, so the frames after each
    # were dropped, and most when someone arrived (README, "Through the nodes'
    # topics"); five a frame cover the nine tiles in three frames.
    scan_looks: int = 5
    # Beside tracked faces, the scan's look goes to the scan tile with the largest
    # share of thumbnail cells (1/20 scale) changed by more than `scan_change` grey
    # levels since a look last covered them, where at least `scan_change_cells` did,
    # rather than to the round's: someone arriving is looked at where they came, not
    # when the round reaches their tile. Left out: the tracked faces' crops and the
    # legs below them (people moving), and for CHANGE_REST frames the cells such a
    # look covered, so a screen or a tree moving takes a look a second, not the
    # round's every one; a camera turning changes every cell, and the looks sweep the
    # tiles. 0: off, the round alone. Judged at 10 and not made the default: held-out
    # newcomers' faces by frame 10 306 -> 358 of 360 on the node's clock, but through
    # the nodes 21 frames dropped and a p95 of 54 ms in a run (README, "Looking where
    # the image changed"); with palm_threads 1 hands by frame 6 sooner, a p95 over
    # 40 ms still (README, "One palm thread and the scan where the image changed").
    scan_change: float = 0.0
    scan_change_cells: int = 6
    # The hand crops span from 0.2 past the face's centre line to 4.0 face sizes beside
    # it, and from 0.3 above its centre to 3.9 below: d435_pointing's pointing fists
    # lie 1.3-2.5 beside and 1.2-2.8 below, other people's raised hands level with the
    # face, which the crops of 3.8 at (1.9, 2.0), beginning 0.1 below the face's centre,
    # cut off; and the two crops overlap under the chin, where a crop that ends on the
    # centre line shows the palm model half a fist and the chin (d435 frame 00044).
    # Tuning photos of test/data/people and hagrid: hands 832 -> 884 of 1200, within 6
    # frames 736 -> 798, false hands 102 -> 78 in 780 frames (README "Benchmark").
    face_crop: float = 4.0              # face crop side, in face sizes
    # The crop of a face not yet confirmed (track_id 0), in face sizes; 0: face_crop.
    # The scan's first box of a newcomer is often half the face, too small a face for
    # the full-range model on a crop four such boxes wide. Off: 6 on the tuning halves
    # gained test/data/people's newcomers' faces by frame 10 (42 -> 50 of 60), lost
    # hagrid's (159 -> 156 of 180) and added false hands to both (README, "A wider
    # crop for a face not yet confirmed").
    unborn_face_crop: float = 0.0
    # And that crop at least this many of the scan tiles' sides (0: off; 1: the scale a
    # far newcomer was found at: the scan's tile found it, and four of its first boxes,
    # half the face, were too tight: test/data/people's frisbee thrower, found by a 512
    # px tile of 1280x720 at 0.67-0.79 every time, was found by one of six 210-255 px
    # crops).
    unborn_crop_tile: float = 0.0
    reach_crop: float = 4.2             # hand crop side, in face sizes
    reach: float = 1.9                  # hand crop centre beside the face, in face sizes
    drop: float = 1.8                   # and below it, in face sizes
    max_people: int = 4                 # tracked faces that get crops, biggest first
    # With more faces than `max_people`, the last crop goes to the biggest face not yet
    # confirmed (track_id 0) rather than to the smallest confirmed one: a newcomer
    # beside a crowd (test/data/people's skiers) was otherwise looked at only when the
    # scan came back to its tile, and died unborn between. The default since its
    # second judge (README, "`newcomer_slot`, judged again").
    newcomer_slot: bool = True
    # Model runs per frame while someone is tracked (see MediapipeDetector.looks).
    # 3 with `parallel_looks`: with two people tracked each face and the scan every
    # frame, in the time the frame waits for the palm look beside them; judged and not
    # kept, a held-out guard's false hands two over its ceiling (README, "A third
    # face look in the palm look's time").
    face_looks: int = 2
    hand_looks: int = 1
    # Beside someone tracked, a face not yet confirmed (a newcomer the scan found, a
    # track before its `min_hits`th match) is looked at every frame (several in turn),
    # on a frame whose looks going round leave it out taking a tracked face's look,
    # never the scan's: in turn with two tracked faces and the scan its crop was
    # looked at every other frame, so it was confirmed about twice as late as it was
    # found. Off: judged with body_face_looks and not kept, a held-out guard's false
    # hand more (README, "One face look beside the palm look").
    newcomer_face_look: bool = False
    # While someone is tracked, give the hand look only every other frame, and those
    # frames one face look (a face not yet confirmed, else the scan): the frame's time
    # is then about the larger of the two. Off by default: on d435_pointing's varied
    # stream it took the pipeline from 16.5 / 17.9 ms (median / p95) to 9.7 / 13.6 ms,
    # but on the other people of test/data/people hands fell from 80 to 72 % (faces
    # 94 -> 93 %; README "Benchmark").
    interleave: bool = False
    # The same, but only while the body stage sees both wrists of every tracked
    # person (its hands stand in for the palm model's on the frames between), so
    # the palm model still runs every frame for anyone the body stage does not see.
    body_interleave: bool = True
    # The face looks beside tracked faces go round their crops and the scan, and the
    # scan round its regions, by the looks each was given, not by the frame number.
    # By frame number, with `body_interleave`'s face looks on even frames and palm
    # looks on odd ones, a round of even length stood still: two tracked people and a
    # newcomer (four face looks going round two a frame) had only the first two, so
    # the scan and the newcomer's crop were never looked at on face frames; and the
    # scan's regions, taken by frame number on the frames the round reached the scan,
    # kept to one parity (1280x720's whole-frame look and four of its nine tiles
    # never, beside three tracked faces). The scan with nobody tracked yet (the whole
    # frame and `scan_looks` - 1 tiles a frame) is the same round: beside the first
    # faces found it goes on from the tile after its last (from the first tile again,
    # 1280x720's right-hand tiles came 16-20 frames after a cold start that found a
    # face at once). The palm look's round stays by frame number, so on odd frames one
    # hand crop of each person's two: by looks it went round all of them, and the
    # tuning photos' false hands rose 23 -> 29 (README, "Looks in turn by the looks
    # made"). Off: judged and not kept, held-out newcomers' faces by frame 10 two
    # fewer of 360 on the node's clock (hands by frame 10 +23, every face by frame 30).
    rounds_by_looks: bool = False
    # Only the scan's round by the scan's own looks (the face round by frame number, as
    # before; the scan with nobody tracked yet the same round, as with rounds_by_looks,
    # so beside the first faces found it goes on from the tile after its last). Beside
    # three or four tracked faces with the palm model every frame, the scan's look falls
    # on frames of one residue, and by frame number it took 1280x720's regions 1, 3, 5,
    # 7, 9 (three tracked) or 2, 4, 7, 9 (four) only, never the whole frame, so a
    # newcomer beside a crowd in the other tiles was found late. Screened and not
    # declared: newcomers' faces sooner, their hands later (README, "The scan's round by
    # its own looks").
    scan_by_looks: bool = False
    # While the body stage gives a face box for every tracked face (`faces_known`:
    # body_faces, each face on a body's nose and eyes, which stand in between looks), a
    # frame the palm model runs on that body_interleave leaves to face looks takes one
    # face look, not `face_looks`: every other frame the scan (or a face not yet
    # confirmed), on the others the tracked faces' crops in turn, as
    # body_interleave's palm frames do: with a wrist hidden (the palm model every
    # frame) two face looks and a palm look were 65 % of d435_two_people's frames.
    # Off: judged with newcomer_face_look and not kept, a held-out guard's false hand
    # more, and no p95 gain shown through the nodes (README, "One face look beside the
    # palm look").
    body_face_looks: bool = False
    # Before a hand track is born on a palm box (with the body stage on), the hand
    # landmark model looks at that box on mediapipe Hands' crop from the palm
    # (turned by its wrist and middle-finger keypoints); if it sees no hand there
    # (presence under `palm_presence`), the track waits, unborn, and is looked at again
    # at its next palm box: knees, pouches and poles, most false hands left once the
    # body stage's wrists are checked. A look a birth, so a tracked hand costs nothing
    # (15 looks in 480 frames of d435_pointing's varied stream, 5 ms each). 0.25 rather
    # than mediapipe's 0.5: on the tuning photos hands 50 against 48 %, false hands 0.33
    # against 0.31 a frame (README).
    palm_check: bool = True
    palm_check_model: str = "hand_landmark_lite"
    palm_presence: float = 0.25
    # A palm box the palm check sees a hand in with at least this presence is born on
    # its first match, not its `hand_min_hits`th: two models saw a hand there, as
    # `quick_birth` does for a landmark hand. Off (0): 0.9 judged and not kept, held-out
    # hands within 6 frames more (side by side 652 -> 685 of 1030) but the looks took
    # the detector's per-frame p95 over its 25 ms target on d435_pointing and
    # d435_two_people (README, "A palm box two models saw, born at once").
    quick_palm_presence: float = 0.0
    # The frame's palm-model look runs in a thread of its own beside its face looks
    # (on a frame without one, every other face look does), onnxruntime letting go of
    # Python's lock while a model runs: the frame costs about the longer of the two,
    # not their sum. The same runs on the same crops, so the same boxes. Off: judged
    # twice with `palm_threads` 1 and not kept: through the nodes the two cores are
    # full with the body stage and the pointing node beside it, and the two-people p95
    # was not lower (README, "The palm look beside the face looks" and "..., judged
    # again"); an option for whoever wants the time in-process.
    parallel_looks: bool = False
    # A face just born (a track id new to the detector) has its two hand crops
    # looked at first by the palm look, once each, before the round goes on (after
    # a crop confirming a new hand, as ever): in the round of every born face's two
    # crops, a newcomer beside two tracked people had its hand crops looked at one
    # frame in six, so a raised hand the palm model sees at once waited for its turn.
    newborn_hand_looks: bool = False

    def __post_init__(self):
        if self.face_looks < 1 or self.hand_looks < 1 or self.max_people < 1:
            raise ValueError("face_looks, hand_looks and max_people must be at least 1")
        if not (0.0 <= self.palm_presence <= 1.0 and 0.0 <= self.quick_palm_presence <= 1.0):
            raise ValueError("palm_presence and quick_palm_presence must be in [0, 1]")
        if self.scan_looks < 0 or self.scan_looks == 1:
            raise ValueError("scan_looks must be 0 (the whole scan) or at least 2 (the "
                             "whole frame and a tile)")
        if not self.unborn_face_crop >= 0:
            raise ValueError("unborn_face_crop must be 0 (face_crop) or a side in face sizes")
        if self.busy_palm_threads < 0:
            raise ValueError("busy_palm_threads must be >= 0 (0: palm_threads)")
        if not (self.hand_scale > 0 and 0.0 <= self.hand_shift <= 1.0):
            raise ValueError("hand_scale must be > 0 and hand_shift in [0, 1] palm sides")
        if self.scan_change < 0 or self.scan_change_cells < 1:
            raise ValueError("scan_change must be >= 0 (0: off) and scan_change_cells >= 1")
        if self.tiles < -1 or self.max_tile < 64 or not 0.0 <= self.tile_overlap < 1.0:
            raise ValueError("tiles must be -1 (auto), 0 or more, max_tile at least 64 and "
                             "tile_overlap in [0, 1)")

    def tiles_for(self, width: int, height: int) -> int:
        """Tiles per side for an image of this size."""
        if self.tiles >= 0:
            return self.tiles
        # side = longest / (n - (n - 1) * overlap) <= max_tile, and 2x2 at least: in
        # small images the tiles still enlarge far faces for the model.
        # And no taller than the image: 640x360's 2x2 tiles were 366 px, two tiles
        # each looked at twice (rows 6 px apart), at 640x480's scale for faces a
        # quarter smaller (1280x720 halved); 3x3 there (256 px; tuning photos at
        # 640x360: faces 258 -> 274 of 290, README "Scan tiles no taller than the image").
        longest, shortest = max(width, height), min(width, height)
        side = min(self.max_tile, shortest) if shortest > 0 else self.max_tile
        need = (longest / side - self.tile_overlap) / (1.0 - self.tile_overlap)
        return max(2, math.ceil(need - 1e-9))


class MediapipeDetector(Detector):
    pool: Optional[ThreadPoolExecutor] = None   # the looks' second thread (parallel_looks)
    # With rounds_by_looks: the rounds of the face crops and scan beside tracked
    # faces made, and the scan's next region.
    face_turn = scan_turn = 0
    whole_scan: Optional[Region] = None   # the scan's whole frame, beside its tiles
    scan_changed: Optional[Region] = None   # this frame's scan tile, chosen by a change
    face_crops: Sequence[Region] = ()       # this frame's crops of the faces looked at
    busy_palm: Optional[SsdModel] = None    # the palm model on busy_palm_threads

    def __init__(self, options: MediapipeOptions):
        self.options = options
        manifest_path = os.path.join(options.models_dir, "manifest.json")
        try:
            with open(manifest_path) as f:
                manifest = json.load(f)["models"]
        except (OSError, ValueError, KeyError) as why:
            raise ModelError("no model manifest at %s (run `make models`): %s"
                             % (manifest_path, why)) from why
        specs = {"face_detection_full_range_sparse": FACE_FULL_RANGE,
                 "face_detection_short_range": FACE_SHORT_RANGE,
                 "palm_detection_lite": PALM, "palm_detection_full": PALM}
        def load(name: str, threads: int) -> SsdModel:
            return SsdModel(os.path.join(options.models_dir, name + ".onnx"), specs[name],
                            tuple(manifest[name]["input_range"]), threads,
                            PALM_KEYPOINTS if name == options.palm_model else 0)

        models = {}
        for name, threads in ((options.face_model, options.face_threads),
                              (options.palm_model, options.palm_threads),
                              (options.face_crop_model, options.face_threads)):
            if not name or name in models:
                continue   # no crop model of its own, or the face model again
            if name not in specs or name not in manifest:
                raise ModelError("unknown model %r (have %s)" % (name, sorted(manifest)))
            if name != options.palm_model and specs[name] is PALM:
                raise ModelError("%r is a palm model, not a face model" % name)
            models[name] = load(name, threads)
        self.face, self.palm = models[options.face_model], models[options.palm_model]
        # The same palm model on busy_palm_threads, for frames beside a body run.
        self.busy_palm = (load(options.palm_model, options.busy_palm_threads)
                          if options.busy_palm_threads not in (0, options.palm_threads)
                          else None)
        self.face_crop = models[options.face_crop_model or options.face_model]
        self.palm_checker = (HandLandmarker(os.path.join(
            options.models_dir, options.palm_check_model + ".onnx"), options.face_threads)
            if options.palm_check else None)
        self.pool = (ThreadPoolExecutor(1, thread_name_prefix="looks")
                     if options.parallel_looks else None)
        self.frame = 0
        self.pending_streak = 0   # frames in a row spent confirming a new hand
        # Each born face's hand crops given their first look (newborn_hand_looks).
        self.newborn_looks: Dict[int, int] = {}
        self.changes = ChangedRegions(options.scan_change, options.scan_change_cells)
        self.image = None         # the last frame, and its palm boxes (hand box: the
        self.palms: Dict[Box, np.ndarray] = {}   # palm's box and keypoints): is_hand
        self.presences: Dict[Box, float] = {}    # and the palm check's look at each

    def reset(self) -> None:
        self.frame = 0  # the round-robin of crops and scans starts again
        self.face_turn = self.scan_turn = 0
        self.pending_streak = 0
        self.newborn_looks = {}
        self.image, self.palms, self.presences = None, {}, {}
        self.changes.reset()
        self.scan_changed = None

    # --- where to look ----------------------------------------------------------------
    def scan_regions(self, width: int, height: int) -> List[Region]:
        """The whole frame and overlapping tiles, for new and far-away faces."""
        regions = [Region.whole(width, height)]
        n = self.options.tiles_for(width, height)
        if n >= 2:
            side = max(width, height) / (n - (n - 1) * self.options.tile_overlap)
            for i in range(n):
                for j in range(n):
                    cx = side / 2 + i * (width - side) / (n - 1)
                    cy = side / 2 + j * (height - side) / (n - 1)
                    regions.append(Region(cx, cy, side))
        return regions

    def person_regions(self, face: Box, unborn: bool = False, least: float = 0.0
                       ) -> Tuple[Region, List[Region]]:
        """A crop for the face (`unborn_face_crop` for a face not yet confirmed, and
        at least `least` px wide), and two crops at arm's reach, one on either side of
        the face and reaching below it, for the hands."""
        o = self.options
        size = max(face.width, face.height)
        crop = o.unborn_face_crop if unborn and o.unborn_face_crop > 0 else o.face_crop
        face_region = Region(face.cx, face.cy, max(crop * size, least if unborn else 0.0))
        hands = [Region(face.cx + side * o.reach * size, face.cy + o.drop * size,
                        o.reach_crop * size) for side in (-1.0, 1.0)]
        return face_region, hands

    # --- detection --------------------------------------------------------------------
    def looks(self, width: int, height: int, faces: Sequence[Detection],
              hands: Sequence[Detection] = (), hands_known: bool = False,
              faces_known: bool = False) -> Tuple[List[Region], List[Region]]:
        """This frame's face and palm regions, within a fixed budget of model runs.

        With nobody tracked: the whole frame and the tiles (`scan_looks` a frame), for faces
        (hands only matter beside a face). With tracked faces: `face_looks` face-model runs
        per frame, taken in turn from each face's crop and the scan regions (newcomers), and
        `hand_looks` palm-model runs taken in turn from the two hand crops of each born
        face, except that a crop holding a hand the tracker has seen but not yet confirmed
        (`hands`, id 0) is looked at again on the next frames, so a raised hand is confirmed
        in `min_hits` frames rather than twice that (for at most `PENDING_LOOKS` frames in a
        row, so a flickering false hand cannot starve the other crop); with
        `newcomer_face_look`, a face not yet confirmed beside a tracked one has a look
        every frame, a tracked face's. The palm model costs
        three times the face model, so this budget, not the number of tracks, sets the frame
        time; the tracker carries boxes between looks. With `interleave`, or
        `body_interleave` and `hands_known` (the body stage sees every tracked person's
        wrists), the palm model runs only on every other frame; with `body_face_looks`
        and `faces_known` (it gives every tracked face too), a frame the palm model
        runs on takes one face look."""
        o = self.options
        scans = self.scan_regions(width, height)
        # The whole frame, where there are tiles: shrunk to the model's input it hides
        # the far faces a tile finds, so it marks no cell looked at (`scan_change`).
        self.whole_scan = scans[0] if len(scans) > 1 else None
        self.face_crops = []
        by_looks = o.rounds_by_looks
        scan_by_looks = by_looks or o.scan_by_looks
        if not faces:
            if not o.scan_looks or len(scans) <= o.scan_looks:
                return self._looked(scans), []
            if not scan_by_looks:
                return self._looked(scans[:1] + self._in_turn(scans[1:], o.scan_looks - 1,
                                                              self.frame)), []
            # The whole frame and the next tiles of the one round of the scan, which
            # goes on beside the first faces found from the tile after the last.
            ahead = [(self.scan_turn + i) % len(scans) for i in range(len(scans))]
            tiles = [i for i in ahead if i][:o.scan_looks - 1]
            self.scan_turn = tiles[-1] + 1
            return self._looked(scans[:1] + [scans[i] for i in tiles]), []
        scan = scans[(self.scan_turn if scan_by_looks else self.frame) % len(scans)]
        regions = self.faces_regions(faces, scans)
        self.face_crops = [face for face, _ in regions]
        self.scan_changed = None
        if o.scan_change > 0:
            tiles = scans[1:] or scans   # the tiles only (see whole_scan)
            people = [r for face, hands in regions for r in [face] + hands]
            changed = self.changes.most_changed(tiles, people + [legs(f.box) for f in faces])
            if changed is not None:
                scan = self.scan_changed = tiles[changed]
        face_cycle = [face for face, _ in regions] + [scan]
        born = [r for f, r in zip(faces, regions) if f.track_id] or regions
        hand_cycle = [crop for _, crops in born for crop in crops]
        pending = [crop for crop in hand_cycle
                   if any(h.track_id == 0 and abs(h.box.cx - crop.cx) <= crop.side / 2
                          and abs(h.box.cy - crop.cy) <= crop.side / 2 for h in hands)]
        unborn = [region for f, (region, _) in zip(faces, regions) if not f.track_id]
        face_regions = self._in_turn(face_cycle, o.face_looks,
                                     self.face_turn if by_looks else self.frame)
        if o.newcomer_face_look and unborn and not any(r in unborn for r in face_regions):
            # The look of a tracked face, not the scan's: newcomers still found as often.
            tracked = [i for i, r in enumerate(face_regions) if r is not face_cycle[-1]]
            if tracked:   # each tracked face's turn to give its look, by frame pairs
                face_regions[tracked[self.frame // 2 % len(tracked)]] = \
                    unborn[self.frame % len(unborn)]
        settled = ((o.interleave or (o.body_interleave and hands_known))
                   and any(f.track_id for f in faces))
        if settled and self.frame % 2 == 0:
            # Someone tracked: faces on even frames, hands on odd ones.
            self.face_turn += 1
            return self._scanned(face_regions, scan), []
        newborn = self.newborn_crops(faces, regions) if o.newborn_hand_looks else []
        if pending and self.pending_streak < PENDING_LOOKS:
            self.pending_streak += 1
            hand_regions = pending[:o.hand_looks]
        elif newborn:
            self.pending_streak = 0
            hand_regions = [crop for _, crop in newborn[:o.hand_looks]]
            for track_id, _ in newborn[:o.hand_looks]:
                self.newborn_looks[track_id] += 1
        else:
            self.pending_streak = 0
            hand_regions = self._in_turn(hand_cycle, o.hand_looks, self.frame)
        if settled or (o.body_face_looks and faces_known and self.frame % 2 == 0):
            # One face look on these frames too: a face not yet confirmed (a newcomer),
            # else the scan, so newcomers are found as often as without interleaving.
            look = unborn[self.frame // 2 % len(unborn)] if unborn else scan
            return self._scanned([look], scan), hand_regions
        if o.body_face_looks and faces_known:
            # The palm model every frame (a wrist hidden): the tracked faces' crops in
            # turn on the frames between, the body's face boxes standing in for them.
            return [regions[self.frame // 2 % len(regions)][0]], hand_regions
        self.face_turn += 1
        return self._scanned(face_regions, scan), hand_regions

    def newborn_crops(self, faces: Sequence[Detection],
                      regions: Sequence[Tuple[Region, List[Region]]]
                      ) -> List[Tuple[int, Region]]:
        """The hand crops of born faces not yet looked at since their birth, with
        their faces' track ids, in the faces' order (`newborn_hand_looks`); the
        tracks no longer looked at are forgotten."""
        ids = [f.track_id for f in faces if f.track_id]
        self.newborn_looks = {t: self.newborn_looks.get(t, 0) for t in ids}
        return [(f.track_id, crops[self.newborn_looks[f.track_id]])
                for f, (_, crops) in zip(faces, regions)
                if f.track_id and self.newborn_looks[f.track_id] < len(crops)]

    def _scanned(self, face_regions: List[Region], scan: Region) -> List[Region]:
        """`face_regions`, the scan's round gone on if they hold its region."""
        if any(r is scan for r in face_regions):
            self.scan_turn += 1
            self._looked([scan], by_change=scan is self.scan_changed)
        return face_regions

    def _looked(self, scans: List[Region], by_change: bool = False) -> List[Region]:
        """`scans`, the cells of those that are tiles (or of the whole frame where
        there are none) marked as looked at (`scan_change`; `by_change`: a change
        chose them)."""
        if self.options.scan_change > 0:
            for region in scans:
                if region is not self.whole_scan:
                    self.changes.looked(region, CHANGE_REST if by_change else 0)
        return scans

    def faces_regions(self, faces: Sequence[Detection], scans: Sequence[Region]
                      ) -> List[Tuple[Region, List[Region]]]:
        """Each face's `person_regions`: a face not yet confirmed (no track id) gets
        its crop at least `unborn_least` of the scan's regions wide."""
        least = self.unborn_least(scans)
        return [self.person_regions(f.box, not f.track_id, least) for f in faces]

    def unborn_least(self, scans: Sequence[Region]) -> float:
        """The least side of a crop of a face not yet confirmed: with
        `unborn_crop_tile`, that many of the scan's tiles' sides (none without tiles)."""
        tiles = len(scans) > 1
        return self.options.unborn_crop_tile * scans[-1].side if tiles else 0.0

    def _in_turn(self, cycle: List[Region], count: int, turn: int) -> List[Region]:
        """The `turn`th `count` regions of `cycle`, going round it."""
        start = turn * count
        return [cycle[(start + i) % len(cycle)] for i in range(min(count, len(cycle)))]

    def detect(self, image: np.ndarray, hints: Sequence[Detection] = (),
               hands_known: bool = False, faces_known: bool = False) -> List[Detection]:
        """Faces and hands, looking where `looks` says (hints: the tracker's boxes)."""
        o = self.options
        image = check_image(image)
        height, width = image.shape[:2]
        faces = self.faces_looked([h for h in hints if h.label == FACE])
        if o.scan_change > 0:
            self.changes.see(image)
        face_regions, hand_regions = self.looks(width, height, faces,
                                                [h for h in hints if h.label == HAND],
                                                hands_known, faces_known)
        self.frame += 1
        kept = {}
        crops = self.face_crops   # those `looks` chose from (the face_crop model's looks)
        looks = [(self.face_crop if region in crops else self.face, region, o.face_threshold)
                 for region in face_regions]
        palm = (self.busy_palm if self.busy_palm is not None and hand_regions
                and self.cores_taken() else self.palm)
        looks += [(palm, region, o.palm_threshold) for region in hand_regions]
        found_in = self.run_looks(image, looks)
        faces_found = len(face_regions)
        for label, found in ((FACE, found_in[:faces_found]), (HAND, found_in[faces_found:])):
            if found:
                kept[label] = nms(np.concatenate([b for b, _ in found]),
                                  np.concatenate([s for _, s in found]), o.nms_iou,
                                  weighted=True)
        out = []
        face_boxes = kept.get(FACE, (np.zeros((0, 4)), None))[0]
        # A tracked face this frame did not look at is where the tracker holds it. One
        # it looked at is where the face model found it, or nowhere: the face model
        # sometimes takes a raised fist for a face for a few frames, and that track's
        # box must not then drop the fist's palm box (d435_pointing without the body
        # stage: pointing fists at 2.1 m 50 -> 93 %).
        unseen = [f for f, crop in zip(faces, crops) if crop not in face_regions]
        face_boxes = np.concatenate([face_boxes, np.array(
            [[f.box.cx, f.box.cy, f.box.width, f.box.height] for f in unseen]).reshape(-1, 4)])
        self.image, self.palms, self.presences = image, {}, {}
        for label, scale in ((FACE, 1.0), (HAND, o.hand_scale)):
            if label not in kept:
                continue
            for row, score in zip(*kept[label]):
                cx, cy, w, h = row[:4]
                if label == HAND and _inside_any(cx, cy, face_boxes):
                    continue  # the palm model's favourite mistake: a face
                size = max(w, h) * scale  # square, as the models' boxes are
                if label == HAND and o.hand_shift:
                    cx, cy = hand_centre(row, o.hand_shift)
                box = Box(float(cx), float(cy), float(size), float(size))
                out.append(Detection(label, box, float(score)))
                if label == HAND:
                    self.palms[box] = row
        return out

    def faces_looked(self, faces: Sequence[Detection]) -> List[Detection]:
        """The faces that get crops: confirmed ones biggest first, then those not yet
        confirmed, `max_people` in all (with `newcomer_slot`, the biggest unconfirmed
        one in the last place where the confirmed would fill them all)."""
        o = self.options
        ordered = sorted(faces, key=lambda d: (d.track_id == 0, -d.box.width))
        looked = ordered[:o.max_people]
        unborn = [f for f in ordered[o.max_people:] if not f.track_id]
        # Confirmed faces sort first: the last looked at is confirmed only if all are.
        if o.newcomer_slot and unborn and looked[-1].track_id:
            looked[-1] = unborn[0]
        return looked

    def run_looks(self, image: np.ndarray, looks: Sequence[Tuple[SsdModel, Region, float]]
                  ) -> List[Tuple[np.ndarray, np.ndarray]]:
        """Each look's (model, region, threshold) boxes and scores, in order; with
        `parallel_looks`, the palm model's in the pool's thread beside the face
        model's (with no palm look, every other face look there)."""
        def run(some: Sequence[Tuple[SsdModel, Region, float]]):
            return [model.run(image, region, threshold) for model, region, threshold in some]

        beside = [i for i, (model, _, _) in enumerate(looks)
                  if model is self.palm or model is self.busy_palm]
        if len(beside) in (0, len(looks)):
            beside = list(range(1, len(looks), 2))
        pool = self.pool
        if pool is None or not beside:
            return run(looks)
        try:
            later: Future = pool.submit(run, [looks[i] for i in beside])
        except RuntimeError:   # closed: a node shutting down finishes its frame alone
            return run(looks)
        here = [i for i in range(len(looks)) if i not in beside]
        found = dict(zip(here, run([looks[i] for i in here])))
        found.update(zip(beside, later.result()))
        return [found[i] for i in range(len(looks))]

    def close(self) -> None:
        """Ends the looks' thread (`parallel_looks`); later frames look in turn."""
        pool, self.pool = self.pool, None
        if pool is not None:
            pool.shutdown(wait=False)

    @property
    def uses_faces_known(self) -> bool:
        return self.options.body_face_looks

    def is_hand(self, detection: Detection) -> bool:
        """With `palm_check`, a palm box of the last frame must have the hand landmark
        model see a hand in it; every other detection is taken as it is."""
        presence = self.palm_check_presence(detection)
        return presence is None or presence >= self.options.palm_presence

    def is_sure_hand(self, detection: Detection) -> bool:
        """With `quick_palm_presence`, a palm box of the last frame the palm check
        sees a hand in with at least that presence."""
        sure = self.options.quick_palm_presence
        presence = self.palm_check_presence(detection) if sure else None
        return presence is not None and presence >= sure

    def palm_check_presence(self, detection: Detection) -> Optional[float]:
        """The palm check's hand presence on a palm box of the last frame (one look a
        box, kept for the frame); None without the check or for any other box."""
        palm = self.palms.get(detection.box) if detection.label == HAND else None
        if self.palm_checker is None or palm is None:
            return None
        if detection.box not in self.presences:
            self.presences[detection.box] = self.palm_checker.landmarks(
                self.image, palm_crop(palm)).presence
        return self.presences[detection.box]


def legs(face: Box) -> Region:
    """A square from the hand crops' lower edge (3.5 face sizes below the face's
    centre) to a standing person's feet (8.5)."""
    size = max(face.width, face.height)
    return Region(face.cx, face.cy + 6.0 * size, 5.0 * size)


def _inside_any(x: float, y: float, boxes: np.ndarray) -> bool:
    return bool(np.any((np.abs(boxes[:, 0] - x) <= boxes[:, 2] / 2)
                       & (np.abs(boxes[:, 1] - y) <= boxes[:, 3] / 2)))
