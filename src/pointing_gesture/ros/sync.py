"""The pointing node's time synchroniser: each detections message with the images it
was made from.

message_filters' ApproximateTimeSynchronizer sends the first set of messages within
`slop` of each other. With 30 Hz frames (33 ms apart) and a 50 ms slop, when a frame's
detections come after the next frame's images (the detector took longer than a frame
period), it paired frame N's boxes with frame N+1's depth and stamp: 16.5 % of the synced
frames on two cores with everything running (bench/bench_system.py). Here the
detections lead: the detector stamps them with their image's stamp, so for each
detections message every other input gives its message nearest in time, within
`slop`, once that choice is final (its stamp is the same, or a later message on that
input has come, so none nearer can). Whatever is older than a sent set is dropped.
"""
from __future__ import annotations

from typing import List, Optional

import message_filters

EXACT = 1e-4   # seconds: stamps this close are the same frame's


class FrameSynchronizer(message_filters.TimeSynchronizer):
    """Inputs `fs` (message_filters filters); `anchor`: the index of the input whose
    stamps the others are matched to. Keeps `queue_size` messages an input; `queues`
    and `lock` are TimeSynchronizer's, so a holder may clear them."""

    def __init__(self, fs, queue_size: int, slop: float, anchor: int):
        super().__init__(fs, queue_size)
        self.slop = float(slop)
        self.anchor = anchor

    def add(self, msg, my_queue, my_queue_index=None):
        with self.lock:
            my_queue[msg.header.stamp] = msg
            while len(my_queue) > self.queue_size:
                del my_queue[min(my_queue)]
            matched = self.match()
        if matched is not None:
            self.signalMessage(*matched)

    def match(self) -> Optional[List]:
        """The oldest complete set, taken out of the queues with everything older."""
        for t in sorted(self.queues[self.anchor]):
            chosen = [self.choice(queue, t) if i != self.anchor else t
                      for i, queue in enumerate(self.queues)]
            if any(c is None for c in chosen):
                continue
            out = [queue[c] for queue, c in zip(self.queues, chosen)]
            for queue, c in zip(self.queues, chosen):
                for stamp in [s for s in queue if s <= c]:
                    del queue[stamp]
            return out
        return None

    def choice(self, queue, t):
        """The stamp in `queue` nearest `t` within the slop, once no nearer one can
        come; None while there is none yet."""
        if not queue:
            return None
        seconds = t.to_sec()
        nearest = min(queue, key=lambda s: abs(s.to_sec() - seconds))
        gap = abs(nearest.to_sec() - seconds)
        if gap > self.slop:
            return None
        if gap <= EXACT or max(queue) >= t:
            return nearest
        return None   # a message nearer `t` may still come on this input
