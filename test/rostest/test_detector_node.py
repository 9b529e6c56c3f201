#!/usr/bin/env python3
"""rostest: detector_node publishes tracked detections, with the image's header, for
images on its input topic; bad images get a log line and do not stop it."""
import os
import unittest

import cv2
import numpy as np
import rospy
import rostest
from cv_bridge import CvBridge
from sensor_msgs.msg import Image

from detector_topics import DetectorTopics
from pointing_gesture.msg import BodyLandmarks, BodyLandmarksArray, Detection


class DetectorNodeTest(DetectorTopics, unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_detector_node")
        cls.bridge = CvBridge()
        path = rospy.get_param("~image")
        cls.real = os.path.isfile(path)
        if cls.real:  # a real D435 frame with a face in it
            cls.image = cv2.imread(path)
        else:  # ../shared is absent: any picture will do for the plumbing
            cls.image = np.full((480, 640, 3), 128, np.uint8)
        cls.connect("rgb/image_rect_color", Image,
                    debug=("detector_node/debug_image", Image),
                    bodies=("body_landmarks", BodyLandmarksArray))

    def send(self, image, encoding="bgr8", count=8, age=0.0):
        return self.send_frames(lambda: self.bridge.cv2_to_imgmsg(image, encoding), count, age)

    def test_1_detections_with_the_image_header(self):
        face = self.assert_answered(*self.send(self.image), self.real)
        if self.real:
            self.assertGreater(face.track_id, 0)

    def test_1b_body_landmarks_at_the_body_rate(self):
        """The body stage: landmarks with the header of an image they were read from,
        at most one set per image; on the real frame, the man's shoulders below his
        face and his pointing (left) hand out at image right."""
        with self.lock:
            del self.bodies[:]
        stamps, _ = self.send(self.image, count=8)
        with self.lock:
            bodies = list(self.bodies)
        self.assertGreater(len(bodies), 0)
        self.assertLessEqual(len(bodies), len(stamps))
        for b in bodies:
            self.assertIn(b.header.stamp, stamps)
            self.assertEqual(b.header.frame_id, "camera_color_optical_frame")
        if self.real:
            people = bodies[-1].bodies
            self.assertEqual(len(people), 1)
            p = people[0]
            self.assertEqual(len(p.x), BodyLandmarks.COUNT)
            for side in (BodyLandmarks.LEFT_SHOULDER, BodyLandmarks.RIGHT_SHOULDER):
                self.assertTrue(200 < p.x[side] < 360 and 40 < p.y[side] < 110, (p.x, p.y))
            wrists = [p.x[BodyLandmarks.LEFT_WRIST], p.x[BodyLandmarks.RIGHT_WRIST]]
            self.assertGreater(max(wrists), 380)   # 00036: the hand out at (405, 125)

    def test_2_bad_images_are_logged_and_survived(self):
        _, arrays = self.send(np.zeros((480, 640), np.uint16), "16UC1", count=3)
        self.assertEqual(arrays, [])
        _, arrays = self.send(np.zeros((4, 4, 3), np.uint8), count=2)
        self.assertEqual(arrays, [])
        text = self.log_text()
        self.assertIn("not supported", text)
        self.assertIn("tiny", text)
        _, arrays = self.send(self.image, count=4)
        self.assertGreater(len(arrays), 0)

    def test_2b_other_colour_encodings_are_read(self):
        """8UC3 (what cv2_to_imgmsg(frame) publishes with no encoding) as OpenCV's BGR
        with a warning, and rgb8 as a RealSense driver publishes it: the same face."""
        for image, encoding in ((self.image, "8UC3"), (self.image[:, :, ::-1].copy(), "rgb8")):
            _, arrays = self.send(image, encoding, count=6)
            self.assertGreater(len(arrays), 0, encoding)
            if self.real:
                faces = [d for d in arrays[-1].detections if d.label == Detection.FACE]
                self.assertEqual(len(faces), 1, encoding)
                self.assertTrue(250 < faces[0].x < 340, (encoding, faces[0]))
        text = self.log_text()
        self.assertIn("encoding 8UC3 names no channel order: read as bgr8", text)

    def test_3_debug_image_while_someone_listens(self):
        self.send(self.image, count=4)
        with self.lock:
            self.assertGreater(len(self.debug), 0)
            self.assertEqual((self.debug[-1].width, self.debug[-1].height), (640, 480))

    def test_4_stale_images_are_dropped_not_processed(self):
        """Older than max_age (0.25 s) when their turn comes: dropped, then fresh ones
        are answered again."""
        _, arrays = self.send(self.image, count=4, age=1.0)
        self.assertEqual(arrays, [])
        _, arrays = self.send(self.image, count=4)
        self.assertGreater(len(arrays), 0)


if __name__ == "__main__":
    rostest.rosrun("pointing_gesture", "test_detector_node", DetectorNodeTest)

