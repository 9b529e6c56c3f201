"""A room (floor and back wall) and standing people made of spheres and capsules,
seen by a pinhole camera on a robot. World frame: the floor frame under the robot
(base_footprint: x ahead, y left, z up), floor at z = 0."""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import IntEnum
from typing import List, Optional, Sequence, Tuple

import numpy as np

from ..camera import PinholeCamera
from ..geometry import RigidTransform, level_camera_to_ground
from .shapes import Capsule, Plane, Sphere

class Surface(IntEnum):
    """What each pixel of the label image shows (HAND: the fist's surface, not the
    detector's HAND label of pointing_gesture.boxes)."""

    NOTHING, FLOOR, WALL, HEAD, HAND, BODY = range(6)


@dataclass(frozen=True)
class CameraMount:
    """Intrinsics and mounting, as a RealSense D435 colour stream (640x480) on a
    Pioneer mast. pitch_deg > 0 tilts the view down."""

    fx: float = 615.0
    fy: float = 615.0
    cx: float = 319.5
    cy: float = 239.5
    width: int = 640
    height: int = 480
    camera_height: float = 1.1
    pitch_deg: float = -8.0   # tilted up a little, so a standing person at 1.5 m fits

    @property
    def camera(self) -> PinholeCamera:
        return PinholeCamera(self.fx, self.fy, self.cx, self.cy, self.width, self.height)

    @property
    def optical_to_base(self) -> RigidTransform:
        return level_camera_to_ground(self.camera_height, math.radians(self.pitch_deg))


@dataclass
class Body:
    """A person's primitives (world frame) and the points the truth is made of."""

    parts: List[Tuple[object, int]]        # (Sphere | Capsule, label)
    head: Sphere
    eye: np.ndarray                        # the head's point nearest the camera
    hands: List[Tuple[Sphere, bool]]       # fist, is it the pointing one
    fist_front: Optional[np.ndarray]       # camera-facing point of the pointing fist


@dataclass(frozen=True)
class Person:
    """A person standing at `position` (floor, world frame) facing the camera, who
    points at `target` (floor, world) or, with target None, rests."""

    position: Tuple[float, float]
    height: float = 1.75
    target: Optional[Tuple[float, float]] = None
    arm: str = "auto"          # "left" | "right" | "auto": the arm on the target's side
    eye_hand: float = 0.62     # metres from the eye to the pointing fist
    track_id: int = 1

    def frame(self, camera_xy) -> Tuple[np.ndarray, np.ndarray]:
        """Unit vectors (world): toward the camera (the person's front) and the
        person's left."""
        front = np.asarray(camera_xy, dtype=float) - np.asarray(self.position, dtype=float)
        front = np.append(front / np.linalg.norm(front), 0.0)
        left = np.array([-front[1], front[0], 0.0])
        return front, left

    def body(self, camera_position: np.ndarray) -> Body:
        """The person's primitives in the world frame; the true pointing line runs
        from the eye through the camera-facing point of the pointing fist."""
        h = self.height
        front, left = self.frame(camera_position[:2])
        feet = np.array([self.position[0], self.position[1], 0.0])
        head_r = 0.095 * h / 1.75
        head = feet + np.array([0.0, 0.0, 0.93 * h - 0.02])
        # The eye: the head's point nearest the camera (the person looks at it).
        to_camera = camera_position - head
        eye = head + head_r * to_camera / np.linalg.norm(to_camera)
        neck = feet + np.array([0.0, 0.0, 0.84 * h])
        pelvis = feet + np.array([0.0, 0.0, 0.52 * h])
        shoulder_w = 0.13 * h
        parts = [(Sphere(head, head_r), Surface.HEAD),
                 (Capsule(neck - [0, 0, 0.06], pelvis + [0, 0, 0.05], 0.16 * h / 1.75),
                  Surface.BODY)]
        for side in (1.0, -1.0):
            hip = pelvis + side * 0.055 * h * left
            parts.append((Capsule(hip, feet + side * 0.06 * h * left + [0, 0, 0.05],
                                  0.065 * h / 1.75), Surface.BODY))
        fist_r = 0.045
        pointing_side = 0.0
        fist_front = None
        if self.target is not None:
            target = np.array([self.target[0], self.target[1], 0.0])
            ray = (target - eye) / np.linalg.norm(target - eye)
            fist_front = eye + self.eye_hand * ray
            if self.arm == "auto":
                pointing_side = 1.0 if np.dot(fist_front - eye, left) >= 0 else -1.0
            else:
                pointing_side = 1.0 if self.arm == "left" else -1.0
        hands: List[Tuple[Sphere, bool]] = []
        for side in (1.0, -1.0):
            shoulder = neck + side * shoulder_w * left - [0, 0, 0.03]
            if side == pointing_side:
                # The fist's visible face lies on the eye-to-target line.
                view = camera_position - fist_front
                fist = fist_front - fist_r * view / np.linalg.norm(view)
                elbow = (shoulder + fist) / 2.0 - [0, 0, 0.03]
            else:  # hanging at the side
                elbow = shoulder - [0, 0, 0.30 * h / 1.75] + side * 0.02 * left
                fist = elbow - [0, 0, 0.27 * h / 1.75] + 0.05 * front
            hand = Sphere(fist, fist_r)
            parts += [(Capsule(shoulder, elbow, 0.045), Surface.BODY),
                      (Capsule(elbow, fist, 0.04), Surface.BODY), (hand, Surface.HAND)]
            hands.append((hand, side == pointing_side))
        return Body(parts, parts[0][0], eye, hands, fist_front)


@dataclass
class Truth:
    """What the renderer knows of one person in one frame (camera optical frame)."""

    eye: np.ndarray
    head: Sphere
    hands: List[Tuple[Sphere, bool]]               # fist, is it the pointing one
    target: Optional[np.ndarray]                   # floor point, world frame
    fist_front: Optional[np.ndarray]
    track_id: int


@dataclass
class Rendered:
    depth: np.ndarray     # metres, float32, inf where nothing was hit
    labels: np.ndarray    # uint8 surface labels
    truths: List[Truth] = field(default_factory=list)


@dataclass(frozen=True)
class Room:
    wall_distance: float = 7.0   # metres ahead of the robot

    def planes(self, world_to_optical: RigidTransform):
        """Floor z = 0 and wall x = wall_distance (world), in the optical frame."""
        out = []
        for normal, offset, label in (((0.0, 0.0, 1.0), 0.0, Surface.FLOOR),
                                      ((1.0, 0.0, 0.0), self.wall_distance, Surface.WALL)):
            n = world_to_optical.rotation @ np.array(normal)
            point = world_to_optical.apply(np.array(normal) * offset)
            out.append((Plane(n, float(n @ point)), label))
        return out


def unit_rays(camera: PinholeCamera) -> np.ndarray:
    u, v = np.meshgrid(np.arange(camera.width), np.arange(camera.height))
    rays = np.stack(((u - camera.cx) / camera.fx, (v - camera.cy) / camera.fy,
                     np.ones(u.shape)), axis=-1)
    return rays / np.linalg.norm(rays, axis=-1, keepdims=True)


class Renderer:
    def __init__(self, mount: CameraMount = CameraMount(), room: Room = Room()):
        self.mount = mount
        self.room = room
        self.camera = mount.camera
        self.rays = unit_rays(self.camera)   # reused every frame
        self._room_cache = None

    def _window(self, shape):
        """Pixel rows and columns a sphere or capsule can cover (optical frame): the
        box around its end points' projections, widened by its projected radius."""
        c = self.camera
        points = np.array(shape.extremes())
        nearest = points[:, 2].min() - shape.radius
        if nearest <= 0.05:
            return slice(0, c.height), slice(0, c.width)
        uv = c.project(points)
        du, dv = c.fx * shape.radius / nearest + 2, c.fy * shape.radius / nearest + 2
        u0, u1 = int(max(uv[:, 0].min() - du, 0)), int(min(uv[:, 0].max() + du + 1, c.width))
        v0, v1 = int(max(uv[:, 1].min() - dv, 0)), int(min(uv[:, 1].max() + dv + 1, c.height))
        return slice(v0, max(v0, v1)), slice(u0, max(u0, u1))

    def _room(self, world_to_optical: RigidTransform):
        """Ray lengths and labels of floor and wall; cached while the camera stands still."""
        key = np.concatenate((world_to_optical.rotation.ravel(),
                              world_to_optical.translation)).tobytes()
        if self._room_cache is None or self._room_cache[0] != key:
            t = np.full(self.rays.shape[:2], np.inf)
            labels = np.zeros(t.shape, dtype=np.uint8)
            for plane, label in self.room.planes(world_to_optical):
                hit = plane.intersect(self.rays)
                closer = hit < t
                t[closer], labels[closer] = hit[closer], label
            self._room_cache = (key, t, labels)
        return self._room_cache[1].copy(), self._room_cache[2].copy()

    def render(self, people: Sequence[Person], base_to_world: RigidTransform = None) -> Rendered:
        """Depth along the optical axis and labels. `base_to_world` places the robot
        in the world the people stand in (identity: they stand in base_footprint)."""
        base_to_world = base_to_world or RigidTransform.identity()
        optical_to_world = base_to_world.compose(self.mount.optical_to_base)
        world_to_optical = optical_to_world.inverse()
        camera_position = optical_to_world.translation
        t, labels = self._room(world_to_optical)
        truths = []
        for person in people:
            body = person.body(camera_position)
            for shape, label in body.parts:
                shape = _to_optical(shape, world_to_optical)
                rows, cols = self._window(shape)
                hit = shape.intersect(self.rays[rows, cols])
                window_t, window_l = t[rows, cols], labels[rows, cols]
                closer = hit < window_t
                window_t[closer], window_l[closer] = hit[closer], label
            truths.append(Truth(
                world_to_optical.apply(body.eye), _to_optical(body.head, world_to_optical),
                [(_to_optical(fist, world_to_optical), is_pointing)
                 for fist, is_pointing in body.hands],
                None if person.target is None else np.array([*person.target, 0.0]),
                None if body.fist_front is None else world_to_optical.apply(body.fist_front),
                person.track_id))
        depth = (t * self.rays[..., 2]).astype(np.float32)  # ray length to optical z
        return Rendered(depth, labels, truths)


def _to_optical(shape, world_to_optical: RigidTransform):
    if isinstance(shape, Sphere):
        return Sphere(world_to_optical.apply(shape.centre), shape.radius)
    return Capsule(world_to_optical.apply(shape.a), world_to_optical.apply(shape.b), shape.radius)
