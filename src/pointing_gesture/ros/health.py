"""Frame counts on /diagnostics (diagnostic_updater), so rqt_robot_monitor shows
whether a node is getting frames and how many it drops, and why."""
from __future__ import annotations

import threading
from typing import List, Optional

import diagnostic_updater
import rospy
from diagnostic_msgs.msg import DiagnosticStatus


class FrameHealth:
    def __init__(self, name: str, hardware_id: str = "rgbd_camera", period: float = 1.0,
                 beside: Optional["FrameHealth"] = None):
        """`beside`: a stage of the same node, reported by that one's updater."""
        self.lock = threading.Lock()
        self.processed = self.dropped = 0
        self.total_processed = self.total_dropped = 0
        self.last_problem = ""
        self.durations: List[float] = []   # seconds per processed frame, this period
        self.period = period
        if beside is not None:
            self.updater = beside.updater
            self.updater.add("%s: frames" % name, self.report)
            return
        self.updater = diagnostic_updater.Updater()
        self.updater.setHardwareID(hardware_id)
        self.updater.add("%s: frames" % name, self.report)
        # force_update: our timer paces it, and Updater.update() stalls when ROS time
        # goes back; reset: the timer itself survives that.
        self.timer = rospy.Timer(rospy.Duration(period), lambda _e: self.updater.force_update(),
                                 reset=True)
        rospy.on_shutdown(self.timer.shutdown)

    def processed_frame(self, seconds: Optional[float] = None) -> None:
        with self.lock:
            self.processed += 1
            if seconds is not None:
                self.durations.append(seconds)

    def replaced_frame(self) -> None:
        self.dropped_frame("a newer frame came before this one was processed "
                           "(the CPU is busy)")

    def dropped_frame(self, why: str) -> None:
        with self.lock:
            self.dropped += 1
            self.last_problem = why

    def report(self, stat):
        with self.lock:
            processed, dropped = self.processed, self.dropped
            self.total_processed += processed
            self.total_dropped += dropped
            self.processed = self.dropped = 0
            problem = self.last_problem
            durations, self.durations = sorted(self.durations), []
        if processed == 0 and dropped == 0:
            stat.summary(DiagnosticStatus.WARN, "no frames")
        elif dropped:
            stat.summary(DiagnosticStatus.WARN if processed else DiagnosticStatus.ERROR,
                         "%d of %d frames dropped: %s" % (dropped, processed + dropped, problem))
        else:
            stat.summary(DiagnosticStatus.OK, "%.1f frames/s" % (processed / self.period))
        stat.add("frames processed per second", "%.1f" % (processed / self.period))
        stat.add("frames dropped per second", "%.1f" % (dropped / self.period))
        stat.add("frames processed", str(self.total_processed))
        stat.add("frames dropped", str(self.total_dropped))
        stat.add("last problem", problem or "none")
        if durations:  # nearest-rank percentiles of this period's frame times
            stat.add("processing ms median", "%.1f" % (1000 * durations[len(durations) // 2]))
            stat.add("processing ms p95", "%.1f" % (
                1000 * durations[min(len(durations) - 1, int(0.95 * len(durations)))]))
        return stat
