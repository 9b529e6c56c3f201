"""sim_camera_node: the simulated RGB-D camera and detector (pointing_gesture.sim) on
ROS topics. Publishes what a RealSense driver and the detector node would
(rgb/image_rect_color, rgb/camera_info, depth_registered/image_rect, detections) and
the camera's mount transform, at ~rate, from the scenario file ~scenario."""
from __future__ import annotations

import os
import threading
import time

import rospy
import tf2_ros
from cv_bridge import CvBridge
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import CameraInfo, Image

from pointing_gesture.msg import DetectionArray

from ...sim.scenario import Scenario, SimulatedCamera
from ..conversions import transform_from_msg, transform_msg
from ..node import run
from ..params import ParamError, ParamReader
from ..throttled_log import ThrottledLog
from .messages import TOPICS, default_scenario, frame_messages


class SimCameraNode:
    def __init__(self):
        reader = ParamReader()
        path = reader.get("scenario", "") or default_scenario()
        self.scenario = Scenario.from_file(path)
        self.sim = SimulatedCamera(self.scenario, seed=reader.get("seed", 0))
        self.base_frame = reader.get("base_frame", "base_footprint")
        self.camera_frame = reader.get("camera_frame", "camera_color_optical_frame")
        self.world_frame = reader.get("world_frame", self.base_frame)
        rate = reader.get("rate", 30.0)
        # With ~publish_clock the simulator owns ROS time (run the others with
        # use_sim_time): each frame advances the clock by one period, so the stream is
        # 30 Hz in ROS time even when this machine cannot render 30 frames a second.
        self.publish_clock = reader.get("publish_clock", False)
        # Below 1, ROS time runs slower than the wall clock: room for slow consumers
        # (rviz on software GL, say).
        self.real_time_factor = reader.get("real_time_factor", 1.0)
        for name, value in (("rate", rate), ("real_time_factor", self.real_time_factor)):
            if not value > 0:
                raise ParamError(name, "must be positive, not %r" % value)
        self.period = 1.0 / rate
        reader.warn_unused("sim_camera_node")
        self.log = ThrottledLog("sim_camera_node")
        self.bridge = CvBridge()
        types = {"rgb": Image, "info": CameraInfo, "depth": Image, "detections": DetectionArray}
        self.pubs = {k: rospy.Publisher(TOPICS[k], types[k], queue_size=2) for k in TOPICS}
        self.static_tf = tf2_ros.StaticTransformBroadcaster()
        self.static_tf.sendTransform(transform_msg(self.scenario.mount.optical_to_base,
                                                   self.base_frame, self.camera_frame,
                                                   rospy.Time.now()))
        if self.world_frame != self.base_frame:
            self.tf_buffer = tf2_ros.Buffer()
            self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)
        if self.publish_clock:
            self.clock_pub = rospy.Publisher("/clock", Clock, queue_size=10)
            self.sim_time = 1.0
            self.start = self.sim_time
            self.thread = threading.Thread(target=self.run_clocked, daemon=True)
            self.thread.start()
        else:
            self.start = rospy.get_time()
            self.timer = rospy.Timer(rospy.Duration(self.period), self.tick, reset=True)
            rospy.on_shutdown(self.timer.shutdown)
        rospy.loginfo("sim_camera_node: scenario %s, %d person(s), people in %s",
                      os.path.abspath(path), len(self.scenario.actors), self.world_frame)

    def base_to_world(self):
        """Where the robot stands among the people (they stand in world_frame)."""
        if self.world_frame == self.base_frame:
            return None
        try:
            t = self.tf_buffer.lookup_transform(self.world_frame, self.base_frame, rospy.Time(0))
        except tf2_ros.TransformException as why:
            self.log.warn("waiting for %s -> %s: %s" % (self.world_frame, self.base_frame, why))
            return False
        return transform_from_msg(t.transform)

    def tick(self, _event=None, stamp=None):
        base_to_world = self.base_to_world()
        if base_to_world is False:
            return
        stamp = stamp or rospy.Time.now()
        frame = self.sim.frame(stamp.to_sec() - self.start, base_to_world)
        msgs = frame_messages(frame, self.sim.camera, stamp, self.camera_frame, self.bridge)
        for key in ("info", "rgb", "depth", "detections"):
            self.pubs[key].publish(msgs[key])

    def run_clocked(self):
        """Advance the clock one period, publish that frame, and keep no faster than
        real time."""
        next_wall = time.monotonic()
        while not rospy.is_shutdown():
            self.sim_time += self.period
            stamp = rospy.Time.from_sec(self.sim_time)
            self.clock_pub.publish(Clock(clock=stamp))
            self.tick(stamp=stamp)
            next_wall += self.period / self.real_time_factor
            delay = next_wall - time.monotonic()
            if delay > 0:
                time.sleep(delay)
            else:
                next_wall = time.monotonic()  # behind: slower than real time, no burst


def main():
    run("sim_camera_node", SimCameraNode, (OSError, ValueError, TypeError, KeyError),
        "cannot load the scenario")
