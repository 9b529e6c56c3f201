#!/usr/bin/env python3
"""rostest: faults injected into pointing_node and behaviour_node at their defaults
(camera dropout, tf loss, move_base absent then appearing, move_base dying mid-goal,
a garbage burst, three people at 60 Hz). Each test stands alone: it sets up what it
needs (the server, a rest past the cooldown) itself."""
import os
import random
import time
import unittest

import numpy as np
import rosnode
import rospy
import rostest
from sensor_msgs.msg import CameraInfo, Image

from rig import OPTICAL, FrameMessages, Rig, finite, node_pid, rss_mb, scene

MAX_AGE = 0.25     # pointing_node's default
COOLDOWN = 3.0     # behaviour_node's default


class FaultTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_faults")
        cls.rig = Rig()
        assert cls.rig.wait_for_subscribers(), "pointing_node never subscribed"
        time.sleep(1.0)

    @classmethod
    def tearDownClass(cls):
        cls.rig.close()

    def settle(self, mode="succeed"):
        """A live move_base in `mode`, OBSERVING, and the cooldown of any earlier
        goal over."""
        rig = self.rig
        if rig.server is None:
            self.assertTrue(rig.start_server(mode), "behaviour_node never connected")
        else:
            rospy.set_param("move_base/mode", mode)
        self.assertTrue(rig.wait_until(lambda: rig.state() in (None, "OBSERVING"), 10.0))
        time.sleep(COOLDOWN + 0.3)

    def test_camera_dropout_then_back(self):
        rig = self.rig
        self.settle()
        rig.stream(0.7)                 # 21 targets: a window nearly full
        time.sleep(3.0)                 # nothing on any input
        back = rospy.get_rostime()
        rig.stream(2.5)
        gestures = rig.gestures_since(back)
        self.assertTrue(gestures, "no gesture after the stream came back")
        self.assertLess((gestures[0][0] - back).to_sec(), 1.0)
        goals = rig.goals_since(back)
        self.assertEqual(len(goals), 1)
        # The goal's window holds only targets from after the dropout: at least
        # window_size (30) of them had been published by the goal's stamp.
        newest = goals[0].header.stamp
        after = [g for _, g in gestures if back <= g.header.stamp <= newest]
        self.assertGreaterEqual(len(after), 30)

    def test_tf_stopped_for_3_s(self):
        rig = self.rig
        self.settle()
        start = rospy.get_rostime()
        dropped_before = rig.frames_dropped() or 0
        rig.streaming.set()
        time.sleep(1.0)
        rig.tf_on.clear()
        time.sleep(3.0)
        rig.tf_on.set()
        back = rospy.get_rostime()
        time.sleep(2.0)
        rig.streaming.clear()
        time.sleep(1.5)             # one more /diagnostics report
        gestures = rig.gestures_since(start)
        self.assertTrue(gestures)
        late = [(arrived - g.header.stamp).to_sec() for arrived, g in gestures
                if (arrived - g.header.stamp).to_sec() > MAX_AGE + 0.03]
        self.assertEqual(late, [], "gestures published after max_age")
        self.assertTrue(all(finite(g) for _, g in gestures))
        valid = [arrived for arrived, g in gestures
                 if arrived >= back and g.target_valid and g.header.stamp >= back]
        self.assertTrue(valid, "no valid target after tf came back")
        self.assertLess((valid[0] - back).to_sec(), 1.0)
        self.assertGreater((rig.frames_dropped() or 0) - dropped_before, 30)
        self.assertGreater(rig.count_logs("no transform", "pointing_node"), 0)

    def test_move_base_absent_then_appearing(self):
        rig = self.rig
        rig.kill_server()
        time.sleep(2.5)             # past server_lost_after, if one had been there
        self.assertTrue(rig.wait_until(lambda: rig.state() in (None, "OBSERVING"), 10.0))
        time.sleep(COOLDOWN + 0.3)
        refused = rig.count_logs("no goal sent")
        start = rospy.get_rostime()
        rig.stream(1.5)             # steady, but nobody to send it to
        self.assertGreater(rig.count_logs("no goal sent"), refused)
        # The gesture callback did not block: every gesture of the stream was
        # answered promptly enough to fill windows (30 Hz, no queue).
        time.sleep(0.5)             # the gesture has ended; the server comes
        self.assertTrue(rig.start_server("succeed"), "behaviour_node never connected")
        time.sleep(1.0)
        self.assertEqual(rig.goals_since(start), [], "a goal from a gesture that had ended")
        came = rospy.get_rostime()
        rig.stream(1.5)
        time.sleep(0.5)
        goals = rig.goals_since(came)
        self.assertEqual(len(goals), 1)
        self.assertGreaterEqual(goals[0].header.stamp, came)

    def test_move_base_dies_mid_goal(self):
        rig = self.rig
        if rig.server is not None:
            rig.kill_server()       # a fresh server in hang mode
        self.settle("hang")
        start = rospy.get_rostime()
        rig.stream(1.5)
        self.assertEqual(len(rig.goals_since(start)), 1)
        self.assertTrue(rig.wait_until(lambda: rig.state() == "NAVIGATING", 2.0))
        lost = rig.count_logs("stopped answering")
        killed = time.monotonic()
        rig.kill_server()
        self.assertTrue(rig.wait_until(lambda: rig.state() == "OBSERVING", 5.0),
                        "still %s 5 s after move_base died" % rig.state())
        self.assertLess(time.monotonic() - killed, 5.0)
        self.assertTrue(rig.wait_until(lambda: rig.count_logs("stopped answering") > lost, 1.0))
        # A new server serves the next gesture.
        self.assertTrue(rig.start_server("succeed"))
        time.sleep(COOLDOWN)
        again = rospy.get_rostime()
        rig.stream(1.5)
        time.sleep(0.5)
        self.assertEqual(len(rig.goals_since(again)), 1)

    def test_garbage_burst_then_valid_stream(self):
        rig = self.rig
        rng = random.Random(7)
        now = rospy.get_rostime()
        encodings = ["bgr8", "16UC1", "32FC1", "rgb8", "mono16", "bogus", ""]

        def garbage_depth():
            m = Image()
            m.width, m.height = rng.choice([(640, 480), (0, 0), (3, 7), (65535, 2)])
            m.encoding = rng.choice(encodings)
            m.step = rng.choice([0, m.width, m.width * 3, 12345])
            m.data = os.urandom(rng.choice([0, 10, 5000, 921600]))
            return m

        def garbage_info():
            m = CameraInfo()
            m.width, m.height = rng.choice([(640, 480), (0, 0), (3, 7), (65535, 2)])
            m.K = [rng.choice([0.0, 600.0, float("nan"), -1.0, 1e30]) for _ in range(9)]
            m.P = [rng.choice([0.0, 600.0, float("inf")]) for _ in range(12)]
            return m

        for i in range(200):
            for pub, m in ((rig.depth, garbage_depth()), (rig.info, garbage_info())):
                # Stamps: now, zero, the far past and the future.
                offset = rng.choice([0.0, 0.0, -1e3, 5.0, 3e4])
                m.header.stamp = rospy.Time(0) if offset == -1e3 and i % 2 else \
                    rospy.Time.from_sec(max(0.0, now.to_sec() + offset))
                m.header.frame_id = rng.choice([OPTICAL, "", "nowhere"])
                pub.publish(m)
            rig.dets.publish(rig.frames.stamped(now)[2])
            time.sleep(0.002)
        start = rospy.get_rostime()
        rig.stream(1.5)
        gestures = rig.gestures_since(start)
        self.assertTrue(gestures, "nothing after the garbage")
        self.assertLess((gestures[0][0] - start).to_sec(), 1.0)
        self.assertTrue(all(finite(g) for _, g in gestures))

    def test_three_people_at_60_hz_for_10_s(self):
        rig = self.rig
        rig.frames = FrameMessages(scene(people=3))
        try:
            time.sleep(1.0)
            pid = node_pid("/pointing_node")
            rss_before = rss_mb(pid)
            dropped_before = rig.frames_dropped()
            start = rospy.get_rostime()
            published = rig.published
            rig.stream(10.0, rate=60.0)
            sent = rig.published - published
            time.sleep(1.5)
            rss_after = rss_mb(pid)
            gestures = rig.gestures_since(start)
        finally:
            rig.frames = FrameMessages(scene(people=1))
        self.assertTrue(rosnode.rosnode_ping("/pointing_node", max_count=1))
        by_frame = {}
        for arrived, g in gestures:
            by_frame.setdefault(g.header.stamp, []).append((arrived, g))
        self.assertGreater(sent, 500)
        self.assertGreater(len(by_frame), 0.5 * sent, "%d of %d frames answered"
                           % (len(by_frame), sent))
        counts = {len(v) for v in by_frame.values()}
        self.assertEqual(counts, {3}, "gestures per processed frame")
        self.assertEqual({len({g.face_track_id for _, g in v}) for v in by_frame.values()}, {3})
        latency = sorted((a - g.header.stamp).to_sec() for a, g in gestures)
        p95 = latency[int(0.95 * len(latency))]
        self.assertLess(p95, 0.150)
        first = [(a - g.header.stamp).to_sec() for a, g in gestures
                 if (g.header.stamp - start).to_sec() < 1.0]
        last = [(a - g.header.stamp).to_sec() for a, g in gestures
                if (g.header.stamp - start).to_sec() > 9.0]
        self.assertTrue(first and last)
        self.assertLess(np.median(last), max(2 * np.median(first), np.median(first) + 0.05),
                        "latency grew")
        self.assertLess(rss_after - rss_before, 50.0)
        # Every frame sent is answered or counted as dropped.
        dropped = (rig.frames_dropped() or 0) - (dropped_before or 0)
        print("load: %d frames sent, %d answered, %d counted dropped, latency p95 %.1f ms, "
              "RSS +%.1f MB" % (sent, len(by_frame), dropped, 1000 * p95, rss_after - rss_before))
        self.assertGreaterEqual(len(by_frame) + dropped, 0.98 * sent)


if __name__ == "__main__":
    rostest.rosrun("pointing_gesture", "test_faults", FaultTest)
