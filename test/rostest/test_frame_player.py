#!/usr/bin/env python3
"""rostest: frame_player_node's ~wait_for holds the frames back until that many nodes
subscribe to any of its camera topics, one node counting once however many topics it
takes, and then plays from the first frame."""
import json
import os
import subprocess
import sys
import threading
import time
import unittest

import rospy
import rostest
from sensor_msgs.msg import CameraInfo, Image
from std_msgs.msg import String

# A second node, in a process of its own, subscribing to the depth image only.
SECOND_NODE = """
import rospy
from sensor_msgs.msg import Image
rospy.init_node("second_subscriber")
rospy.Subscriber("/camera/depth_registered/image_rect", Image, lambda msg: None)
rospy.spin()
"""


class WaitForTest(unittest.TestCase):
    def test_frames_wait_for_two_nodes(self):
        rospy.init_node("test_frame_player")
        if not os.path.isdir(rospy.get_param("~folder")):
            self.skipTest("../shared/testdata is absent")
        infos, announced = [], []
        first = threading.Event()

        def on_info(msg):
            infos.append(msg)
            first.set()

        # One node on two of the topics: one node, not two.
        info = rospy.Subscriber("/camera/rgb/camera_info", CameraInfo, on_info)
        rospy.Subscriber("/camera/rgb/image_rect_color", Image, lambda msg: None)
        rospy.Subscriber("/camera/frame_player/playing", String,
                         lambda msg: announced.append(json.loads(msg.data)))
        deadline = time.monotonic() + 30.0     # the player up and connected to us
        while info.get_num_connections() == 0 and time.monotonic() < deadline:
            time.sleep(0.1)
        self.assertGreater(info.get_num_connections(), 0, "no frame player came up")
        self.assertFalse(first.wait(4.0), "frames played to one node of the two awaited")
        self.assertEqual(announced, [])
        second = subprocess.Popen([sys.executable, "-c", SECOND_NODE])
        try:
            self.assertTrue(first.wait(20.0), "no frames once a second node subscribed")
            time.sleep(0.5)
            self.assertEqual([a["frame"] for a in announced], ["00000"])
            self.assertGreater(len(infos), 1)
        finally:
            second.terminate()
            second.wait(10.0)


if __name__ == "__main__":
    rostest.rosrun("pointing_gesture", "test_frame_player", WaitForTest)
