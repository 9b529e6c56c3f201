"""frame_player_node: real RGB-D frames from a folder (../shared/testdata/d435_*) played
as a live camera: rgb/image_rect_color (bgr8), rgb/camera_info and
depth_registered/image_rect (16UC1 mm), stamped now, at ~rate, with the camera's mount
on tf. What a RealSense driver would publish, from recorded frames, so the real
detector, pointing and behaviour nodes can be run and tested without a camera.

~playlist: a list of [frame, seconds] (each frame held that long), played once; empty:
every frame in order and back again, one frame per tick, in a loop (a varied stream,
for benchmarks). ~playing (latched std_msgs/String, JSON) says which frame is on and
its label (labels.json), at each change."""
from __future__ import annotations

import json
import math
import os
import threading
import time
from typing import Dict, List, Tuple

import cv2
import rosgraph
import rospy
import tf2_ros
from cv_bridge import CvBridge
from sensor_msgs.msg import CameraInfo, Image
from std_msgs.msg import String

from .params import ParamError, ParamReader
from ..datasets import StreamCanvas, d435_camera
from ..geometry import level_camera_to_ground
from .conversions import camera_info_msg, transform_msg
from .node import run


def parse_playlist(value, available: List[str]) -> List[Tuple[str, float]]:
    """[[name, seconds], ...] checked against the folder's frames."""
    playlist = []
    for item in value or []:
        if not isinstance(item, (list, tuple)) or len(item) != 2:
            raise ValueError("~playlist items must be [frame, seconds], not %r" % (item,))
        name, seconds = str(item[0]), float(item[1])
        if name not in available:
            raise ValueError("~playlist frame %r is not in the folder (have %s..%s)"
                             % (name, available[0], available[-1]))
        if not seconds > 0:
            raise ValueError("~playlist seconds must be positive, not %r" % seconds)
        playlist.append((name, seconds))
    return playlist


class FramePlayerNode:
    def __init__(self):
        reader = ParamReader()
        self.folder = reader.get("folder", "")
        if not self.folder:
            raise ParamError("folder", "must be set (a folder of recorded frames)")
        names = sorted(os.path.splitext(n)[0] for n in os.listdir(
            os.path.join(self.folder, "color")) if n.endswith(".png"))
        if not names:
            raise ValueError("no colour frames in %s/color" % self.folder)
        self.playlist = parse_playlist(reader.get("playlist", []), names)
        self.sequence = names + names[-2:0:-1]  # forth and back: no jump at the loop
        self.rate = reader.get("rate", 30.0)
        if not self.rate > 0:
            raise ParamError("rate", "must be positive, not %r" % self.rate)
        self.wait_for = reader.get("wait_for", 0)
        labels_path = os.path.join(self.folder, "labels.json")
        self.labels: Dict[str, dict] = {}
        if os.path.isfile(labels_path):
            with open(labels_path) as f:
                self.labels = json.load(f)["frames"]
        self.camera = d435_camera(self.folder)
        # ~canvas: a D435 stream ("1280x720", "640x360") the frames are put on, as that
        # stream would show the same scene (bench_system times a 1280x720 stream so).
        canvas = reader.get("canvas", "")
        try:
            self.canvas = StreamCanvas.of(self.camera, canvas) if canvas else None
        except ValueError as why:
            raise ParamError("canvas", str(why)) from why
        if self.canvas is not None:
            self.camera = self.canvas.camera
        self.frame_id = reader.get("camera_frame", "camera_color_optical_frame")
        base_frame = reader.get("base_frame", "base_footprint")
        mount = level_camera_to_ground(reader.get("camera_height", 1.0),
                                       math.radians(reader.get("pitch_deg", 0.0)))
        reader.warn_unused("frame_player_node")
        self.bridge = CvBridge()
        self.cache: Dict[str, Tuple[Image, Image]] = {}
        self.pubs = {"rgb": rospy.Publisher("rgb/image_rect_color", Image, queue_size=2),
                     "info": rospy.Publisher("rgb/camera_info", CameraInfo, queue_size=2),
                     "depth": rospy.Publisher("depth_registered/image_rect", Image,
                                              queue_size=2)}
        self.playing_pub = rospy.Publisher("~playing", String, queue_size=10, latch=True)
        self.static_tf = tf2_ros.StaticTransformBroadcaster()
        self.static_tf.sendTransform(transform_msg(mount, base_frame, self.frame_id,
                                                   rospy.Time.now()))
        self.thread = threading.Thread(target=self.play, daemon=True)
        self.thread.start()
        rospy.loginfo("frame_player_node: %s, %s at %.0f Hz", self.folder,
                      "%d frames held %.1f s in all" % (
                          len(self.playlist), sum(s for _, s in self.playlist))
                      if self.playlist else "all %d frames in a loop" % len(names), self.rate)

    def messages(self, name: str) -> Tuple[Image, Image]:
        if name not in self.cache:
            rgb = cv2.imread(os.path.join(self.folder, "color", name + ".png"))
            depth = cv2.imread(os.path.join(self.folder, "depth", name + ".png"),
                               cv2.IMREAD_UNCHANGED)
            if rgb is None or depth is None or depth.dtype.name != "uint16":
                raise OSError("cannot read frame %s (colour and 16-bit depth) in %s"
                              % (name, self.folder))
            if self.canvas is not None:
                rgb, depth = self.canvas.place(rgb), self.canvas.place(depth, depth=True)
            self.cache[name] = (self.bridge.cv2_to_imgmsg(rgb, "bgr8"),
                                self.bridge.cv2_to_imgmsg(depth, "16UC1"))
        return self.cache[name]

    def publish(self, name: str) -> None:
        rgb, depth = self.messages(name)
        stamp = rospy.Time.now()
        for msg in (rgb, depth):
            msg.header.stamp, msg.header.frame_id = stamp, self.frame_id
        self.pubs["info"].publish(camera_info_msg(self.camera, rgb.header))
        self.pubs["rgb"].publish(rgb)
        self.pubs["depth"].publish(depth)

    def announce(self, name: str) -> None:
        label = dict(self.labels.get(name, {}), frame=name, since=rospy.get_time())
        self.playing_pub.publish(String(json.dumps(label, sort_keys=True)))

    def ticks(self):
        """(frame, is a new segment) for every tick, in order."""
        if self.playlist:
            for name, seconds in self.playlist:
                for i in range(max(1, int(round(seconds * self.rate)))):
                    yield name, i == 0
            return
        while True:
            for name in self.sequence:
                yield name, True

    def subscribers(self) -> int:
        """How many nodes subscribe to any of the camera topics; 0 while one the
        master lists is not connected yet (its first frames would be lost)."""
        topics = {pub.resolved_name: pub for pub in self.pubs.values()}
        try:
            _, subscribed, _ = rosgraph.Master(rospy.get_name()).getSystemState()
        except (OSError, rosgraph.MasterException) as why:   # the master going down
            rospy.logwarn_throttle(5.0, "frame_player_node: cannot ask the master: %s" % why)
            return 0
        nodes = set()
        for topic, names in subscribed:
            if topic in topics:
                if topics[topic].get_num_connections() < len(names):
                    return 0
                nodes.update(names)
        return len(nodes)

    def play(self):
        # ~wait_for: start once that many nodes subscribe to the camera's topics (the
        # detector to the colour image, once its models are loaded; the pointing node
        # to camera_info and depth), so no frame is lost to start-up.
        wanted = self.wait_for
        while (wanted and not rospy.is_shutdown()
               and self.subscribers() < wanted):
            rospy.loginfo_throttle(5.0, "frame_player_node: waiting for %d node(s) to "
                                   "subscribe to %s" % (wanted, ", ".join(
                                       pub.resolved_name for pub in self.pubs.values())))
            time.sleep(0.1)
        period = 1.0 / self.rate
        next_wall = time.monotonic()
        for name, new in self.ticks():
            if rospy.is_shutdown():
                return
            if new:
                self.announce(name)
            self.publish(name)
            next_wall += period
            delay = next_wall - time.monotonic()
            if delay > 0:
                time.sleep(delay)
            else:
                next_wall = time.monotonic()  # behind: no burst to catch up
        self.playing_pub.publish(String(json.dumps({"frame": "", "state": "done",
                                                    "since": rospy.get_time()})))


def main():
    run("frame_player_node", FramePlayerNode, (OSError, ValueError, TypeError, KeyError),
        "cannot play the frames")
