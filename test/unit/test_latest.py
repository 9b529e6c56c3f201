"""The one-slot mailbox of the detector node: newest item wins, overwrites counted."""
import threading
import time

from pointing_gesture.latest import LatestOnly


def test_newest_item_wins_and_overwrites_are_counted():
    box = LatestOnly()
    assert box.put(1) is False
    assert box.put(2) is True
    assert box.put(3) is True
    assert box.take(0.0) == 3
    assert box.overwritten == 2
    assert box.take(0.0) is None


def test_take_waits_for_a_put_from_another_thread():
    box = LatestOnly()
    threading.Timer(0.05, box.put, args=("frame",)).start()
    start = time.monotonic()
    assert box.take(2.0) == "frame"
    assert time.monotonic() - start < 1.5


def test_close_wakes_a_waiting_worker():
    box = LatestOnly()
    got = []
    worker = threading.Thread(target=lambda: got.append(box.take(10.0)))
    worker.start()
    time.sleep(0.05)
    box.close()
    worker.join(2.0)
    assert not worker.is_alive() and got == [None] and box.closed
