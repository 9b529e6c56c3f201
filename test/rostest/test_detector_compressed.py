#!/usr/bin/env python3
"""rostest: with image_transport compressed, detector_node reads JPEG frames from the
remapped image topic + /compressed, answers them with their header, and logs and
survives data it cannot decode."""
import os
import unittest

import cv2
import numpy as np
import rospy
import rostest
from sensor_msgs.msg import CompressedImage

from detector_topics import DetectorTopics


class DetectorCompressedTest(DetectorTopics, unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_detector_compressed")
        path = rospy.get_param("~image")
        cls.real = os.path.isfile(path)
        image = cv2.imread(path) if cls.real else np.full((480, 640, 3), 128, np.uint8)
        cls.jpeg = cv2.imencode(".jpg", image)[1].tobytes()
        cls.connect("camera/color/image_raw/compressed", CompressedImage)

    def send(self, data, count):
        return self.send_frames(
            lambda: CompressedImage(format="rgb8; jpeg compressed bgr8", data=data), count)

    def test_1_jpeg_frames_are_answered_with_their_header(self):
        self.assert_answered(*self.send(self.jpeg, 8), self.real)

    def test_2_undecodable_data_is_logged_and_survived(self):
        _, arrays = self.send(b"\xff\xd8 not a jpeg", 3)
        self.assertEqual(arrays, [])
        self.assertIn("could not be decoded", self.log_text())
        _, arrays = self.send(self.jpeg, 4)
        self.assertGreater(len(arrays), 0)


if __name__ == "__main__":
    rostest.rosrun("pointing_gesture", "test_detector_compressed", DetectorCompressedTest)
