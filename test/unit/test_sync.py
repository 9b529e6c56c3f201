"""The pointing node's synchroniser pairs each detections message with its own
frame's images, whatever order they come in."""
from types import SimpleNamespace

import pytest

rospy = pytest.importorskip("rospy")
message_filters = pytest.importorskip("message_filters")

from pointing_gesture.ros.sync import FrameSynchronizer  # noqa: E402

RGB, INFO, DEPTH, DETECTIONS = range(4)
PERIOD = 1.0 / 30.0


def message(topic, seconds):
    return SimpleNamespace(topic=topic, header=SimpleNamespace(stamp=rospy.Time.from_sec(seconds)))


class Inputs:
    def __init__(self, slop=0.05, queue_size=10):
        self.filters = [message_filters.SimpleFilter() for _ in range(4)]
        self.sync = FrameSynchronizer(self.filters, queue_size, slop, anchor=DETECTIONS)
        self.sent = []
        self.sync.registerCallback(lambda *msgs: self.sent.append(
            [round(m.header.stamp.to_sec(), 4) for m in msgs]))

    def publish(self, topic, seconds):
        self.filters[topic].signalMessage(message(topic, seconds))

    def frame(self, n, depth_offset=0.0):
        for topic in (RGB, INFO):
            self.publish(topic, 10 + n * PERIOD)
        self.publish(DEPTH, 10 + n * PERIOD + depth_offset)


def test_late_detections_go_with_their_own_frame_not_the_next():
    """The case ApproximateTimeSynchronizer got wrong: frame N+1's images came before
    frame N's detections."""
    inputs = Inputs()
    inputs.frame(0)
    inputs.frame(1)
    inputs.publish(DETECTIONS, 10.0)
    t0 = 10.0
    assert inputs.sent == [[t0, t0, t0, t0]]
    inputs.publish(DETECTIONS, 10 + PERIOD)
    t1 = round(10 + PERIOD, 4)
    assert inputs.sent[1] == [t1, t1, t1, t1]


def test_detections_before_the_images_wait_for_them():
    inputs = Inputs()
    inputs.publish(DETECTIONS, 10.0)
    inputs.publish(RGB, 10.0)
    inputs.publish(INFO, 10.0)
    assert inputs.sent == []
    inputs.publish(DEPTH, 10.0)
    assert inputs.sent == [[10.0] * 4]


def test_depth_stamped_apart_goes_with_the_nearest_once_no_nearer_can_come():
    inputs = Inputs()
    inputs.frame(0, depth_offset=-0.012)    # this frame's depth, stamped 12 ms earlier
    inputs.publish(DETECTIONS, 10.0)
    assert inputs.sent == []                 # a depth nearer 10.0 might still come
    inputs.frame(1, depth_offset=-0.012)     # it did not: 9.988 is the nearest
    assert inputs.sent == [[10.0, 10.0, 9.988, 10.0]]


def test_nothing_within_the_slop_sends_nothing_and_older_sets_are_dropped():
    inputs = Inputs(slop=0.01)
    inputs.frame(0, depth_offset=0.02)
    inputs.publish(DETECTIONS, 10.0)
    inputs.frame(1)
    assert inputs.sent == []
    inputs.publish(DETECTIONS, 10 + PERIOD)
    t1 = round(10 + PERIOD, 4)
    assert inputs.sent == [[t1, t1, t1, t1]]
    # Frame 0's messages went with it: none is held any more.
    assert all(not q for q in inputs.sync.queues)


def test_queues_keep_at_most_queue_size_messages():
    inputs = Inputs(queue_size=3)
    for n in range(6):
        inputs.publish(RGB, 10 + n * PERIOD)
    assert len(inputs.sync.queues[RGB]) == 3
    assert min(inputs.sync.queues[RGB]).to_sec() == pytest.approx(10 + 3 * PERIOD)
