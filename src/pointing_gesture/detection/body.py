"""The body stage: BlazePose landmarks of each person, and the hands and faces they give.

The palm model misses sideways fists and index-finger points and takes time to find a
hand that has just been raised; BlazePose places both wrists and index fingers of a
person it sees on the first frame, at every distance we have (d435_pointing shrunk to
stand for 5.4 m: all 14 pointing hands, first frame). Its landmark model costs about
9 ms a run on one core, too much for every frame of a 30 Hz stream on two cores with
the rest, so the detector node runs this stage in a thread of its own at `body_rate`
and the detection pipeline adds the newest result's hands to each frame's palm boxes
(a palm box near a landmark hand wins: it is of this frame), and its faces where the
face model found none (far faces, 20-30 px).
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass, replace
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

from ..boxes import FACE, HAND, Box, Detection
from .base import Region
from .changes import still, thumbnail
from .landmarks import (LANDMARK, BodyLandmarks, HandLandmarker, PoseDetector, PoseLandmarker,
                        RotatedSquare)


@dataclass(frozen=True)
class BodyOptions:
    body: bool = True                  # run the body stage at all
    body_rate: float = 10.0            # Hz, at most: each run costs ~10 ms of one core
    body_max_age: float = 0.25         # s: older landmarks give no hands
    body_threads: int = 1
    pose_detector_model: str = "pose_detection"
    pose_landmark_model: str = "pose_landmark_full"
    pose_threshold: float = 0.5        # the person detector's score
    pose_presence: float = 0.5         # the landmark model's own person-present flag
    body_people: int = 2               # people whose landmarks are read, per run
    # People whose crops are kept from run to run (at least `body_people`): with more
    # found than `body_people`, each run reads `body_people` of them, those left
    # unread longest first, and each unread one's newest landmarks (at most
    # `body_max_age` old) stand for them, so a third person's hands come from the body
    # stage two runs in three at the cost of two reads a run, not three. 3: three
    # people side by side 588 -> 670 held-out hands of 1030 for one false hand more in
    # 270 frames, the same as photographed (docs/benchmark.md, "Three people in turn"). With two
    # tracked the person detector still looks for a third each `redetect_period`.
    body_people_kept: int = 3
    # Person crops whose centres are nearer than this x the crop's side are one person
    # found twice. It also merges people standing side by side (0.1-0.2 of a side
    # apart); 0.12 read more of them on the tuning photos (test/data/people's
    # footballers and skiers: "others' bodies read, not its own" 44 -> 31, hands 280 ->
    # 288 of 480, false hands 28 -> 36) but not on the held-out ones (hands 953 -> 952
    # of 1196 over both sets: docs/benchmark.md, "Person crops merged less").
    crop_merge: float = 0.25
    redetect_period: float = 1.0       # s: look for newcomers this often while tracking
    # A tracked face on no person's crop that the last search did not have (someone
    # the first search missed, or just arrived) starts a search at once, with the
    # faces, so the squares of `person_tiles_from` too, rather than at
    # `redetect_period`: once per such face (docs/benchmark.md, "A search for each new face").
    new_face_search: bool = True
    # The first person a search finds beside those tracked is read in that same run,
    # before them (one of those tracked waits a run, its landmarks of the run before
    # standing in), rather than in the next (docs/benchmark.md, "The newcomer read in the
    # search's run").
    read_new_first: bool = True
    # A search a new face started (`new_face_search`) while others are read looks
    # only in the person square (`person_tiles_from`) whose centre is nearest each new
    # face, not the whole image and every square: one person-detector run, not four
    # on 1280x720 (62-94 of a 95-160 ms run in-process, whose landmarks the node then
    # used six frames after their image, so a newcomer's hands came late). Where the
    # image has no squares, the whole image. The periodic search (`redetect_period`)
    # still looks everywhere, its clock not reset by these. Default since 2026-12-24,
    # judged twice (docs/benchmark.md, "The newcomer's search in one person square" and "...,
    # judged again"): held-out newcomers' hands by frame 6 161 -> 172 of 326
    # in-process, by frame 10 152 -> 186 on the node's clock.
    new_face_square: bool = True
    # With nobody read, an image that differs from the last one searched in vain by at
    # most `still_change` grey levels in every cell of a 1/20-scale thumbnail is not
    # searched again until `redetect_period` has passed: the person detector is
    # deterministic, so it would find nobody again, and in an empty room on 1280x720
    # those searches (three runs, 43 ms on one core, at `body_rate`) took the
    # detector's second core. 0: search at every run.
    still_change: float = 5.0
    wrist_visibility: float = 0.5      # least visibility of a wrist that gives a hand
    # Visible wrists a tracked person's body needs for the body stage to stand in for
    # the palm model (`body_interleave`: the palm model every other frame): 2, both; 1,
    # one; 0, the body read. With a wrist hidden (a seated person's, by the sofa) the
    # palm model runs every frame, and with two people the detector's p95 sits on its
    # target; 1 was judged and not made the default: 13 held-out hands fewer of 1196
    # against at most 12 (docs/benchmark.md, "Two people in every frame").
    interleave_wrists: int = 2
    # Hand box side as a fraction of the body crop (0.076 on the d435_pointing man:
    # the hand-drawn boxes, IQR 0.073-0.079).
    hand_size: float = 0.076
    # Its centre, as a fraction of the way from the wrist to the midpoint of index and
    # little finger (2/3: the three landmarks' mean). BlazePose's index and little
    # finger lie at the knuckles, and a hand raised by the face reaches past them: the
    # drawn hands' centres on the tuning photos' read wrists lie at 0.71 (median, IQR
    # 0.51-1.05) on test/data/people and 1.14 (0.95-1.32) on hagrid (docs/benchmark.md, "Person
    # squares on 640x480, and where the landmark hand's box is centred").
    hand_centre: float = 0.8
    hand_score: float = 0.6            # the score given to a landmark hand (and face)
    # A detected hand farther than this many hand sizes from both wrists and index
    # fingers of the person it lies on is not a hand.
    hand_reach: float = 2.0
    # A face box where the face model found none, from the nose, eyes and mouth
    # corners (their mean: the drawn box's centre within 0.08 of its size on
    # d435_pointing), side face_size of the body crop (0.083 there, IQR 0.079-0.084).
    body_faces: bool = True
    face_size: float = 0.083
    face_visibility: float = 0.5       # least visibility of the nose and both eyes
    # Only bodies read upright (nose above the shoulders, they above the hips): a crop
    # that slid off its person gives landmarks jumbled at the feet, whose wrists drop
    # the true palm boxes (d435_pointing at 5.5 m on 1280x720: fists 11 -> 13 of 14).
    upright: bool = True
    # With `person_tiles_from` > 0, images whose longer side is at least that many
    # pixels are also searched for people in squares as tall as the image, side by
    # side (1280x720: three, `person_tiles_overlap`), which the person detector sees
    # at twice the whole image's scale (d435_pointing on 1280x720 at 5.5 m: the man
    # found, the raised fist within 6 frames 71 -> 100 %). On by default with
    # `hand_check` (whose look at birth takes away the wrists of the extra people it
    # finds: docs/benchmark.md).
    person_tiles_from: int = 1000
    # And images whose longer side is at least `person_tiles_aspect` times the shorter
    # (0: by size only), whatever their size: the squares enlarge the whole image's
    # view by that ratio, and 640x360 is 1280x720 halved, its people as small to the
    # person detector's 224x224 view as on 1280x720 without the squares (16:9: 1.78;
    # 640x480, 1.33, two overlapping squares, since 2026-12-21: docs/benchmark.md, "Person
    # squares on 640x480").
    person_tiles_aspect: float = 1.3
    # The least overlap of neighbouring squares, a fraction of their side: 0, as few
    # as cover the image (1280x720: two, meeting in its middle third, where a person
    # standing between two others is cut by both); 0.5, squares at most half a side
    # apart, so anyone up to half a side wide is whole in one (1280x720 and 640x360:
    # three; 640x480: two, as with 0). Each square is a person-detector run. 0.5: three
    # people side by side 670 -> 699 held-out hands of 1030, false hands 95 -> 92, the
    # photos one to an image as before (docs/benchmark.md, "A square in the middle").
    person_tiles_overlap: float = 0.5
    # False: the tiles are searched only while the whole-image search leaves nobody
    # found or a face (`faces` of update, born or not) on nobody's crop: a newcomer
    # the whole image finds then costs one person-detector run, not four (17.5 ms
    # each on this host; a newcomer's first run on 1280x720 72 ms median). Default
    # since 2026-12-18 with `quick_birth`, `still_change`, RunSchedule and the
    # detector's `scan_looks`, which together took a raised hand reported within 6
    # frames through the nodes on 1280x720 from 50 and 43 % to 74 and 82 % (hagrid's
    # tuning photos; held-out 38 -> 46 %, test/data/people's 35 -> 73 %: docs/benchmark.md).
    person_tiles_always: bool = False
    # Before a hand track is born on a landmark hand (`hand_check`), the hand landmark
    # model looks at it on a crop from the pose (HandCheck, `hand_crop_side`); if it
    # sees no hand there (presence under `hand_presence`) and the arm does not point,
    # the track waits, unborn, and is looked at again at its next match. The arm
    # points: stretched out of hanging by `arm_out_angle` degrees and straight
    # (shoulder to wrist over the arm's length at least `arm_straight`, in the image),
    # or with the wrist `arm_toward_camera` shoulder widths or more in front of its
    # shoulder in BlazePose's depth (a fist seen end on, which the hand model rarely
    # knows: d435_pointing's 6.4, resting hands 2.0-3.7). The BlazePose wrists of
    # people the palm model does not see, on gloves, inside jackets, beside hands,
    # are the most false hands (docs/benchmark.md).
    hand_check: bool = True
    # "hand_landmark_full" sees more of the hands BlazePose's wrists are on, hanging
    # ones above all, but costs the body stage 10 ms a look against 5, which on two
    # cores put the image-to-detections p95 over its target (docs/benchmark.md, "The full hand
    # model for the hand check").
    hand_landmark_model: str = "hand_landmark_lite"
    # A landmark hand the hand check saw a hand at (in the body stage's run) is born
    # on its first match, not its `min_hits`-th: a run's landmarks stand for the
    # frames until the next run, so their later matches are the same reading again,
    # and two models have seen a hand there.
    quick_birth: bool = True
    hand_presence: float = 0.25        # as the palm check's (docs/benchmark.md)
    # The check's crop, in palm lengths (wrist to BlazePose's knuckles): its side and
    # its centre's distance from the wrist toward the fingers (BodyLandmarks.hand_crop).
    # Holistic's crop from the pose (5.4, 1.2; the defaults before 2026-12-21) is made
    # for its re-crop model: the hand fills a third of it, and the check held back
    # (presence under 0.25, arm not pointing) 202 of the 670 true landmark hands of
    # hagrid's tuning photos (58 of 219 of test/data/people's) against 36 (28) on
    # 3.5 / 0.7, which let 21 of 204 false ones pass, not 19 (9 of 65, not 8; docs/benchmark.md).
    hand_crop_side: float = 3.5
    hand_crop_centre: float = 0.7
    arm_out_angle: float = 30.0
    arm_straight: float = 0.8
    arm_toward_camera: float = 5.0
    # A landmark hand born on its arm's pose alone (the hand model saw no hand there)
    # is looked at again at each newer body run: once its arm no longer points and the
    # hand model still sees no hand, nothing vouches for it and its track ends
    # (BlazePose's first read of a person puts a hidden hand's wrist on a straight arm
    # that later reads bend; docs/benchmark.md, "Pose-only hands looked at again").
    pose_recheck: bool = True

    def __post_init__(self):
        if not 0.0 < self.crop_merge <= 1.0:
            raise ValueError("crop_merge must be in (0, 1]")
        if not self.body_rate > 0 or not self.body_max_age > 0 or self.body_people < 1:
            raise ValueError("body_rate and body_max_age must be positive, body_people >= 1")
        if self.interleave_wrists not in (0, 1, 2):
            raise ValueError("interleave_wrists must be 0, 1 or 2 visible wrists")
        if self.body_people_kept < self.body_people:
            raise ValueError("body_people_kept must be at least body_people")
        if not (0.0 < self.hand_size < 1.0 and 0.0 < self.face_size < 1.0):
            raise ValueError("hand_size and face_size must be in (0, 1)")
        if not 0.0 <= self.hand_centre <= 2.0:
            raise ValueError("hand_centre must be in [0, 2] (0: at the wrist)")
        if self.still_change < 0:
            raise ValueError("still_change must be 0 (off) or a number of grey levels")
        if self.person_tiles_from < 0:
            raise ValueError("person_tiles_from must be 0 (off) or a number of pixels")
        if not self.person_tiles_aspect >= 0:
            raise ValueError("person_tiles_aspect must be 0 (off) or a ratio")
        if not 0.0 <= self.person_tiles_overlap <= 0.9:
            raise ValueError("person_tiles_overlap must be in [0, 0.9] of a square's side")
        if not (self.hand_crop_side > 0 and 0.0 <= self.hand_crop_centre <= 3.0):
            raise ValueError("hand_crop_side must be positive, hand_crop_centre in [0, 3] "
                             "palm lengths")
        if not (0.0 <= self.hand_presence <= 1.0 and 0.0 <= self.arm_straight <= 1.0
                and 0.0 <= self.arm_out_angle <= 180.0):
            raise ValueError("hand_presence and arm_straight must be in [0, 1], "
                             "arm_out_angle in [0, 180] degrees")


class BodyTracker:
    """BlazePose as mediapipe runs it: the person detector finds people, the landmark
    model reads each, and each person's next crop comes from their own landmarks, so
    the detector runs again only when someone is lost, or every `redetect_period` for
    newcomers."""

    def __init__(self, options: BodyOptions, models_dir: str):
        self.options = options
        path = lambda name: os.path.join(models_dir, name + ".onnx")  # noqa: E731
        self.detector = PoseDetector(path(options.pose_detector_model), options.body_threads,
                                     options.pose_threshold)
        self.landmarker = PoseLandmarker(path(options.pose_landmark_model),
                                         options.body_threads)
        # Looks in update, judged by the detection pipeline at births.
        self.hand_check = HandCheck(options, models_dir) if options.hand_check else None
        self.crops: List[RotatedSquare] = []
        self.last_detect: Optional[float] = None
        self.searched_faces: List[Box] = []   # the faces the last person search had
        self.empty_view: Optional[np.ndarray] = None   # thumbnail of a vain search
        # The newest landmarks read on each of self.crops read before (the crop is
        # theirs: BodyLandmarks.crop), and their stamp.
        self.read_before: List[Tuple[BodyLandmarks, float]] = []

    def reset(self) -> None:
        self.read_before = []
        self.crops = []
        self.last_detect = None
        self.searched_faces = []
        self.empty_view = None

    def update(self, image: np.ndarray, stamp: float, faces: Sequence[Box] = (),
               hands: Sequence[Box] = ()) -> List[BodyLandmarks]:
        """Landmarks of each person in this image; `faces`: the detector's tracked
        faces, where a person too small for the whole-image search may be; `hands`:
        its tracked hands, whose wrists the hand check need not look at."""
        o = self.options
        crops = list(self.crops)
        due = (self.last_detect is None or stamp - self.last_detect >= o.redetect_period
               or stamp < self.last_detect)
        # Nobody read: a fresh search, unless the image is as the last vain one was.
        view = thumbnail(image) if not crops and o.still_change > 0 else None
        if view is not None and not due and self.empty_view is not None and still(
                view, self.empty_view, o.still_change):
            return []
        # The periodic search, only while fewer than `body_people_kept` are kept.
        due = due and len(crops) < o.body_people_kept
        arrivals = self.new_faces(faces, crops) if not due and o.new_face_search else []
        due = due or bool(arrivals)
        if not crops or (due and len(crops) < o.body_people_kept):
            near = arrivals if o.new_face_square and crops else []
            if near:
                found = self.people_near(image, near)
            else:
                self.last_detect = stamp
                found = self.people_in(image, faces=faces, known=crops)
            self.searched_faces = list(faces)
            merged = merge_crops(crops, found, o.crop_merge)
            if o.read_new_first and crops:
                fresh = merged[len(crops):]
                merged = fresh[:1] + crops + fresh[1:]
            crops = merged
        people: List[BodyLandmarks] = []
        for crop in crops[:o.body_people]:
            body = self.landmarker.landmarks(image, crop)
            if body.score >= o.pose_presence and (not o.upright or upright(body)):
                people.append(body)
        read = merge_crops([], [b.crop for b in people], o.crop_merge)
        # The crops not read this run wait for the next, before those read now; where
        # one was read before, its newest landmarks stand for it while young enough.
        waiting = merge_crops(read, crops[o.body_people:], o.crop_merge)[len(read):]
        waiting = waiting[:o.body_people_kept - o.body_people]
        before = [(b, t) for b, t in self.read_before if any(b.crop is c for c in waiting)]
        standing_in = [b for b, t in before if 0 <= stamp - t <= o.body_max_age]
        self.crops = waiting + read
        self.read_before = before + [(b, stamp) for b in people
                                     if any(b.crop is c for c in read)]
        self.empty_view = view if not people and not waiting else None
        self.check_hands(image, people, hands)
        return people + standing_in

    def check_hands(self, image: np.ndarray, bodies: Sequence[BodyLandmarks],
                    hands: Sequence[Box]) -> None:
        """The hand check's presence at each visible wrist of `bodies` no tracked hand
        of `hands` is on. Here, in the body stage's thread, rather than at the birth
        in the detector's: a look costs 5 ms, and a hand it does not see is asked
        again at every match (a third of the frames of d435_pointing's varied stream)."""
        if self.hand_check is None:
            return
        for body, arm in visible_hands(bodies, self.options):
            box = hand_box(body, arm, self.options).box
            if not any(on_one_another(h, box) for h in hands):
                body.hand_presence[arm] = self.hand_check.presence(image, body, arm)

    def new_faces(self, faces: Sequence[Box], crops: Sequence[RotatedSquare]) -> List[Box]:
        """The faces on no crop that no face of the last search lies on (widened to
        twice its size: the same face, moved a little)."""
        return [f for f in faces if not any(on_crop(f, c) for c in crops)
                and not any(abs(f.cx - g.cx) <= g.width and abs(f.cy - g.cy) <= g.height
                            for g in self.searched_faces)]

    def people_in(self, image: np.ndarray, region: Optional[Region] = None,
                  faces: Sequence[Box] = (), known: Sequence[RotatedSquare] = ()
                  ) -> List[RotatedSquare]:
        """A landmark crop for each person the detector finds in `region` (default:
        the whole image, and its tiles where it is `person_tiles_from` or wider, or
        `person_tiles_aspect` times as wide as tall, and,
        unless `person_tiles_always`, the whole image leaves nobody found or one of
        `faces` on no crop, found or `known`)."""
        if region is not None:
            return merge_crops([], self.found_in(image, region), self.options.crop_merge)
        whole, *tiles = self.person_regions_of(image)
        crops = merge_crops([], self.found_in(image, whole), self.options.crop_merge)
        on_someone = list(known) + crops
        if tiles and not self.options.person_tiles_always and on_someone and all(
                any(on_crop(f, c) for c in on_someone) for f in faces):
            return crops   # everyone seen is on someone: the tiles are not needed
        for tile in tiles:
            crops = merge_crops(crops, self.found_in(image, tile), self.options.crop_merge)
        return crops

    def people_near(self, image: np.ndarray, faces: Sequence[Box]) -> List[RotatedSquare]:
        """A landmark crop for each person the detector finds in the person square
        whose centre is nearest each of `faces` (the whole image where it has none)."""
        whole, *tiles = self.person_regions_of(image)
        if not tiles:
            regions: List[Optional[Region]] = [whole]
        else:
            regions = []
            for face in faces:
                tile = min(tiles, key=lambda t: (t.cx - face.cx) ** 2 + (t.cy - face.cy) ** 2)
                if not any(tile is r for r in regions):
                    regions.append(tile)
        crops: List[RotatedSquare] = []
        for region in regions:
            crops = merge_crops(crops, self.found_in(image, region), self.options.crop_merge)
        return crops

    def person_regions_of(self, image: np.ndarray) -> List[Optional[Region]]:
        """The whole image (None) and its person squares (`person_regions`)."""
        return person_regions(image.shape[1], image.shape[0], self.options.person_tiles_from,
                              self.options.person_tiles_aspect,
                              self.options.person_tiles_overlap)

    def found_in(self, image: np.ndarray, region: Optional[Region]) -> List[RotatedSquare]:
        """A landmark crop for each person the detector finds in `region` (None: the
        whole image)."""
        return [self.detector.crop_of(k) for _, _, k in self.detector.detect(image, region)]


class RunSchedule:
    """Which frames the detector node gives its body stage: one at most every
    1 / `body_rate` s, and at once a frame with more faces (`faces` of update, born
    or not) than the frame before, one of them on no body of the newest run: someone
    arriving, whose landmark hands then come a run sooner. A face seen again after
    a miss, or one the body stage cannot read, asks once, not at every frame."""

    def __init__(self, body_rate: float):
        self.period = 1.0 / body_rate
        self.reset()

    def reset(self) -> None:
        self.last: Optional[float] = None
        self.faces_before = 0

    def due(self, stamp: float, faces: Sequence[Box], bodies: Sequence[BodyLandmarks]
            ) -> bool:
        arrived = len(faces) > self.faces_before and any(
            not any(on_crop(f, b.crop) for b in bodies) for f in faces)
        self.faces_before = len(faces)
        if not arrived and self.last is not None and 0 <= stamp - self.last < self.period:
            return False
        self.last = stamp
        return True


def person_regions(width: int, height: int, tiles_from: int, tiles_aspect: float = 0.0,
                   overlap: float = 0.0) -> List[Optional[Region]]:
    """The whole image (None), and where its longer side is `tiles_from` (> 0) or
    more, or `tiles_aspect` (> 0) times its shorter side or more, squares as wide as
    its shorter side, spread evenly along the longer, as few as leave neighbours
    overlapping by `overlap` of a side or more."""
    regions: List[Optional[Region]] = [None]
    short, long = min(width, height), max(width, height)
    by_size = 0 < tiles_from <= long
    by_aspect = tiles_aspect > 0 and long >= tiles_aspect * short
    if short < 1 or not (by_size or by_aspect):
        return regions
    # Squares at most (1 - overlap) x short apart; the 1e-9 keeps a spacing that is
    # a whole number of steps but not exact in floating point from adding a square.
    count = 1 + math.ceil((long - short) / ((1.0 - overlap) * short) - 1e-9)
    for i in range(count):
        centre = short / 2.0 + i * (long - short) / max(count - 1, 1) - 0.5
        regions.append(Region(centre, (height - 1) / 2.0, float(short)) if width >= height
                       else Region((width - 1) / 2.0, centre, float(short)))
    return regions


def upright(body: BodyLandmarks) -> bool:
    """The nose above the shoulders' centre and that above the hips' (image rows), as
    for a person standing or seated before a level camera."""
    shoulders = (body.point("left_shoulder")[1] + body.point("right_shoulder")[1]) / 2.0
    hips = (body.point("left_hip")[1] + body.point("right_hip")[1]) / 2.0
    return bool(body.point("nose")[1] < shoulders < hips)


def on_crop(face: Box, crop: RotatedSquare) -> bool:
    """The face's centre lies within the body crop (the person's own face, or a
    second track of it)."""
    return math.hypot(face.cx - crop.cx, face.cy - crop.cy) <= 0.5 * crop.side


def merge_crops(tracked: Sequence[RotatedSquare], found: Sequence[RotatedSquare],
                radius: float) -> List[RotatedSquare]:
    """Tracked crops first, then each found one whose centre is farther from each of
    them than `radius` x that crop's side (nearer: the same person found again)."""
    crops = list(tracked)
    for f in found:
        if all(math.hypot(f.cx - c.cx, f.cy - c.cy) > radius * c.side for c in crops):
            crops.append(f)
    return crops


class HandCheck:
    """The hand landmark model's look at a landmark hand (`hand_check`)."""

    def __init__(self, options: BodyOptions, models_dir: str):
        self.options = options
        self.model = HandLandmarker(os.path.join(models_dir, options.hand_landmark_model
                                                 + ".onnx"), options.body_threads)

    def presence(self, image: np.ndarray, body: BodyLandmarks, arm: str) -> float:
        o = self.options
        return self.model.landmarks(
            image, body.hand_crop(arm, o.hand_crop_side, o.hand_crop_centre)).presence

    def saw(self, body: BodyLandmarks, arm: str) -> bool:
        """The body stage's run looked at this arm's wrist and saw a hand there."""
        presence = body.hand_presence.get(arm)
        return presence is not None and presence >= self.options.hand_presence

    def sees(self, image: np.ndarray, body: BodyLandmarks, arm: str) -> bool:
        """The model sees a hand at this arm's wrist (as the body stage's look found,
        else looking now), or the arm points, which a fist the hand model does not know
        may do."""
        presence = body.hand_presence.get(arm)
        if presence is None:
            presence = self.presence(image, body, arm)
        if presence >= self.options.hand_presence:
            return True
        return arm_points(body, arm, self.options)


def hands_of(bodies: Sequence[BodyLandmarks], options: BodyOptions) -> List[Detection]:
    """A hand box at each visible wrist, centred on wrist, index and little finger."""
    return [hand_box(body, arm, options) for body, arm in visible_hands(bodies, options)]


def visible_hands(bodies: Sequence[BodyLandmarks], options: BodyOptions
                  ) -> List[Tuple[BodyLandmarks, str]]:
    return [(body, arm) for body in bodies for arm in ("left", "right")
            if body.visible(arm + "_wrist", options.wrist_visibility)]


def hand_box(body: BodyLandmarks, arm: str, options: BodyOptions) -> Detection:
    """A square box `hand_centre` of the way from the wrist to the index and little
    finger's midpoint, side `hand_size` x the body crop, scored `hand_score` x the
    wrist's visibility."""
    wrist = body.point(arm + "_wrist")
    # The knuckles' midpoint, not the hand check crop's (2 index + pinky) / 3: on the
    # tuning photos that one placed fewer boxes on the hands (docs/benchmark.md, fifth session
    # of 2026-12-21).
    fingers = (body.point(arm + "_index") + body.point(arm + "_pinky")) / 2.0
    return square_at(body, HAND, wrist + options.hand_centre * (fingers - wrist),
                     options.hand_size, options.hand_score, arm + "_wrist")


def hands_under(box: Box, bodies: Sequence[BodyLandmarks], options: BodyOptions
                ) -> List[Tuple[BodyLandmarks, str]]:
    """The body and arm of each landmark hand that `box` and it cover one another's
    centres (two, where BlazePose puts both wrists on one spot)."""
    return [(body, arm) for body, arm in visible_hands(bodies, options)
            if on_one_another(box, hand_box(body, arm, options).box)]


def arm_points(body: BodyLandmarks, arm: str, options: BodyOptions) -> bool:
    """The arm is stretched out of hanging and straight in the image, or its wrist is
    far in front of its shoulder (an arm pointing at the camera)."""
    if body.toward_camera(arm + "_wrist", arm + "_shoulder") >= options.arm_toward_camera:
        return True
    shoulder, elbow, wrist = (body.point(arm + n) for n in ("_shoulder", "_elbow", "_wrist"))
    shoulders = (body.point("left_shoulder") + body.point("right_shoulder")) / 2.0
    hips = (body.point("left_hip") + body.point("right_hip")) / 2.0
    down, reach = hips - shoulders, wrist - shoulder
    length = float(np.hypot(*(elbow - shoulder)) + np.hypot(*(wrist - elbow)))
    norms = float(np.hypot(*down) * np.hypot(*reach))
    if length < 1e-6 or norms < 1e-6:
        return False
    angle = math.degrees(math.acos(float(np.clip(down @ reach / norms, -1.0, 1.0))))
    return (angle >= options.arm_out_angle
            and float(np.hypot(*reach)) >= options.arm_straight * length)


def landmark_box(body: BodyLandmarks, label: int, points: Sequence[str], size: float,
                 score: float) -> Detection:
    """A square box at the mean of the named landmarks, side `size` x the body crop,
    scored `score` x the first landmark's visibility."""
    return square_at(body, label, np.mean([body.point(n) for n in points], axis=0), size,
                     score, points[0])


def square_at(body: BodyLandmarks, label: int, centre: np.ndarray, size: float,
              score: float, scored_by: str) -> Detection:
    """A square box at `centre`, side `size` x the body crop, scored `score` x the
    visibility of landmark `scored_by`."""
    side = size * body.crop.side
    return Detection(label, Box(float(centre[0]), float(centre[1]), side, side),
                     score * float(body.visibility[LANDMARK[scored_by]]))


def with_body_hands(found: Sequence[Detection], bodies: Sequence[BodyLandmarks],
                    options: BodyOptions, width: float = math.inf,
                    height: float = math.inf, tracked: Sequence[Box] = ()
                    ) -> List[Detection]:
    """This frame's detections with the bodies' hands: a detected hand far from both
    hands of the person whose body it lies on is dropped (a knee, a pouch: the palm
    model's false hands), and each landmark hand inside the image (width x height)
    that no detected hand covers is added (BlazePose also guesses wrists it cannot
    see, past the image edge). A landmark hand on a hand already tracked (`tracked`:
    the tracker's boxes) keeps that track where it is rather than pulling it to the
    landmarks' slightly different place: where the palm model finds a hand on some
    frames and not on others, the hand would otherwise jump between the two."""
    out = [d for d in found if d.label != HAND or not off_the_hands(d.box, bodies, options)]
    return with_missing(out, hands_of(bodies, options), width, height, tracked)


FACE_POINTS = ("nose", "left_eye", "right_eye", "mouth_left", "mouth_right")


def faces_of(bodies: Sequence[BodyLandmarks], options: BodyOptions) -> List[Detection]:
    """A face box on each body whose nose and eyes are visible."""
    return [landmark_box(body, FACE, FACE_POINTS, options.face_size, options.hand_score)
            for body in bodies
            if all(body.visible(n, options.face_visibility) for n in FACE_POINTS[:3])]


def with_body_faces(found: Sequence[Detection], bodies: Sequence[BodyLandmarks],
                    options: BodyOptions, width: float = math.inf,
                    height: float = math.inf, tracked: Sequence[Box] = ()
                    ) -> List[Detection]:
    """This frame's detections with a face from each body whose face no detected face
    covers (a far face the face model did not find), as with_body_hands does hands."""
    return with_missing(list(found), faces_of(bodies, options), width, height, tracked)


def with_missing(out: List[Detection], extra: Sequence[Detection], width: float,
                 height: float, tracked: Sequence[Box]) -> List[Detection]:
    """`out` with each of `extra` (landmark boxes of one label) that lies inside the
    image and that no box of its label in `out` covers (nor an `extra` already added:
    both wrists read on one spot give one hand); one on a tracked box of `tracked`
    takes that box."""
    label_boxes: Dict[int, List[Box]] = {}
    for d in out:
        label_boxes.setdefault(d.label, []).append(d.box)
    for e in extra:
        if not (0 <= e.box.cx < width and 0 <= e.box.cy < height):
            continue
        e = replace(e, box=next((t for t in tracked if covers(t, e.box)), e.box))
        boxes = label_boxes.setdefault(e.label, [])
        if any(on_one_another(b, e.box) for b in boxes):
            continue
        out.append(e)
        boxes.append(e.box)
    return out


def off_the_hands(box: Box, bodies: Sequence[BodyLandmarks], options: BodyOptions) -> bool:
    """The box lies on a person's body (inside their crop, well within it) but not near
    either of their hands, visible or not."""
    for body in bodies:
        crop = body.crop
        if math.hypot(box.cx - crop.cx, box.cy - crop.cy) > 0.4 * crop.side:
            continue
        side = options.hand_size * crop.side
        near = [math.hypot(box.cx - p[0], box.cy - p[1]) <= options.hand_reach * side
                for arm in ("left", "right")
                for p in (body.point(arm + "_wrist"), body.point(arm + "_index"))]
        if not any(near):
            return True
    return False


def covers(box: Box, other: Box) -> bool:
    """`other`'s centre lies inside `box`."""
    return box.contains(other.cx, other.cy)


def on_one_another(a: Box, b: Box) -> bool:
    """Either box covers the other's centre (boxes of one thing)."""
    return covers(a, b) or covers(b, a)
