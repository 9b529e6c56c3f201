#!/usr/bin/env python3
"""rostest, end to end on real frames: every pointing frame held 2.5 s gives exactly
one move_base goal on the side pointed to; every rest, hands-at-chest and
both-arms-out frame held 2.5 s gives none. Skips only where ../shared is absent."""
import json
import os
import threading
import unittest

import rospy
import rostest
from geometry_msgs.msg import PoseStamped
from std_msgs.msg import String

from pointing_gesture.msg import PointingGesture

# image_left: the ray goes toward -x of the optical frame, i.e. +y (left) of a level
# camera's base_footprint.
SIDE_SIGN = {"image_left": 1.0, "image_right": -1.0}


class RealFramesEndToEnd(unittest.TestCase):
    def setUp(self):
        if not os.path.isdir(rospy.get_param("~folder")):
            self.skipTest("../shared/testdata is absent")
        self.lock = threading.Lock()
        self.segments, self.goals, self.gestures = [], [], []
        self.subs = [
            rospy.Subscriber("camera/frame_player/playing", String, self.on_playing),
            rospy.Subscriber("move_base/received", PoseStamped, self.keep(self.goals)),
            rospy.Subscriber("pointing", PointingGesture, self.keep(self.gestures)),
        ]

    def keep(self, store):
        def append(msg):
            with self.lock:
                store.append(msg)
        return append

    def on_playing(self, msg):
        with self.lock:
            self.segments.append(json.loads(msg.data))

    def test_one_goal_per_pointing_frame_and_none_otherwise(self):
        deadline = rospy.Time.now() + rospy.Duration(120.0)
        while rospy.Time.now() < deadline:
            with self.lock:
                if self.segments and self.segments[-1]["state"] == "done":
                    break
            rospy.sleep(0.2)
        rospy.sleep(1.0)
        with self.lock:
            segments, goals, gestures = list(self.segments), list(self.goals), list(self.gestures)
        self.assertEqual(segments[-1]["state"], "done", "the player never finished")
        report = []
        for seg, end in zip(segments[:-1], segments[1:]):
            inside = [g for g in goals if seg["since"] <= g.header.stamp.to_sec() < end["since"]]
            seen = [g for g in gestures if seg["since"] <= g.header.stamp.to_sec() < end["since"]]
            pointing = sum(g.is_pointing and g.target_valid for g in seen)
            sides = ["%+.2f" % g.pose.position.y for g in inside]
            report.append("%s %s: %d goal(s) %s, %d gestures, %d pointing with a valid target"
                          % (seg["frame"], seg["state"], len(inside), sides, len(seen), pointing))
            seg["goals"] = inside
        text = "\n".join(report)
        rospy.loginfo("real frames end to end:\n%s", text)
        for seg in segments[:-1]:
            if seg["state"] == "pointing":
                self.assertEqual(len(seg["goals"]), 1, text)
                y = seg["goals"][0].pose.position.y
                self.assertGreater(y * SIDE_SIGN[seg["side"]], 0.0, text)
            else:
                self.assertEqual(seg["goals"], [], text)


if __name__ == "__main__":
    rospy.init_node("test_real_frames_e2e")
    rostest.rosrun("pointing_gesture", "test_real_frames_e2e", RealFramesEndToEnd)
