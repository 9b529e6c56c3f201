"""Messages <-> the plain values of the core. No arithmetic on pixels here beyond
decoding an image's bytes."""
from __future__ import annotations

import math
from typing import List, Tuple

import cv2
import numpy as np
from geometry_msgs.msg import Point, PointStamped, TransformStamped, Vector3
from sensor_msgs.msg import CameraInfo

from ..camera import InvalidCamera, PinholeCamera
from ..boxes import Box, Detection
from ..geometry import RigidTransform
from ..keypoints import DEPTH_SCALES, DepthImage, UnsupportedEncoding
from ..gesture import Gesture

# numpy dtypes of the depth encodings we accept, as cv_bridge would give them.
_DEPTH_DTYPES = {"16UC1": np.uint16, "mono16": np.uint16, "32FC1": np.float32}


class InputError(ValueError):
    """A message that cannot be used; the text says why, for the log."""


# Colour encodings: (dtype, channels, the cv2 conversion to BGR or None). Bayer names
# are OpenCV's shifted by one, as cv_bridge maps them.
_COLOUR = {
    "bgr8": (np.uint8, 3, None), "rgb8": (np.uint8, 3, cv2.COLOR_RGB2BGR),
    "bgra8": (np.uint8, 4, cv2.COLOR_BGRA2BGR), "rgba8": (np.uint8, 4, cv2.COLOR_RGBA2BGR),
    "mono8": (np.uint8, 1, cv2.COLOR_GRAY2BGR),
    "bgr16": (np.uint16, 3, None), "rgb16": (np.uint16, 3, cv2.COLOR_RGB2BGR),
    "bgra16": (np.uint16, 4, cv2.COLOR_BGRA2BGR), "rgba16": (np.uint16, 4, cv2.COLOR_RGBA2BGR),
    "mono16": (np.uint16, 1, cv2.COLOR_GRAY2BGR),
    "yuv422": (np.uint8, 2, cv2.COLOR_YUV2BGR_UYVY),
    "yuv422_yuy2": (np.uint8, 2, cv2.COLOR_YUV2BGR_YUY2),
    "bayer_rggb8": (np.uint8, 1, cv2.COLOR_BayerBG2BGR),
    "bayer_bggr8": (np.uint8, 1, cv2.COLOR_BayerRG2BGR),
    "bayer_gbrg8": (np.uint8, 1, cv2.COLOR_BayerGR2BGR),
    "bayer_grbg8": (np.uint8, 1, cv2.COLOR_BayerGB2BGR),
}
# Encodings that name only a type carry no channel order: OpenCV's is assumed, which
# is what cv_bridge's cv2_to_imgmsg(frame) publishes when given no encoding.
UNNAMED_COLOUR = {"8UC3": "bgr8", "8UC1": "mono8", "8UC4": "bgra8"}
COLOUR_ENCODINGS = tuple(sorted(set(_COLOUR) | set(UNNAMED_COLOUR)))
MIN_IMAGE_SIDE = 16


def bgr_from_msg(msg) -> np.ndarray:
    """sensor_msgs/Image of any colour or grey encoding to a contiguous BGR uint8
    array, rows read by the message's step (cv_bridge's Python side ignores it)."""
    encoding = UNNAMED_COLOUR.get(msg.encoding, msg.encoding)
    if encoding in ("16UC1", "32FC1"):
        raise InputError("image encoding %r is a depth encoding, not supported here: is "
                         "the colour image remapped onto the depth one?" % msg.encoding)
    if encoding not in _COLOUR:
        raise InputError("image encoding %r is not supported (use %s)"
                         % (msg.encoding, ", ".join(COLOUR_ENCODINGS)))
    dtype, channels, code = _COLOUR[encoding]
    dtype = np.dtype(dtype).newbyteorder(">" if msg.is_bigendian else "<")
    row_bytes = msg.width * channels * dtype.itemsize
    if (msg.width < MIN_IMAGE_SIDE or msg.height < MIN_IMAGE_SIDE or msg.step < row_bytes
            or len(msg.data) < msg.step * msg.height):
        raise InputError("image %dx%d (step %d) with %d bytes is empty, tiny or truncated"
                         % (msg.width, msg.height, msg.step, len(msg.data)))
    buffer = np.frombuffer(msg.data, dtype=np.uint8, count=msg.step * msg.height)
    rows = np.ascontiguousarray(buffer.reshape(msg.height, msg.step)[:, :row_bytes])
    image = rows.view(dtype).reshape((msg.height, msg.width, channels)[:2 + (channels > 1)])
    if dtype.itemsize == 2:
        # 0..65535 onto 0..255, rounded, as cv_bridge scales it
        image = cv2.convertScaleAbs(image.astype(np.uint16, copy=False), alpha=255.0 / 65535)
    if code is not None:
        image = cv2.cvtColor(image, code)
    return np.ascontiguousarray(image)


def depth_from_msg(msg) -> DepthImage:
    """sensor_msgs/Image (16UC1/mono16 millimetres or 32FC1 metres) to a DepthImage,
    checking the buffer before trusting it."""
    if msg.encoding not in DEPTH_SCALES:
        raise InputError("depth image encoding %r is not supported (expected %s)"
                         % (msg.encoding, ", ".join(sorted(DEPTH_SCALES))))
    dtype = np.dtype(_DEPTH_DTYPES[msg.encoding])
    if msg.is_bigendian:
        dtype = dtype.newbyteorder(">")
    if msg.width == 0 or msg.height == 0:
        raise InputError("depth image is empty (%dx%d)" % (msg.width, msg.height))
    row_bytes = msg.width * dtype.itemsize
    if msg.step < row_bytes or len(msg.data) < msg.step * msg.height:
        raise InputError("depth image buffer is too short: %d bytes for %dx%d, step %d"
                         % (len(msg.data), msg.width, msg.height, msg.step))
    buffer = np.frombuffer(msg.data, dtype=np.uint8, count=msg.step * msg.height)
    rows = buffer.reshape(msg.height, msg.step)[:, :row_bytes]
    data = np.ascontiguousarray(rows).view(dtype).reshape(msg.height, msg.width)
    try:
        return DepthImage.from_array(data.astype(dtype.newbyteorder("=")), msg.encoding)
    except (UnsupportedEncoding, ValueError) as why:
        raise InputError(str(why)) from why


def bgr_from_compressed(msg) -> np.ndarray:
    """sensor_msgs/CompressedImage (image_transport's `compressed`: JPEG or PNG of any
    colour or grey encoding) to a contiguous BGR uint8 array."""
    if "compressedDepth" in msg.format:
        raise InputError("compressed image format %r is a depth image's, not supported "
                         "here: is the colour image remapped onto the depth one?" % msg.format)
    image = cv2.imdecode(np.frombuffer(msg.data, np.uint8), cv2.IMREAD_COLOR) \
        if len(msg.data) else None
    if image is None:
        raise InputError("compressed image (format %r, %d bytes) could not be decoded"
                         % (msg.format, len(msg.data)))
    if image.shape[0] < MIN_IMAGE_SIDE or image.shape[1] < MIN_IMAGE_SIDE:
        raise InputError("compressed image %dx%d is tiny" % (image.shape[1], image.shape[0]))
    return np.ascontiguousarray(image)


def camera_from_msg(msg) -> PinholeCamera:
    try:
        return PinholeCamera.from_matrices(msg.K, msg.P, msg.width, msg.height)
    except InvalidCamera as why:
        raise InputError("camera_info unusable: %s" % why) from why


def detections_from_msg(msg) -> Tuple[List[Detection], List[str]]:
    """DetectionArray to core detections; malformed ones are dropped with a reason."""
    detections: List[Detection] = []
    problems: List[str] = []
    for index, d in enumerate(msg.detections):
        values = (d.x, d.y, d.width, d.height, d.score)
        if not all(math.isfinite(v) for v in values):
            problems.append("detection %d has NaN or infinite values" % index)
            continue
        box = Box(d.x, d.y, d.width, d.height)
        if not box.is_valid():
            problems.append("detection %d has zero or negative size" % index)
            continue
        detections.append(Detection(int(d.label), box, float(d.score), int(d.track_id)))
    return detections, problems


def transform_from_msg(transform) -> RigidTransform:
    """geometry_msgs/Transform to a RigidTransform."""
    t, q = transform.translation, transform.rotation
    return RigidTransform.from_quaternion((t.x, t.y, t.z), (q.x, q.y, q.z, q.w))


def point_msg(xyz) -> Point:
    return Point(float(xyz[0]), float(xyz[1]), float(xyz[2]))


def gesture_to_msg(gesture: Gesture, header, ground_frame: str):
    from pointing_gesture.msg import PointingGesture

    msg = PointingGesture()
    msg.header = header
    msg.face = point_msg(gesture.face_position)
    msg.hand = point_msg(gesture.hand_position)
    msg.direction = Vector3(*(float(c) for c in gesture.direction))
    msg.hand_face_distance = float(gesture.arm.extension)
    msg.method = gesture.method
    msg.face_points = gesture.face.keypoint.n_inliers
    msg.hand_points = gesture.hand.keypoint.n_inliers
    msg.is_pointing = bool(gesture.is_pointing)
    msg.target = PointStamped()
    msg.target.header.stamp = header.stamp
    msg.target.header.frame_id = ground_frame
    msg.target_valid = bool(gesture.target_valid)
    if gesture.target_valid:
        msg.target.point = point_msg(gesture.target)
    msg.face_track_id = gesture.face.detection.track_id
    msg.hand_track_id = gesture.hand.detection.track_id
    return msg


def is_finite_msg(msg) -> bool:
    """No NaN or infinity anywhere in a PointingGesture's numbers."""
    values = [msg.face.x, msg.face.y, msg.face.z, msg.hand.x, msg.hand.y, msg.hand.z,
              msg.direction.x, msg.direction.y, msg.direction.z, msg.hand_face_distance,
              msg.target.point.x, msg.target.point.y, msg.target.point.z]
    return all(math.isfinite(v) for v in values)


def camera_info_msg(camera: PinholeCamera, header) -> CameraInfo:
    msg = CameraInfo()
    msg.header = header
    msg.width, msg.height = camera.width, camera.height
    msg.distortion_model = "plumb_bob"
    msg.D = [0.0] * 5
    msg.K = [camera.fx, 0.0, camera.cx, 0.0, camera.fy, camera.cy, 0.0, 0.0, 1.0]
    msg.R = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
    msg.P = [camera.fx, 0.0, camera.cx, 0.0, 0.0, camera.fy, camera.cy, 0.0, 0.0, 0.0, 1.0, 0.0]
    return msg


def transform_msg(transform: RigidTransform, parent: str, child: str, stamp) -> TransformStamped:
    msg = TransformStamped()
    msg.header.stamp = stamp
    msg.header.frame_id = parent
    msg.child_frame_id = child
    t = transform.translation
    q = transform.quaternion_xyzw()
    msg.transform.translation.x, msg.transform.translation.y, msg.transform.translation.z = t
    (msg.transform.rotation.x, msg.transform.rotation.y, msg.transform.rotation.z,
     msg.transform.rotation.w) = q
    return msg


def detections_to_msg(detections, header):
    """Core detections to a DetectionArray with the image's header."""
    from pointing_gesture.msg import Detection as DetectionMsg
    from pointing_gesture.msg import DetectionArray

    return DetectionArray(header=header, detections=[
        DetectionMsg(label=d.label, score=d.score, x=d.box.cx, y=d.box.cy, width=d.box.width,
                     height=d.box.height, track_id=d.track_id) for d in detections])


def bodies_to_msg(bodies, header):
    """Body landmarks (detection.landmarks.BodyLandmarks) to a BodyLandmarksArray."""
    from pointing_gesture.msg import BodyLandmarks as BodyMsg
    from pointing_gesture.msg import BodyLandmarksArray

    return BodyLandmarksArray(header=header, bodies=[
        BodyMsg(score=float(b.score), x=b.points[:, 0].tolist(), y=b.points[:, 1].tolist(),
                visibility=b.visibility.tolist()) for b in bodies])


def bodies_from_msg(msg) -> Tuple[list, List[str]]:
    """BodyLandmarksArray to BodyLandmarks; malformed ones are dropped with a reason."""
    from ..detection.landmarks import POSE_LANDMARKS, BodyLandmarks

    count = len(POSE_LANDMARKS)
    bodies, problems = [], []
    for index, b in enumerate(msg.bodies):
        if not len(b.x) == len(b.y) == len(b.visibility) == count:
            problems.append("body %d: %d/%d/%d landmarks, expected %d"
                            % (index, len(b.x), len(b.y), len(b.visibility), count))
            continue
        points = np.column_stack((np.asarray(b.x, float), np.asarray(b.y, float)))
        visibility = np.asarray(b.visibility, float)
        if not (np.all(np.isfinite(points)) and np.all(np.isfinite(visibility))
                and math.isfinite(b.score)):
            problems.append("body %d has NaN or infinite values" % index)
            continue
        bodies.append(BodyLandmarks(points, np.zeros(count), visibility, np.ones(count),
                                    float(b.score)))
    return bodies, problems
