"""A test rig for the fault rostests: a simulated RGB-D camera with perfect boxes
(streamed at a fixed rate, stamped with ROS time), the camera's mount on /tf (not
/tf_static, so it can be stopped), map == base_footprint on /tf_static, a move_base
stand-in that a test starts and kills, and recorders for what the nodes say."""
import os
import signal
import subprocess
import sys
import threading
import time
from xmlrpc.client import ServerProxy

import numpy as np
import rosgraph
import rospy
import tf2_ros
from cv_bridge import CvBridge
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseStamped
from rosgraph_msgs.msg import Log
from sensor_msgs.msg import CameraInfo, Image
from std_msgs.msg import String

from pointing_gesture.geometry import RigidTransform
from pointing_gesture.msg import Detection, DetectionArray, PointingGesture
from pointing_gesture.ros.conversions import camera_info_msg, transform_msg
from pointing_gesture.sim.scenario import Actor, Phase, Scenario, SimulatedCamera
from pointing_gesture.sim.scene import CameraMount
from pointing_gesture.sim.sensor import DepthNoise, DetectorModel

OPTICAL = "camera_color_optical_frame"
STUB = os.path.join(os.path.dirname(os.path.abspath(__file__)), "move_base_stub.py")
TARGET = (1.4, -0.6)


def scene(people=1):
    """One person (or three side by side) pointing at the floor, 1.1 m camera."""
    spots = [((2.5, 0.3), TARGET), ((3.0, 1.2), (1.5, 1.5)), ((3.2, -1.2), (1.8, -1.6))]
    actors = tuple(Actor(position, 1.75, i + 1, (Phase("point", 1e9, target),))
                   for i, (position, target) in enumerate(spots[:people]))
    return Scenario(mount=CameraMount(camera_height=1.1, pitch_deg=0.0),
                    noise=DepthNoise.none(), detector=DetectorModel.perfect(), actors=actors)


class FrameMessages:
    """The three messages of one simulated frame pointing_node takes (camera_info,
    depth, detections), built once and restamped."""

    def __init__(self, scenario):
        sim = SimulatedCamera(scenario)
        frame = sim.frame(0.0)
        bridge = CvBridge()
        self.depth = bridge.cv2_to_imgmsg(frame.depth_mm, "16UC1")
        self.info = camera_info_msg(sim.camera, rospy.Header(frame_id=OPTICAL))
        self.detections = DetectionArray(detections=[
            Detection(label=d.label, score=d.score, x=d.box.cx, y=d.box.cy, width=d.box.width,
                      height=d.box.height, track_id=d.track_id) for d in frame.detections])
        self.mount = scenario.mount.optical_to_base

    def stamped(self, stamp):
        for m in (self.depth, self.info, self.detections):
            m.header = rospy.Header(stamp=stamp, frame_id=OPTICAL)
        return self.info, self.depth, self.detections


class Rig:
    def __init__(self, people=1):
        self.lock = threading.Lock()
        self.frames = FrameMessages(scene(people))
        self.info = rospy.Publisher("rgb/camera_info", CameraInfo, queue_size=5)
        self.depth = rospy.Publisher("depth_registered/image_rect", Image, queue_size=5)
        self.dets = rospy.Publisher("detections", DetectionArray, queue_size=5)
        self.tf_pub = tf2_ros.TransformBroadcaster()
        self.static_tf = tf2_ros.StaticTransformBroadcaster()
        self.static_tf.sendTransform(transform_msg(RigidTransform.identity(), "map",
                                                   "base_footprint", rospy.Time.now()))
        self.gestures, self.goals, self.logs, self.diagnostics = [], [], [], []
        self.states = []
        self.published = 0
        rospy.Subscriber("pointing", PointingGesture, self._keep(self.gestures, stamp=True),
                         queue_size=200)
        rospy.Subscriber("move_base/received", PoseStamped, self._keep(self.goals, stamp=True))
        rospy.Subscriber("/rosout", Log, self._keep(self.logs), queue_size=200)
        rospy.Subscriber("/diagnostics", DiagnosticArray,
                         self._keep(self.diagnostics, stamp=True))
        rospy.Subscriber("behaviour_node/state", String,
                         self._keep(self.states, stamp=True, field="data"))
        self.streaming = threading.Event()
        self.tf_on = threading.Event()
        self.tf_on.set()
        self.rate = 30.0
        self.server = None
        self.stopped = False
        for target in (self._stream, self._tf):
            threading.Thread(target=self._until_shutdown, args=(target,), daemon=True).start()

    def _keep(self, store, stamp=False, field=None):
        def keep(msg):
            value = getattr(msg, field) if field else msg
            with self.lock:
                store.append((rospy.get_rostime(), value) if stamp else value)
        return keep

    # --- sources ------------------------------------------------------------------
    def _until_shutdown(self, loop):
        try:
            loop()
        except rospy.ROSException:   # publishing while rospy shuts down
            pass

    def _stream(self):
        while not rospy.is_shutdown() and not self.stopped:
            start = time.monotonic()
            if self.streaming.is_set():
                info, depth, dets = self.frames.stamped(rospy.get_rostime())
                self.info.publish(info)
                self.depth.publish(depth)
                self.dets.publish(dets)
                self.published += 1
            time.sleep(max(0.0, 1.0 / self.rate - (time.monotonic() - start)))

    def _tf(self):
        while not rospy.is_shutdown() and not self.stopped:
            if self.tf_on.is_set():
                self.tf_pub.sendTransform(transform_msg(self.frames.mount, "base_footprint",
                                                        OPTICAL, rospy.get_rostime()))
            time.sleep(1.0 / 30.0)

    def wait_for_subscribers(self, timeout=30.0):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline and not rospy.is_shutdown():
            if all(p.get_num_connections() for p in (self.info, self.depth, self.dets)):
                return True
            time.sleep(0.1)
        return False

    def stream(self, seconds, rate=30.0):
        self.rate = rate
        self.streaming.set()
        time.sleep(seconds)
        self.streaming.clear()
        time.sleep(2.0 / rate)

    # --- move_base ----------------------------------------------------------------
    def start_server(self, mode="succeed", wait=True):
        """Starts the move_base stand-in; with `wait`, until behaviour_node says it
        is connected (True) or 15 s pass (False)."""
        self.kill_server()
        connected = self.count_logs("connected to move_base")
        self.server = subprocess.Popen([sys.executable, STUB, "__name:=move_base",
                                        "_mode:=%s" % mode])
        if not wait:
            return True
        return self.wait_until(lambda: self.count_logs("connected to move_base") > connected,
                               15.0)

    def kill_server(self):
        if self.server is not None and self.server.poll() is None:
            self.server.send_signal(signal.SIGKILL)
            self.server.wait()
        self.server = None

    # --- what was said ------------------------------------------------------------
    def count_logs(self, text, node="behaviour_node"):
        with self.lock:
            return sum(1 for m in self.logs if m.name.endswith(node) and text in m.msg)

    def state(self):
        with self.lock:
            return self.states[-1][1] if self.states else None

    def goals_since(self, t):
        with self.lock:
            return [g for arrived, g in self.goals if arrived >= t]

    def gestures_since(self, t):
        with self.lock:
            return [(arrived, g) for arrived, g in self.gestures if arrived >= t]

    def frames_dropped(self, node="pointing_node"):
        """The node's total of dropped frames on /diagnostics (latest report)."""
        with self.lock:
            for _, array in reversed(self.diagnostics):
                for status in array.status:
                    if status.name.endswith("%s: frames" % node):
                        return int({v.key: v.value for v in status.values}["frames dropped"])
        return None

    def reported_since(self, node, t):
        """Whether `node` published on /diagnostics at or after ROS time `t`."""
        with self.lock:
            return any(arrived >= t and any(s.name.startswith(node + ":") for s in a.status)
                       for arrived, a in self.diagnostics)

    def wait_until(self, condition, timeout):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline and not rospy.is_shutdown():
            if condition():
                return True
            time.sleep(0.02)
        return False

    def close(self):
        self.stopped = True
        self.kill_server()


def finite(gesture):
    values = [gesture.target.point.x, gesture.target.point.y, gesture.target.point.z,
              gesture.direction.x, gesture.direction.y, gesture.direction.z,
              gesture.face.x, gesture.face.y, gesture.face.z,
              gesture.hand.x, gesture.hand.y, gesture.hand.z]
    return bool(np.all(np.isfinite(values)))


def node_pid(name, timeout=30.0):
    """The process id of node `name`, waiting for it to register."""
    deadline = time.monotonic() + timeout
    while True:
        try:
            uri = rosgraph.Master(rospy.get_name()).lookupNode(name)
            return ServerProxy(uri).getPid(rospy.get_name())[2]
        except rosgraph.MasterError:
            if time.monotonic() > deadline:
                raise
            time.sleep(0.2)


def rss_mb(pid):
    with open("/proc/%d/status" % pid) as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return float(line.split()[1]) / 1024.0
    raise ValueError("no VmRSS for process %d" % pid)
