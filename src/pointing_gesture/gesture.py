"""From one RGB-D frame's detections to pointing gestures, one per person.

Who is who: every face with a keypoint is a person; each hand belongs to the face it
is nearest in 3D (within arm's reach). Of a person's hands, those whose arm points
come first, and among them a selector picks one (by default the one reaching
farthest out; the paper's rule, the hand nearest the top of the image, is
`topmost`). Two arms pointing to opposite sides are no single gesture. The
ray runs from the face keypoint through the hand keypoint and is met with the floor.

Where the detector's body stage gives a person's shoulders (body landmarks), whether
an arm points is read from the torso (how far out the hand is from the shoulders'
centre) rather than from the face, which a leaning head or a hand held toward the
camera fools.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Callable, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from .camera import PinholeCamera
from .boxes import FACE, HAND, Box, Detection
from .geometry import RigidTransform, intersect_ground
from .smoothing import KeypointSmoother
from .keypoints import (DepthImage, Keypoint, KeypointOptions, NoKeypoint, background_behind,
                        estimate_keypoint)


@dataclass(frozen=True)
class Candidate:
    """A detection and the keypoint found behind it."""

    detection: Detection
    box: Box            # in depth-image pixels
    keypoint: Keypoint
    # Hands: the fraction of the depth around the box well behind the hand (NaN:
    # too little depth around it to tell). See keypoints.background_behind.
    background_behind: float = float("nan")


@dataclass(frozen=True)
class Torso:
    """A person's shoulders in the camera frame (metres), from body landmarks and the
    depth behind them."""

    left: np.ndarray
    right: np.ndarray

    @property
    def centre(self) -> np.ndarray:
        return (self.left + self.right) / 2.0


SHOULDER_WINDOW = 4        # half side, depth pixels, of the depth read at a shoulder
SHOULDER_DEPTH_GAP = 0.5   # metres: a shoulder's depth this far from the face's is background


# A hand selector picks the pointing hand of one person: (face, hands, up) -> index,
# `up` being the unit vector against gravity in the camera frame.
HandSelector = Callable[[Candidate, Sequence[Candidate], np.ndarray], int]


def select_topmost(face: Candidate, hands: Sequence[Candidate], up: np.ndarray) -> int:
    """The paper's rule: the hand whose box is closest to the top of the image."""
    return int(np.argmin([h.box.top for h in hands]))


def select_highest(face: Candidate, hands: Sequence[Candidate], up: np.ndarray) -> int:
    """The hand highest above the floor in 3D (robust to a rolled camera)."""
    return int(np.argmax([float(np.dot(h.keypoint.position, up)) for h in hands]))


def select_farthest(face: Candidate, hands: Sequence[Candidate], up: np.ndarray) -> int:
    """The hand farthest from the face in 3D: the most extended arm."""
    f = face.keypoint.position
    return int(np.argmax([float(np.linalg.norm(h.keypoint.position - f)) for h in hands]))


def select_pointing(face: Candidate, hands: Sequence[Candidate], up: np.ndarray) -> int:
    """The hand farthest out horizontally from the face: a resting hand hangs below
    the face, a pointing one reaches out. On the real D435 frames the paper's topmost
    rule picks a hand resting on a knee over a low pointing fist, and a false hand
    beside the head over both."""
    f = face.keypoint.position
    return int(np.argmax([ArmPose.of(f, h.keypoint.position, up).reach for h in hands]))


HAND_SELECTORS: Dict[str, HandSelector] = {
    "pointing": select_pointing,
    "topmost": select_topmost,
    "highest": select_highest,
    "farthest": select_farthest,
}


@dataclass(frozen=True)
class ArmPose:
    """The face-to-hand offset split against gravity."""

    extension: float   # |hand - face|, metres
    reach: float       # horizontal part, metres
    depression: float  # angle of the offset below the horizontal, radians
    horizontal: Tuple[float, float, float] = (0.0, 0.0, 0.0)  # the horizontal part

    @classmethod
    def of(cls, face: np.ndarray, hand: np.ndarray, up: np.ndarray) -> "ArmPose":
        offset = hand - face
        rise = float(np.dot(offset, up))
        extension = float(np.linalg.norm(offset))
        reach = math.sqrt(max(extension * extension - rise * rise, 0.0))
        horizontal = offset - rise * up
        return cls(extension, reach, math.atan2(-rise, reach),
                   (float(horizontal[0]), float(horizontal[1]), float(horizontal[2])))


@dataclass(frozen=True)
class PointingOptions:
    keypoints: KeypointOptions = field(default_factory=KeypointOptions)
    hand_selection: str = "pointing"
    max_hand_face_distance: float = 1.2  # metres: farther hands are nobody's here
    # An arm points when the hand is far from the face, well out from the body, and
    # not hanging down. Measured on d435_pointing (seated, 2.1 m): hands on the knees
    # hang 58-84 deg below the face, hands at the chest are 0.27-0.44 m from it, and
    # pointing hands are 0.43-0.79 m out at 20-52 deg (test/unit/test_real_frames.py).
    min_extension: float = 0.45          # metres
    min_reach: float = 0.28              # metres, horizontal
    # 60, not 55, since the default depth statistic became the median: a low point
    # (00032) then hangs 56.5 deg, and no rest or chest frame passes the other cues at
    # any depression (measured on all frames' detector boxes; no held-out set).
    max_depression: float = math.radians(60.0)
    # A hand resting on a knee or at the chest has the body right behind it; one held
    # out has background. Drawn boxes on d435_pointing: resting on the knee 0.07-0.14,
    # pointing 0.51-0.94 (0: no check).
    min_background_behind: float = 0.3
    # With the body stage's shoulders: an arm points when the hand is this far out
    # horizontally from the shoulders' centre and has at least this much background
    # around it; extension, reach and depression from the face are then not used.
    # Tuned on half A of d435_pointing's episodes, reported on half B
    # (bench/bench_is_pointing.py, README "What tuned what"); tuned again on A with the
    # detector of 2026-12-15 (0.30 / 0.40 had fallen to 4 of A's 8 pointing frames): the
    # background check no longer tells them apart there.
    min_torso_reach: float = 0.32        # metres
    torso_background_behind: float = 0.0
    # Both hands this far out horizontally, to opposite sides: arms out, not pointing.
    # Tuned on d435_pointing's detector boxes (all frames: no held-out set): the
    # lower of two outstretched arms is 0.46-0.50 m out, a hand resting on a knee
    # 0.26-0.31 m.
    arms_out_reach: float = 0.4          # metres
    max_range: float = 10.0              # metres from the ground frame's origin
    # A "face" within this of a hand, beside a face this many times its width, is a fist.
    face_on_hand_distance: float = 0.2   # metres
    fist_face_ratio: float = 0.8
    # Per-track smoothing of face and hand keypoints (pointing_gesture.smoothing),
    # where frames come with stamps and the detector's track ids; 0: off.
    smoothing_window: float = 0.6        # seconds
    smoothing_jump: float = 0.15         # metres across the image (x 4 in depth): start again

    def __post_init__(self):
        if self.hand_selection not in HAND_SELECTORS:
            raise ValueError("hand_selection must be one of %s, not %r"
                             % (sorted(HAND_SELECTORS), self.hand_selection))
        if self.max_hand_face_distance <= 0 or self.max_range <= 0:
            raise ValueError("max_hand_face_distance and max_range must be positive")
        if self.smoothing_window < 0 or self.smoothing_jump <= 0:
            raise ValueError("smoothing_window must not be negative, smoothing_jump positive")


@dataclass(frozen=True)
class Gesture:
    """One person's pointing gesture; positions in the camera optical frame, the
    target in the ground frame."""

    face: Candidate
    hand: Candidate
    direction: np.ndarray
    arm: ArmPose
    method: str
    is_pointing: bool
    target: Optional[np.ndarray]
    target_valid: bool
    target_reason: str
    may_point: bool = True     # False: both arms out, no single gesture
    torso: Optional[Torso] = None   # the person's shoulders, where the body stage gave them

    @property
    def face_position(self) -> np.ndarray:
        return self.face.keypoint.position

    @property
    def hand_position(self) -> np.ndarray:
        return self.hand.keypoint.position


@dataclass
class FrameResult:
    gestures: List[Gesture]
    candidates: List[Candidate]          # every detection that got a keypoint
    problems: List[str]                  # why the others did not
    raw_gestures: List[Gesture] = field(default_factory=list)  # before smoothing


class GestureEstimator:
    def __init__(self, options: PointingOptions = PointingOptions(),
                 hand_selector: Union[str, HandSelector, None] = None):
        self.options = options
        selector = hand_selector if hand_selector is not None else options.hand_selection
        self.select_hand: HandSelector = (HAND_SELECTORS[selector] if isinstance(selector, str)
                                          else selector)
        self.prefer_pointing = self.select_hand is select_pointing
        self.smoother = KeypointSmoother(options.smoothing_window, options.smoothing_jump)

    @staticmethod
    def depth_camera(depth: DepthImage, camera: PinholeCamera
                     ) -> Tuple[PinholeCamera, float, float]:
        """The camera of the depth image, and the scale from RGB to depth pixels."""
        sx = depth.width / float(camera.width)
        sy = depth.height / float(camera.height)
        if (sx, sy) == (1.0, 1.0):
            return camera, sx, sy
        return camera.scaled_to(depth.width, depth.height), sx, sy

    def candidates(self, depth: DepthImage, camera: PinholeCamera,
                   detections: Sequence[Detection]) -> Tuple[List[Candidate], List[str]]:
        """Keypoints of every usable detection. `camera` belongs to the image the
        boxes are in (the RGB image); the depth image may have another size."""
        depth_camera, sx, sy = self.depth_camera(depth, camera)
        found: List[Candidate] = []
        problems: List[str] = []
        for index, det in enumerate(detections):
            if det.label not in (HAND, FACE):
                problems.append("detection %d: unknown label %r" % (index, det.label))
                continue
            box = det.box if (sx, sy) == (1.0, 1.0) else det.box.scaled(sx, sy)
            try:
                keypoint = estimate_keypoint(depth, box, depth_camera, self.options.keypoints,
                                             is_hand=det.label == HAND)
            except NoKeypoint as why:
                problems.append("detection %d (%s): %s"
                                % (index, "face" if det.label == FACE else "hand", why))
                continue
            behind = (background_behind(depth, box, float(keypoint.position[2]))
                      if det.label == HAND else float("nan"))
            found.append(Candidate(det, box, keypoint, behind))
        return found, problems

    def estimate(self, depth: DepthImage, camera: PinholeCamera,
                 detections: Sequence[Detection],
                 camera_to_ground: RigidTransform,
                 stamp: Optional[float] = None, bodies: Sequence = ()) -> FrameResult:
        """This frame's gestures; with the frame's `stamp` (seconds), tracked people's
        keypoints are smoothed over `smoothing_window` (the unsmoothed gestures are in
        `raw_gestures`). `bodies`: body landmarks (detection.landmarks.BodyLandmarks, RGB
        pixels) of this frame or a recent one, for the torso cue."""
        result = self.estimate_frame(depth, camera, detections, camera_to_ground, bodies)
        result.raw_gestures = list(result.gestures)
        if stamp is not None and self.options.smoothing_window > 0:
            up = camera_to_ground.rotation.T @ np.array([0.0, 0.0, 1.0])
            result.gestures = [self.smoothed(g, stamp, up, camera_to_ground)
                               for g in result.gestures]
            self.smoother.forget_before(stamp - 4 * self.options.smoothing_window)
        return result

    def smoothed(self, g: Gesture, stamp: float, up: np.ndarray,
                 camera_to_ground: RigidTransform) -> Gesture:
        face_id, hand_id = g.face.detection.track_id, g.hand.detection.track_id
        if not (face_id and hand_id):
            return g   # untracked: nothing to average over
        f, h, n = self.smoother.smooth((face_id, hand_id), stamp, g.face_position,
                                       g.hand_position)
        if n < 2:
            return g
        face = replace(g.face, keypoint=replace(g.face.keypoint, position=f))
        hand = replace(g.hand, keypoint=replace(g.hand.keypoint, position=h))
        out = self.gesture(face, hand, up, camera_to_ground, g.may_point, g.torso)
        return replace(out, method=g.method + "+smoothed")

    def reset(self) -> None:
        """Forget every track's history (a new stream, time going back)."""
        self.smoother.reset()

    def estimate_frame(self, depth: DepthImage, camera: PinholeCamera,
                       detections: Sequence[Detection],
                       camera_to_ground: RigidTransform, bodies: Sequence = ()
                       ) -> FrameResult:
        candidates, problems = self.candidates(depth, camera, detections)
        hands = [c for c in candidates if c.detection.label == HAND]
        faces = self.real_faces([c for c in candidates if c.detection.label == FACE], hands,
                                problems)
        up = camera_to_ground.rotation.T @ np.array([0.0, 0.0, 1.0])
        gestures = []
        for face, its_hands in self.assign_hands(faces, hands):
            if its_hands:
                torso = self.torso_of(face, bodies, depth, camera) if bodies else None
                arms = [ArmPose.of(face.keypoint.position, h.keypoint.position, up)
                        for h in its_hands]
                points = [self.arm_points(arm, h, torso, up)
                          for arm, h in zip(arms, its_hands)]
                pointing = [h for h, p in zip(its_hands, points) if p]
                # With the default rule a hand that points wins over one that does
                # not; the paper's and the other rules choose among all hands.
                choice = (pointing or its_hands) if self.prefer_pointing else its_hands
                hand = choice[self.select_hand(face, choice, up)]
                both_out = self.arms_out_both_ways([a for a, p in zip(arms, points) if p])
                if both_out:
                    problems.append("both arms out to opposite sides: no single pointing "
                                    "gesture")
                gestures.append(self.gesture(face, hand, up, camera_to_ground,
                                             not both_out, torso))
        if hands and not faces:
            problems.append("%d hand(s) but no face with depth: no gesture" % len(hands))
        return FrameResult(gestures, candidates, problems)

    def real_faces(self, faces: Sequence[Candidate], hands: Sequence[Candidate],
                   problems: List[str]) -> List[Candidate]:
        """Faces less a face detector's favourite mistake on real frames: a fist taken
        for a face. Such a "face" sits on a hand in 3D and is much smaller than a face
        within arm's reach of it (a real face behind a raised hand keeps its size)."""
        o = self.options
        kept = []
        for f in faces:
            fp = f.keypoint.position
            on_hand = any(np.linalg.norm(h.keypoint.position - fp) < o.face_on_hand_distance
                          for h in hands)
            bigger_near = any(g is not f and g.box.width * o.fist_face_ratio > f.box.width
                              and np.linalg.norm(g.keypoint.position - fp)
                              <= o.max_hand_face_distance for g in faces)
            if on_hand and bigger_near:
                problems.append("a face box on a hand beside a larger face: taken for a fist")
            else:
                kept.append(f)
        return kept

    def assign_hands(self, faces: Sequence[Candidate], hands: Sequence[Candidate]
                     ) -> List[Tuple[Candidate, List[Candidate]]]:
        """Each hand goes to the face nearest it in 3D, if within reach."""
        owned: List[List[Candidate]] = [[] for _ in faces]
        if faces:
            face_xyz = np.array([f.keypoint.position for f in faces])
            for hand in hands:
                distances = np.linalg.norm(face_xyz - hand.keypoint.position, axis=1)
                nearest = int(np.argmin(distances))
                if distances[nearest] <= self.options.max_hand_face_distance:
                    owned[nearest].append(hand)
        return list(zip(faces, owned))

    def torso_of(self, face: Candidate, bodies: Sequence, depth: DepthImage,
                 camera: PinholeCamera) -> Optional[Torso]:
        """The shoulders of the body whose nose is on this face, both visible, at the
        median depth around each (the face's depth where that is background)."""
        box = face.detection.box
        near = [b for b in bodies if box.contains(*b.point("nose"), scale=1.5)
                and b.visible("left_shoulder") and b.visible("right_shoulder")]
        if not near:
            return None
        body = min(near, key=lambda b: math.hypot(b.point("nose")[0] - box.cx,
                                                  b.point("nose")[1] - box.cy))
        depth_camera, sx, sy = self.depth_camera(depth, camera)
        face_z = float(face.keypoint.position[2])
        shoulders = []
        for name in ("left_shoulder", "right_shoulder"):
            u, v = body.point(name)
            u, v = (u + 0.5) * sx - 0.5, (v + 0.5) * sy - 0.5
            bounds = Box(u, v, 2 * SHOULDER_WINDOW + 1, 2 * SHOULDER_WINDOW + 1).pixel_bounds(
                depth.width, depth.height)
            if bounds is None:
                return None
            z = depth.metres(*bounds)
            z = z[np.isfinite(z) & (z > 0)]
            z = float(np.median(z)) if z.size else face_z
            if abs(z - face_z) > SHOULDER_DEPTH_GAP:
                z = face_z
            shoulders.append(np.asarray(depth_camera.deproject(u, v, z), dtype=float))
        return Torso(shoulders[0], shoulders[1])

    def arm_points(self, arm: ArmPose, hand: Candidate, torso: Optional[Torso] = None,
                   up: Optional[np.ndarray] = None) -> bool:
        """The hand is held out in the air rather than resting on the body, and: with
        the shoulders known, well out from them; otherwise far from the face, well out
        from the body and not hanging."""
        o = self.options
        held_out = not hand.background_behind < o.min_background_behind  # NaN: no say
        if torso is not None and up is not None:
            offset = hand.keypoint.position - torso.centre
            out = offset - float(np.dot(offset, up)) * up
            return (float(np.linalg.norm(out)) >= o.min_torso_reach
                    and not hand.background_behind < o.torso_background_behind)
        return (arm.extension >= o.min_extension and arm.reach >= o.min_reach
                and arm.depression <= o.max_depression and held_out)

    def arms_out_both_ways(self, pointing_arms: Sequence[ArmPose]) -> bool:
        """Two arms stretched out to opposite sides of the face (a stretch, "this
        big"): no one direction is meant. Each hand must be `arms_out_reach` out: a
        seated person's hand resting on a knee is 0.3 m out and can pass for pointing,
        and must not cancel the other arm's real gesture."""
        out = [np.array(a.horizontal) for a in pointing_arms
               if a.reach >= self.options.arms_out_reach]
        return any(float(np.dot(a, b)) < 0.0 for i, a in enumerate(out) for b in out[i + 1:])

    def gesture(self, face: Candidate, hand: Candidate, up: np.ndarray,
                camera_to_ground: RigidTransform, may_point: bool = True,
                torso: Optional[Torso] = None) -> Gesture:
        o = self.options
        f, h = face.keypoint.position, hand.keypoint.position
        arm = ArmPose.of(f, h, up)
        direction = (h - f) / arm.extension if arm.extension > 1e-9 else np.zeros(3)
        is_pointing = may_point and self.arm_points(arm, hand, torso, up)
        hit = intersect_ground(camera_to_ground.apply(f), camera_to_ground.apply(h), o.max_range)
        return Gesture(face, hand, direction, arm, o.keypoints.method, is_pointing,
                       hit.point, hit.valid, hit.reason, may_point, torso)
