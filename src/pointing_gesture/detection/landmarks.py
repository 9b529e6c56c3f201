"""mediapipe's landmark models, as ONNX (`make models`), with our own decoding:
BlazePose (a person detector, then 33 body landmarks on a rotated crop of each person)
and the 21-point hand landmark model on a crop of a hand.

The landmark models take an upright, square crop of what they describe: the crop is a
`RotatedSquare`, for BlazePose aligned by two points (the hips' centre and a point
above it whose distance sets the body's size).
Landmarks come back in the crop's pixels and are mapped to the image through the same
transform, so a tilted or lying person is read as well as an upright one.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Dict, List, Optional, Tuple

import cv2
import numpy as np

from .base import ModelError, Region, SsdSpec, model_input, nms, onnx_session, ssd_anchor_centres

# BlazePose's 33 landmarks, by name (mediapipe's PoseLandmark order).
POSE_LANDMARKS = (
    "nose", "left_eye_inner", "left_eye", "left_eye_outer", "right_eye_inner", "right_eye",
    "right_eye_outer", "left_ear", "right_ear", "mouth_left", "mouth_right",
    "left_shoulder", "right_shoulder", "left_elbow", "right_elbow", "left_wrist",
    "right_wrist", "left_pinky", "right_pinky", "left_index", "right_index", "left_thumb",
    "right_thumb", "left_hip", "right_hip", "left_knee", "right_knee", "left_ankle",
    "right_ankle", "left_heel", "right_heel", "left_foot_index", "right_foot_index")
LANDMARK = {name: i for i, name in enumerate(POSE_LANDMARKS)}
# The model's two extra (auxiliary) points after the 33: hips' centre and the body-size
# point, which align the next frame's crop.
AUX_CENTRE, AUX_SCALE = 33, 34

# mediapipe's pose_detection_cpu graph: SSD anchors, 12 numbers per anchor (box and four
# keypoints: hips' centre, body-size point, shoulders' centre, upper-body-size point).
POSE_DETECTOR = SsdSpec(224, (8, 16, 32, 32, 32), num_coords=12)
POSE_KEYPOINTS = 4
ROI_SCALE = 1.25        # pose_detection_to_roi / pose_landmarks_to_roi: 1.25, square


def unit(v: np.ndarray) -> Tuple[np.ndarray, float]:
    """v's direction (image up where v is nil) and length."""
    length = float(np.hypot(v[0], v[1]))
    return (v / length if length > 1e-6 else np.array([0.0, -1.0])), length


def sigmoid(x: np.ndarray) -> np.ndarray:
    return 0.5 * (1.0 + np.tanh(0.5 * np.clip(x, -100.0, 100.0)))


@dataclass(frozen=True)
class RotatedSquare:
    """A square of the image: centre (pixels), side (pixels) and `up`, the unit vector
    (image x right, y down) that is the top of the crop."""

    cx: float
    cy: float
    side: float
    up_x: float = 0.0
    up_y: float = -1.0

    @classmethod
    def aligned(cls, centre, toward, side_per_distance: float, scale: float
                ) -> "RotatedSquare":
        """The square centred on `centre` whose top points at `toward`, with side
        side_per_distance * |toward - centre| * scale (mediapipe's
        AlignmentPointsRectsCalculator, then RectTransformationCalculator)."""
        centre = np.asarray(centre, dtype=float)
        up, distance = unit(np.asarray(toward, dtype=float) - centre)
        side = side_per_distance * distance * scale
        return cls(float(centre[0]), float(centre[1]), side, float(up[0]), float(up[1]))

    def crop_to_image(self, size: int) -> np.ndarray:
        """2x3 affine map from crop pixels (0..size) to image pixels."""
        down = np.array([-self.up_x, -self.up_y])
        right = np.array([down[1], -down[0]])   # down turned a quarter left
        step = self.side / size
        origin = np.array([self.cx, self.cy]) - (right + down) * self.side / 2.0
        return np.column_stack((right * step, down * step, origin))

    def sample(self, image: np.ndarray, size: int) -> np.ndarray:
        """The square resampled to size x size (black outside the image)."""
        m = self.crop_to_image(size)
        # crop_to_image maps crop pixel edges; warpAffine maps pixel centres.
        m[:, 2] += 0.5 * (m[:, 0] + m[:, 1]) - 0.5
        return cv2.warpAffine(image, m, (size, size), flags=cv2.INTER_LINEAR |
                              cv2.WARP_INVERSE_MAP, borderMode=cv2.BORDER_CONSTANT,
                              borderValue=(0, 0, 0))

    def to_image(self, points: np.ndarray, size: int) -> np.ndarray:
        """Points (N, 2) in crop pixels (0..size) to image pixels."""
        m = self.crop_to_image(size)
        return points @ m[:, :2].T + m[:, 2]


@dataclass
class BodyLandmarks:
    """One person's BlazePose landmarks in image pixels."""

    points: np.ndarray       # (33, 2) image pixels (column, row)
    depth: np.ndarray        # (33,) the model's relative depth, image pixels (hips = 0)
    visibility: np.ndarray   # (33,) 0..1: in view and not occluded
    presence: np.ndarray     # (33,) 0..1: inside the crop
    score: float             # the model's person-present probability
    crop: Optional[RotatedSquare] = None   # the crop they were read from
    # The hand landmark model's hand-present probability at each wrist the body stage
    # looked at ("left", "right"; see HandCheck); no entry: not looked at.
    hand_presence: Dict[str, float] = field(default_factory=dict)

    def point(self, name: str) -> np.ndarray:
        return self.points[LANDMARK[name]]

    def visible(self, name: str, threshold: float = 0.5) -> bool:
        return bool(self.visibility[LANDMARK[name]] >= threshold)

    def toward_camera(self, name: str, of: str) -> float:
        """How far landmark `name` lies in front of landmark `of` in the model's
        relative depth, in shoulder widths (image pixels, both)."""
        dz = self.depth[LANDMARK[of]] - self.depth[LANDMARK[name]]
        width = float(np.hypot(*(self.point("left_shoulder") - self.point("right_shoulder"))))
        return float(dz) / max(width, 1e-6)

    def hand_crop(self, arm: str, side: float, centre: float) -> RotatedSquare:
        """The hand landmark model's crop for one arm's hand, top toward the fingers:
        `side` palm lengths wide, centred `centre` palm lengths from the wrist toward
        the index and little fingers' mean (index twice), whose distance from the
        wrist is the palm length (BlazePose puts them on the knuckles). Holistic's
        crop from the pose is side 5.4, centre 1.2, made for its re-crop model."""
        wrist = self.point(arm + "_wrist")
        middle = (2.0 * self.point(arm + "_index") + self.point(arm + "_pinky")) / 3.0
        up, palm = unit(middle - wrist)
        at = wrist + centre * palm * up
        return RotatedSquare(float(at[0]), float(at[1]), max(side * palm, 4.0),
                             float(up[0]), float(up[1]))


@dataclass
class HandLandmarks:
    points: np.ndarray       # (21, 2) image pixels, wrist first
    presence: float          # 0..1: a hand is in the crop
    right: float             # 0..1: a right hand (mirror-image convention of the model)
    crop: RotatedSquare


def decode_poses(raw: np.ndarray, logits: np.ndarray, anchors: np.ndarray, region: Region,
                 threshold: float, nms_iou: float
                 ) -> List[Tuple[float, np.ndarray, np.ndarray]]:
    """(score, box (cx, cy, w, h), keypoints (4, 2)) per person, image pixels, from the
    pose detector's raw (N, 12) output and (N,) logits."""
    size = POSE_DETECTOR.input_size
    scores = sigmoid(logits)
    keep = scores >= threshold
    if not keep.any():
        return []
    raw, scores, anchors = raw[keep], scores[keep], anchors[keep]
    # Boxes and keypoints are offsets from the anchor, in input pixels; decoded together
    # so that weighted NMS averages the keypoints with the boxes.
    values = raw / size
    values[:, 0:2] += anchors
    values[:, 4::2] += anchors[:, :1]
    values[:, 5::2] += anchors[:, 1:]
    kept, kept_scores = nms(values, scores, nms_iou, weighted=True)
    return [(float(s), v[:4], v[4:].reshape(POSE_KEYPOINTS, 2))
            for v, s in zip(region.to_image(kept), kept_scores)]


class PoseDetector:
    """BlazePose's person detector on the whole image (letterboxed)."""

    def __init__(self, path: str, threads: int = 1, threshold: float = 0.5,
                 nms_iou: float = 0.3):
        self.session = onnx_session(path, threads)
        self.spec = POSE_DETECTOR
        shape = self.session.get_inputs()[0].shape
        if list(shape[1:]) != [3, self.spec.input_size, self.spec.input_size]:
            raise ModelError("%s takes input %s, expected [1, 3, 224, 224]" % (path, shape))
        self.anchors = ssd_anchor_centres(self.spec)
        self.threshold = threshold
        self.nms_iou = nms_iou
        self.input_name = self.session.get_inputs()[0].name

    def detect(self, image: np.ndarray, region: Optional[Region] = None
               ) -> List[Tuple[float, np.ndarray, np.ndarray]]:
        """(score, box (cx, cy, w, h), keypoints (4, 2)) per person, image pixels, in
        `region` (default: the whole image, letterboxed)."""
        if region is None:
            h, w = image.shape[:2]
            region = Region.whole(w, h)
        x = model_input(region.sample(image, self.spec.input_size), -1.0, 1.0)
        raw, logits = self.session.run(None, {self.input_name: x})
        return decode_poses(raw.reshape(-1, self.spec.num_coords), logits.reshape(-1),
                            self.anchors, region, self.threshold, self.nms_iou)

    @staticmethod
    def crop_of(keypoints: np.ndarray) -> RotatedSquare:
        """The landmark model's crop for a detected person (pose_detection_to_roi)."""
        return RotatedSquare.aligned(keypoints[0], keypoints[1], 2.0, ROI_SCALE)


class PoseLandmarker:
    """BlazePose's landmark model (pose_landmark_full) on one person's crop."""

    def __init__(self, path: str, threads: int = 1):
        self.session = onnx_session(path, threads)
        shape = self.session.get_inputs()[0].shape
        if len(shape) != 4 or shape[1] != 3 or shape[2] != shape[3]:
            raise ModelError("%s takes input %s, expected [1, 3, S, S]" % (path, shape))
        self.size = int(shape[2])
        self.input_name = self.session.get_inputs()[0].name
        outputs = [o.name for o in self.session.get_outputs()]
        self.outputs = outputs[:2]   # landmarks (1, 195), person flag (1, 1)

    def landmarks(self, image: np.ndarray, crop: RotatedSquare) -> BodyLandmarks:
        x = model_input(crop.sample(image, self.size), 0.0, 1.0)
        raw, flag = self.session.run(self.outputs, {self.input_name: x})
        return self.decode(raw.reshape(-1), float(np.asarray(flag).reshape(-1)[0]), crop)

    def decode(self, raw: np.ndarray, flag: float, crop: RotatedSquare) -> BodyLandmarks:
        values = raw.reshape(-1, 5)   # x, y, z, visibility logit, presence logit
        points = crop.to_image(values[:, :2], self.size)
        depth = values[:AUX_CENTRE, 2] * (crop.side / self.size)   # crop to image pixels
        return BodyLandmarks(points=points[:AUX_CENTRE], depth=depth,
                             visibility=sigmoid(values[:AUX_CENTRE, 3]),
                             presence=sigmoid(values[:AUX_CENTRE, 4]), score=flag,
                             crop=self.next_crop(points))

    @staticmethod
    def next_crop(points: np.ndarray) -> RotatedSquare:
        """The crop for the next frame, from this one's auxiliary points
        (pose_landmarks_to_roi)."""
        return RotatedSquare.aligned(points[AUX_CENTRE], points[AUX_SCALE], 2.0, ROI_SCALE)


class HandLandmarker:
    """The hand landmark model on a square crop of a hand: 21 points and the
    probability that a hand is there at all (the body stage's check of its hands)."""

    def __init__(self, path: str, threads: int = 1):
        self.session = onnx_session(path, threads)
        shape = self.session.get_inputs()[0].shape
        self.size = int(shape[2])
        self.input_name = self.session.get_inputs()[0].name
        # (1, 63) image landmarks, (1, 1) presence, (1, 1) handedness, (1, 63) world.
        self.outputs = [o.name for o in self.session.get_outputs()][:3]

    def landmarks(self, image: np.ndarray, crop: RotatedSquare) -> HandLandmarks:
        x = model_input(crop.sample(image, self.size), 0.0, 1.0)
        raw, presence, handedness = self.session.run(self.outputs, {self.input_name: x})
        points = crop.to_image(raw.reshape(-1, 3)[:, :2], self.size)
        return HandLandmarks(points, float(np.ravel(presence)[0]),
                             float(np.ravel(handedness)[0]), crop)
