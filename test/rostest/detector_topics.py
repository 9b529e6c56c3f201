"""What detector_node's rostests share: a publisher of frames on its input topic, the
/detections and /rosout it answers with (plus any other topics a test names), and
frames sent a few at a time with the answers to them."""
import threading

import rospy
from rosgraph_msgs.msg import Log

from pointing_gesture.msg import Detection, DetectionArray

OPTICAL = "camera_color_optical_frame"


class DetectorTopics:
    @classmethod
    def connect(cls, topic, msg_type, **others):
        """Publish `msg_type` on `topic`; keep /detections in cls.arrays, /rosout in
        cls.logs and each of `others` (attribute name: (topic, type)) in a list of that
        name; wait for the detector to subscribe."""
        cls.lock = threading.Lock()
        cls.arrays, cls.logs = [], []
        cls.pub = rospy.Publisher(topic, msg_type, queue_size=1)
        rospy.Subscriber("detections", DetectionArray, cls.keep(cls.arrays))
        rospy.Subscriber("/rosout", Log, cls.keep(cls.logs))
        for name, (other, other_type) in others.items():
            setattr(cls, name, [])
            rospy.Subscriber(other, other_type, cls.keep(getattr(cls, name)))
        deadline = rospy.Time.now() + rospy.Duration(30)
        while cls.pub.get_num_connections() == 0 and rospy.Time.now() < deadline:
            rospy.sleep(0.1)
        rospy.sleep(0.5)

    @classmethod
    def keep(cls, store):
        def append(msg):
            with cls.lock:
                store.append(msg)
        return append

    def send_frames(self, make_msg, count, age=0.0):
        """`count` messages of make_msg(), 4 a second, stamped `age` s ago in the
        optical frame; the stamps and the detections that came back."""
        with self.lock:
            del self.arrays[:]
        stamps = []
        for _ in range(count):
            msg = make_msg()
            msg.header.stamp = rospy.Time.now() - rospy.Duration(age)
            msg.header.frame_id = OPTICAL
            stamps.append(msg.header.stamp)
            self.pub.publish(msg)
            rospy.sleep(0.25)
        rospy.sleep(1.0)
        with self.lock:
            return stamps, list(self.arrays)

    def assert_answered(self, stamps, arrays, real):
        """Detections came back, each with the header of a frame sent; on the real
        frame (`real`), the last of them has the man's one face, high in the middle.
        Returns that face (None for a synthetic frame)."""
        self.assertGreater(len(arrays), 0)
        for a in arrays:
            self.assertIn(a.header.stamp, stamps)
            self.assertEqual(a.header.frame_id, OPTICAL)
        if not real:
            return None
        faces = [d for d in arrays[-1].detections if d.label == Detection.FACE]
        self.assertEqual(len(faces), 1)
        self.assertTrue(250 < faces[0].x < 340 and faces[0].y < 60, faces[0])
        return faces[0]

    def log_text(self):
        with self.lock:
            return "\n".join(m.msg for m in self.logs)
