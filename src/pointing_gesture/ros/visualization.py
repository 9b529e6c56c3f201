"""rviz output: gesture markers and the blue/red ROI cloud of the paper's figure."""
from __future__ import annotations

import struct
from typing import Sequence

import numpy as np
from geometry_msgs.msg import Point
from sensor_msgs.msg import PointCloud2, PointField
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray

from ..camera import PinholeCamera
from ..gesture import Candidate, Gesture
from .conversions import point_msg

KEPT_RGB = (0, 0, 255)       # blue: depth points the filter kept
REJECTED_RGB = (255, 0, 0)   # red: rejected as background or noise

_CLOUD_FIELDS = [
    PointField("x", 0, PointField.FLOAT32, 1),
    PointField("y", 4, PointField.FLOAT32, 1),
    PointField("z", 8, PointField.FLOAT32, 1),
    PointField("rgb", 12, PointField.FLOAT32, 1),
]


def _packed_rgb(rgb) -> float:
    r, g, b = rgb
    return struct.unpack("<f", struct.pack("<I", (r << 16) | (g << 8) | b))[0]


def cluster_cloud(candidates: Sequence[Candidate], camera: PinholeCamera, header) -> PointCloud2:
    """Every ROI depth point of every box, blue if kept, red if rejected, in the
    camera optical frame. `camera` is the depth image's."""
    rois = [c.keypoint.roi for c in candidates]
    count = sum(r.z.size for r in rois)
    cloud = np.zeros(count, dtype=[("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("rgb", "<f4")])
    if count:
        u = np.concatenate([r.u for r in rois])
        v = np.concatenate([r.v for r in rois])
        z = np.concatenate([r.z for r in rois])
        kept = np.concatenate([r.inliers for r in rois])
        xyz = camera.deproject(u, v, z)
        cloud["x"], cloud["y"], cloud["z"] = xyz[:, 0], xyz[:, 1], xyz[:, 2]
        cloud["rgb"] = np.where(kept, _packed_rgb(KEPT_RGB), _packed_rgb(REJECTED_RGB))
    msg = PointCloud2()
    msg.header = header
    msg.height, msg.width = 1, count
    msg.fields = _CLOUD_FIELDS
    msg.is_bigendian = False
    msg.point_step = 16
    msg.row_step = 16 * count
    msg.is_dense = True
    msg.data = cloud.tobytes()
    return msg


def _marker(header, ns: str, marker_id: int, kind: int, rgba) -> Marker:
    m = Marker()
    m.header = header
    m.ns = ns
    m.id = marker_id
    m.type = kind
    m.action = Marker.ADD
    m.pose.orientation.w = 1.0
    m.color = ColorRGBA(*rgba)
    m.lifetime.secs, m.lifetime.nsecs = 0, 500000000  # vanish when gestures stop
    return m


def gesture_markers(gestures: Sequence[Gesture], header, ground_frame: str,
                    camera_to_ground) -> MarkerArray:
    """Per person: a face-to-hand arrow, the ray on to the target, and the target.
    Drawn in the ground frame so the ray and target sit on the floor in rviz."""
    markers = MarkerArray()
    clear = Marker()
    clear.header = header
    clear.action = Marker.DELETEALL
    markers.markers.append(clear)
    ground_header = type(header)(seq=header.seq, stamp=header.stamp, frame_id=ground_frame)
    for i, g in enumerate(gestures):
        face = camera_to_ground.apply(g.face_position)
        hand = camera_to_ground.apply(g.hand_position)
        colour = (0.1, 0.9, 0.1, 1.0) if g.is_pointing else (0.6, 0.6, 0.6, 0.8)
        arrow = _marker(ground_header, "arm", i, Marker.ARROW, colour)
        arrow.points = [point_msg(face), point_msg(hand)]
        arrow.scale.x, arrow.scale.y, arrow.scale.z = 0.05, 0.1, 0.12
        markers.markers.append(arrow)
        if g.target_valid:
            ray = _marker(ground_header, "ray", i, Marker.LINE_STRIP, (1.0, 0.8, 0.0, 1.0))
            ray.points = [point_msg(hand), point_msg(g.target)]
            ray.scale.x = 0.015
            target = _marker(ground_header, "target", i, Marker.CYLINDER,
                             (1.0, 0.3, 0.0, 0.9) if g.is_pointing else (0.6, 0.6, 0.6, 0.6))
            target.pose.position = Point(float(g.target[0]), float(g.target[1]), 0.01)
            target.scale.x = target.scale.y = 0.3
            target.scale.z = 0.02
            markers.markers.extend([ray, target])
    return markers
