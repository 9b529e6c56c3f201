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


def test_the_worker_serves_the_newest_item_and_reports_the_replaced():
    from pointing_gesture.latest import LatestWorker

    handled, replaced, gate = [], [], threading.Event()

    def handle(item):
        gate.wait(2.0)          # busy with the first item while more arrive
        handled.append(item)

    worker = LatestWorker(handle, lambda: replaced.append(1), "test")
    worker.offer(1)
    time.sleep(0.05)            # the worker took 1 and is busy
    for item in (2, 3, 4):
        worker.offer(item)
    gate.set()
    deadline = time.monotonic() + 2.0
    while len(handled) < 2 and time.monotonic() < deadline:
        time.sleep(0.01)
    worker.close()
    assert handled == [1, 4] and len(replaced) == 2
