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
from dataclasses import dataclass
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

from ..boxes import FACE, HAND, Box, Detection
from .base import (Detector, ModelError, Region, SsdSpec, check_image, model_input, nms,
                   onnx_session, ssd_anchor_centres)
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


PENDING_LOOKS = 4   # frames in a row a not-yet-confirmed hand's crop may take
PALM_KEYPOINTS = 3  # palm keypoints kept: wrist, index and middle finger knuckles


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
    # ceiling, one d435 pointing side wrong (docs/benchmark.md, "Two people in every frame").
    face_crop_model: str = ""
    palm_model: str = "palm_detection_full"  # finds more sideways fists than the lite one
    face_threshold: float = 0.5
    palm_threshold: float = 0.35
    nms_iou: float = 0.3
    # onnxruntime threads for the palm model (`threads` until 2026-12-23, which stays
    # the yolo backend's). One was judged on 2026-12-24 and not kept: less of a core
    # and a shorter tail under load, but one run over 40 ms (docs/benchmark.md, "The palm model
    # on one thread").
    palm_threads: int = 2
    # The face model is small: one thread runs it faster than two (3.0 against 3.4 ms).
    face_threads: int = 1
    hand_scale: float = 1.3             # palm box to hand box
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
    # were dropped, and most when someone arrived (docs/benchmark.md, "Through the nodes'
    # topics"); five a frame cover the nine tiles in three frames.
    scan_looks: int = 5
    # The hand crops span from 0.2 past the face's centre line to 4.0 face sizes beside
    # it, and from 0.3 above its centre to 3.9 below: d435_pointing's pointing fists
    # lie 1.3-2.5 beside and 1.2-2.8 below, other people's raised hands level with the
    # face, which the crops of 3.8 at (1.9, 2.0), beginning 0.1 below the face's centre,
    # cut off; and the two crops overlap under the chin, where a crop that ends on the
    # centre line shows the palm model half a fist and the chin (d435 frame 00044).
    # Tuning photos of test/data/people and hagrid: hands 832 -> 884 of 1200, within 6
    # frames 736 -> 798, false hands 102 -> 78 in 780 frames (docs/benchmark.md).
    face_crop: float = 4.0              # face crop side, in face sizes
    reach_crop: float = 4.2             # hand crop side, in face sizes
    reach: float = 1.9                  # hand crop centre beside the face, in face sizes
    drop: float = 1.8                   # and below it, in face sizes
    max_people: int = 4                 # tracked faces that get crops, biggest first
    # With more faces than `max_people`, the last crop goes to the biggest face not yet
    # confirmed (track_id 0) rather than to the smallest confirmed one: a newcomer
    # beside a crowd (test/data/people's skiers) was otherwise looked at only when the
    # scan came back to its tile, and died unborn between. The default since its
    # second judge (docs/benchmark.md, "`newcomer_slot`, judged again").
    newcomer_slot: bool = True
    # Model runs per frame while someone is tracked (see MediapipeDetector.looks).
    face_looks: int = 2
    hand_looks: int = 1
    # While someone is tracked, give the hand look only every other frame, and those
    # frames one face look (a face not yet confirmed, else the scan): the frame's time
    # is then about the larger of the two. Off by default: on d435_pointing's varied
    # stream it took the pipeline from 16.5 / 17.9 ms (median / p95) to 9.7 / 13.6 ms,
    # but on the other people of test/data/people hands fell from 80 to 72 % (faces
    # 94 -> 93 %; docs/benchmark.md).
    interleave: bool = False
    # The same, but only while the body stage sees both wrists of every tracked
    # person (its hands stand in for the palm model's on the frames between), so
    # the palm model still runs every frame for anyone the body stage does not see.
    body_interleave: bool = True
    # Before a hand track is born on a palm box (with the body stage on), the hand
    # landmark model looks at that box on mediapipe Hands' crop from the palm
    # (turned by its wrist and middle-finger keypoints); if it sees no hand there
    # (presence under `palm_presence`), the track waits, unborn, and is looked at again
    # at its next palm box: knees, pouches and poles, most false hands left once the
    # body stage's wrists are checked. A look a birth, so a tracked hand costs nothing
    # (15 looks in 480 frames of d435_pointing's varied stream, 5 ms each). 0.25 rather
    # than mediapipe's 0.5: on the tuning photos hands 50 against 48 %, false hands 0.33
    # against 0.31 a frame (docs/benchmark.md).
    palm_check: bool = True
    palm_check_model: str = "hand_landmark_lite"
    palm_presence: float = 0.25
    # A palm box the palm check sees a hand in with at least this presence is born on
    # its first match, not its `hand_min_hits`th: two models saw a hand there, as
    # `quick_birth` does for a landmark hand (0: off). Asked once a track, not of a box
    # on a hand already reported nor while every face has two (the pipeline's `quick`).
    # 0.9 judged twice, not kept: without those limits the looks cost the frame 4-8 ms
    # at the p95 on the man's recordings; with them, held-out hands within 6 frames
    # three side by side 651 -> 683 of 1030, but false hands 93 -> 98 in 270 frames
    # (docs/benchmark.md, "A palm box two models saw, born at once", "..., judged again").
    quick_palm_presence: float = 0.0

    def __post_init__(self):
        if self.face_looks < 1 or self.hand_looks < 1 or self.max_people < 1:
            raise ValueError("face_looks, hand_looks and max_people must be at least 1")
        if not (0.0 <= self.palm_presence <= 1.0 and 0.0 <= self.quick_palm_presence <= 1.0):
            raise ValueError("palm_presence and quick_palm_presence must be in [0, 1]")
        if self.scan_looks < 0 or self.scan_looks == 1:
            raise ValueError("scan_looks must be 0 (the whole scan) or at least 2 (the "
                             "whole frame and a tile)")
        if not self.hand_scale > 0:
            raise ValueError("hand_scale must be > 0")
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
        # 640x360: faces 258 -> 274 of 290, docs/benchmark.md, "Scan tiles no taller than
        # the image").
        longest, shortest = max(width, height), min(width, height)
        side = min(self.max_tile, shortest) if shortest > 0 else self.max_tile
        need = (longest / side - self.tile_overlap) / (1.0 - self.tile_overlap)
        return max(2, math.ceil(need - 1e-9))


class MediapipeDetector(Detector):
    face_crops: Sequence[Region] = ()       # this frame's crops of the faces looked at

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
        self.face_crop = models[options.face_crop_model or options.face_model]
        self.palm_checker = (HandLandmarker(os.path.join(
            options.models_dir, options.palm_check_model + ".onnx"), options.face_threads)
            if options.palm_check else None)
        self.frame = 0
        self.pending_streak = 0   # frames in a row spent confirming a new hand
        self.image = None         # the last frame, and its palm boxes (hand box: the
        self.palms: Dict[Box, np.ndarray] = {}   # palm's box and keypoints): is_hand
        self.presences: Dict[Box, float] = {}    # and the palm check's look at each

    def reset(self) -> None:
        self.frame = 0  # the round-robin of crops and scans starts again
        self.pending_streak = 0
        self.image, self.palms, self.presences = None, {}, {}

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

    def person_regions(self, face: Box) -> Tuple[Region, List[Region]]:
        """A crop for the face, and two crops at arm's reach, one on either side of the
        face and reaching below it, for the hands."""
        o = self.options
        size = max(face.width, face.height)
        hands = [Region(face.cx + side * o.reach * size, face.cy + o.drop * size,
                        o.reach_crop * size) for side in (-1.0, 1.0)]
        return Region(face.cx, face.cy, o.face_crop * size), hands

    # --- detection --------------------------------------------------------------------
    def looks(self, width: int, height: int, faces: Sequence[Detection],
              hands: Sequence[Detection] = (), hands_known: bool = False
              ) -> Tuple[List[Region], List[Region]]:
        """This frame's face and palm regions, within a fixed budget of model runs.

        With nobody tracked: the whole frame and the tiles (`scan_looks` a frame), for faces
        (hands only matter beside a face). With tracked faces: `face_looks` face-model runs
        per frame, taken in turn from each face's crop and the scan regions (newcomers), and
        `hand_looks` palm-model runs taken in turn from the two hand crops of each born
        face, except that a crop holding a hand the tracker has seen but not yet confirmed
        (`hands`, id 0) is looked at again on the next frames, so a raised hand is confirmed
        in `min_hits` frames rather than twice that (for at most `PENDING_LOOKS` frames in a
        row, so a flickering false hand cannot starve the other crop). The palm model costs
        three times the face model, so this budget, not the number of tracks, sets the frame
        time; the tracker carries boxes between looks. With `interleave`, or
        `body_interleave` and `hands_known` (the body stage sees every tracked person's
        wrists), the palm model runs only on every other frame."""
        o = self.options
        scans = self.scan_regions(width, height)
        self.face_crops = []
        if not faces:
            if not o.scan_looks or len(scans) <= o.scan_looks:
                return scans, []
            return scans[:1] + self._in_turn(scans[1:], o.scan_looks - 1, self.frame), []
        scan = scans[self.frame % len(scans)]
        regions = [self.person_regions(f.box) for f in faces]
        self.face_crops = [face for face, _ in regions]
        face_cycle = [face for face, _ in regions] + [scan]
        born = [r for f, r in zip(faces, regions) if f.track_id] or regions
        hand_cycle = [crop for _, crops in born for crop in crops]
        pending = [crop for crop in hand_cycle
                   if any(h.track_id == 0 and abs(h.box.cx - crop.cx) <= crop.side / 2
                          and abs(h.box.cy - crop.cy) <= crop.side / 2 for h in hands)]
        unborn = [region for f, (region, _) in zip(faces, regions) if not f.track_id]
        face_regions = self._in_turn(face_cycle, o.face_looks, self.frame)
        settled = ((o.interleave or (o.body_interleave and hands_known))
                   and any(f.track_id for f in faces))
        if settled and self.frame % 2 == 0:
            # Someone tracked: faces on even frames, hands on odd ones.
            return face_regions, []
        if pending and self.pending_streak < PENDING_LOOKS:
            self.pending_streak += 1
            hand_regions = pending[:o.hand_looks]
        else:
            self.pending_streak = 0
            hand_regions = self._in_turn(hand_cycle, o.hand_looks, self.frame)
        if settled:
            # One face look on these frames too: a face not yet confirmed (a newcomer),
            # else the scan, so newcomers are found as often as without interleaving.
            return [unborn[self.frame // 2 % len(unborn)] if unborn else scan], hand_regions
        return face_regions, hand_regions

    def _in_turn(self, cycle: List[Region], count: int, turn: int) -> List[Region]:
        """The `turn`th `count` regions of `cycle`, going round it."""
        start = turn * count
        return [cycle[(start + i) % len(cycle)] for i in range(min(count, len(cycle)))]

    def detect(self, image: np.ndarray, hints: Sequence[Detection] = (),
               hands_known: bool = False) -> List[Detection]:
        """Faces and hands, looking where `looks` says (hints: the tracker's boxes)."""
        o = self.options
        image = check_image(image)
        height, width = image.shape[:2]
        faces = self.faces_looked([h for h in hints if h.label == FACE])
        face_regions, hand_regions = self.looks(width, height, faces,
                                                [h for h in hints if h.label == HAND],
                                                hands_known)
        self.frame += 1
        kept = {}
        crops = self.face_crops   # those `looks` chose from (the face_crop model's looks)
        looks = [(self.face_crop if region in crops else self.face, region, o.face_threshold)
                 for region in face_regions]
        looks += [(self.palm, region, o.palm_threshold) for region in hand_regions]
        found_in = [model.run(image, region, threshold) for model, region, threshold in looks]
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


def _inside_any(x: float, y: float, boxes: np.ndarray) -> bool:
    return bool(np.any((np.abs(boxes[:, 0] - x) <= boxes[:, 2] / 2)
                       & (np.abs(boxes[:, 1] - y) <= boxes[:, 3] / 2)))
