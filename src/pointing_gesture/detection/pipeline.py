"""A detector and the tracker bank together: what the detector node runs per frame."""
from __future__ import annotations

from typing import Dict, List, Optional, Sequence, Set

import numpy as np

from ..boxes import FACE, HAND, Box, Detection
from ..tracking import TrackerBank, TrackerOptions
from .base import Detector, ModelError
from .body import (BodyOptions, HandCheck, arm_points, hands_under, on_crop, on_one_another,
                   with_body_faces, with_body_hands)
from .landmarks import BodyLandmarks
from .mediapipe import MediapipeDetector, MediapipeOptions
from .yolo import YoloDetector, YoloOptions

BACKENDS = {"mediapipe": (MediapipeDetector, MediapipeOptions),
            "yolo": (YoloDetector, YoloOptions)}


def make_detector(options) -> Detector:
    """The backend whose options class `options` is."""
    for detector_cls, options_cls in BACKENDS.values():
        if isinstance(options, options_cls):
            return detector_cls(options)
    raise ModelError("no detector backend takes %s" % type(options).__name__)


class DetectionPipeline:
    def __init__(self, detector: Detector, tracker: Optional[TrackerBank] = None,
                 body_options: Optional[BodyOptions] = None,
                 hand_check: Optional[HandCheck] = None):
        """`hand_check`: the body stage's (BodyTracker.hand_check), which looks at a
        landmark hand before a track is born on it."""
        self.detector = detector
        self.tracker = tracker
        self.body_options = body_options or BodyOptions()
        self.hand_check = hand_check
        self.hints: List[Detection] = []
        self.hand_ids: Set[int] = set()      # hand tracks born so far
        # Of them, those born on an arm's pose alone: the bodies last judged on.
        self.pose_only: Dict[int, List[BodyLandmarks]] = {}

    @classmethod
    def from_options(cls, detector_options, tracker_options: Optional[TrackerOptions] = None,
                     body_options: Optional[BodyOptions] = None,
                     hand_check: Optional[HandCheck] = None) -> "DetectionPipeline":
        """A pipeline of the backend `detector_options` are for, tracked unless
        `tracker_options` is None."""
        tracker = TrackerBank(tracker_options) if tracker_options is not None else None
        return cls(make_detector(detector_options), tracker, body_options, hand_check)

    def reset(self) -> None:
        """Forget every track and the detector's schedule (a new stream, time going
        back)."""
        self.detector.reset()
        self.hints = []
        self.hand_ids, self.pose_only = set(), {}
        if self.tracker is not None:
            self.tracker = TrackerBank(self.tracker.options)

    def process(self, image: np.ndarray, stamp: float,
                bodies: Sequence[BodyLandmarks] = ()) -> List[Detection]:
        """This frame's detections: tracked (smoothed, with ids) when tracking.
        `bodies`: the body stage's newest landmarks (of this frame or a recent one),
        whose hands are added where the detector found none."""
        found = self.detector.detect(image, self.hints, hands_known=self.wrists_seen(bodies))
        own = list(found)   # the detector's boxes, before the body stage's are added
        if bodies:
            size = image.shape[1], image.shape[0]
            found = with_body_hands(found, bodies, self.body_options, *size,
                                    [h.box for h in self.hints if h.label == HAND])
            if self.body_options.body_faces:
                found = with_body_faces(found, bodies, self.body_options, *size,
                                        [h.box for h in self.hints if h.label == FACE])
        # A second look at a hand only where a track is to be born, and only with the
        # body stage: the detector's at its own boxes (the palm check; without the body
        # stage the palm model is the only source of a pointing fist seen end on, which
        # the hand model rarely knows: d435_pointing, the raised fist within 6 frames at
        # 3.2 m 71 -> 29 % with it), the hand check's at the body stage's. A box the
        # detector and a wrist agree on is not asked: two sources saw it (and it stands
        # for the landmark hand, which with_body_hands left out because it covers it).
        vet = None
        if self.body_options.body:
            def vet(d: Detection) -> bool:
                if d.label != HAND:
                    return True
                arms = hands_under(d.box, bodies, self.body_options)
                if any(d is f for f in own):
                    return bool(arms) or self.detector.is_hand(d)
                return not arms or self.hand_check is None or any(
                    self.hand_check.sees(image, *arm) for arm in arms)
        quick = None
        o = self.body_options
        quick_hands = o.quick_birth and self.hand_check is not None
        quick_palms = vet is not None   # the detector's sure palm boxes: with its vet only
        if quick_hands or quick_palms:
            born = [t for t in self.tracker.tracks if t.id] if self.tracker is not None else []
            reported = [t.last.box for t in born if t.label == HAND]
            # Two hands reported for every face: a new palm box is likelier one of
            # them again (a fist moving faster than its track) than a third hand.
            faces = max(sum(t.label == FACE for t in born), sum(d.label == FACE for d in found))
            palm_looks = quick_palms and len(reported) < 2 * faces

            def quick(d: Detection, matches: int) -> bool:
                if d.label != HAND:
                    return False
                if any(d is f for f in own):
                    # A palm box the palm check is sure of (quick_palm_presence), asked
                    # on the track's first match only, and not on a hand already
                    # reported: on the man's recordings the palm model's boxes jumped
                    # off their tracks, and a look at each cost the frame 4-8 ms (p95).
                    return (palm_looks and matches == 1
                            and not any(on_one_another(d.box, b) for b in reported)
                            and self.detector.is_sure_hand(d))
                # A landmark hand the hand check saw a hand at: two models saw it.
                return quick_hands and any(self.hand_check.saw(body, arm)
                                           for body, arm in hands_under(d.box, bodies, o))
        if self.tracker is None:
            return [d for d in found if vet is None or vet(d)]
        tracks = self.tracker.update(found, stamp, vet=vet, quick=quick)
        if self.body_options.pose_recheck and self.hand_check is not None:
            tracks = self.recheck_pose_only(image, tracks, own, bodies)
        # Look closer where anything is tracked, born or not, so newcomers are born fast.
        self.hints = self.tracker.live()
        return tracks

    def recheck_pose_only(self, image: np.ndarray, tracks: List[Detection],
                          own: Sequence[Detection], bodies: Sequence[BodyLandmarks]
                          ) -> List[Detection]:
        """`tracks` less the landmark hands born on their arm's pose alone whose arm,
        in a body run newer than the one they were last judged on, no longer points
        and where the hand model still sees no hand (`pose_recheck`)."""
        o, check = self.body_options, self.hand_check
        born = {t.id: t for t in self.tracker.tracks if t.id and t.label == HAND}
        for track_id, track in born.items():
            if track_id in self.hand_ids:
                continue
            self.hand_ids.add(track_id)
            if not any(track.last is f for f in own) and not any(
                    check.saw(body, arm)
                    for body, arm in hands_under(track.last.box, bodies, o)):
                self.pose_only[track_id] = list(bodies)
        self.hand_ids &= set(born)
        ended = set()
        for track_id, judged_on in list(self.pose_only.items()):
            if track_id not in born:
                del self.pose_only[track_id]
                continue
            if any(born[track_id].last is f for f in own):
                del self.pose_only[track_id]   # the palm model sees it now
                continue
            if not bodies or all(any(b is j for j in judged_on) for b in bodies):
                continue   # no newer run than the one it was judged on
            self.pose_only[track_id] = list(bodies)
            arms = hands_under(born[track_id].box, bodies, o)
            if not arms:
                continue   # its wrist moved off it: the tracker decides
            if any(self.presence(image, body, arm) >= o.hand_presence
                   for body, arm in arms):
                del self.pose_only[track_id]   # the hand model sees it now
            elif not any(arm_points(body, arm, o) for body, arm in arms):
                ended.add(track_id)
        for track_id in ended:
            self.tracker.end(track_id)
            del self.pose_only[track_id]
        return [d for d in tracks if d.track_id not in ended]

    def presence(self, image: np.ndarray, body: BodyLandmarks, arm: str) -> float:
        """The hand model's hand presence at the arm's wrist: the body stage's look,
        else one now."""
        presence = body.hand_presence.get(arm)
        return self.hand_check.presence(image, body, arm) if presence is None else presence

    def faces_seen(self) -> List[Box]:
        """Every tracked face, born or not yet: the body stage searches for a new one's
        person from its first frame (a face track is born on its third)."""
        return [h.box for h in self.hints if h.label == FACE]

    def wrists_seen(self, bodies: Sequence[BodyLandmarks]) -> bool:
        """The body stage gives every tracked person's hands: some body has
        `interleave_wrists` (2: both) wrists visible, and each tracked face is that
        body's (its nose on the face) or lies inside its crop (a second track of the
        same face, a fist taken for one). A face outside every such body is someone
        the palm model must look at."""
        visibility, need = self.body_options.wrist_visibility, self.body_options.interleave_wrists
        seen = [b for b in bodies
                if b.visible("left_wrist", visibility) + b.visible("right_wrist", visibility)
                >= need]
        faces = [h.box for h in self.hints if h.label == FACE and h.track_id]
        return bool(seen and faces) and all(
            any(face.contains(*b.point("nose"), scale=1.5) or on_crop(face, b.crop)
                for b in seen) for face in faces)
