"""A private ROS master with one roslaunch on it, for the benches that run the nodes."""
from __future__ import annotations

import contextlib
import os
import signal
import subprocess
import time
from typing import Dict, Iterator, Optional, Sequence

import numpy as np


class LaunchFailed(RuntimeError):
    pass


@contextlib.contextmanager
def launched(launch_args: Sequence[str], log_name: str) -> Iterator[str]:
    """`roslaunch -p PORT *launch_args` on a free port (ROS_MASTER_URI set to it), its
    output in ROS's log folder as `log_name`; yields the log's path once the master is
    up (LaunchFailed if it is not within 30 s) and stops the launch afterwards."""
    from pointing_gesture.ros.sim.demo import free_port

    port = free_port()
    os.environ["ROS_MASTER_URI"] = "http://127.0.0.1:%d" % port
    # ROS's log folder, which a machine that never ran ROS does not have yet.
    log_dir = os.environ.get("ROS_LOG_DIR") or os.path.join(
        os.environ.get("ROS_HOME") or os.path.expanduser("~/.ros"), "log")
    os.makedirs(log_dir, exist_ok=True)
    log = open(os.path.join(log_dir, log_name), "w")
    launch = subprocess.Popen(["roslaunch", "-p", str(port)] + list(launch_args),
                              stdout=log, stderr=subprocess.STDOUT)
    try:
        import rosgraph

        deadline = time.monotonic() + 30
        while not rosgraph.is_master_online():
            if launch.poll() is not None or time.monotonic() > deadline:
                raise LaunchFailed("the ROS master did not start (is the workspace "
                                   "sourced? see %s)" % log.name)
            time.sleep(0.2)
        yield log.name
    finally:
        launch.send_signal(signal.SIGINT)
        try:
            launch.wait(20)
        except subprocess.TimeoutExpired:
            launch.kill()
        log.close()


def launch_file(include: str, detector_params: Sequence[str],
                include_args: Optional[Dict[str, str]] = None, prefix: str = "bench_") -> str:
    """A launch file that includes `include` (with `include_args`) and then sets each
    NAME=VALUE of `detector_params` on detector_node, over what `include` loaded from
    config/detector.yaml (an A/B run of one parameter); its path, in a temporary file."""
    import tempfile
    from xml.sax.saxutils import quoteattr

    lines = ['<launch>', '  <include file=%s>' % quoteattr(include)]
    for name, value in sorted((include_args or {}).items()):
        lines.append('    <arg name=%s value=%s/>' % (quoteattr(name), quoteattr(value)))
    lines.append('  </include>')
    for pair in detector_params:
        name, sep, value = pair.partition("=")
        if not sep or not name:
            raise SystemExit("--detector takes NAME=VALUE, got %r" % pair)
        lines.append('  <param name=%s value=%s/>' % (quoteattr("detector_node/" + name),
                                                      quoteattr(value)))
    handle, path = tempfile.mkstemp(suffix=".launch", prefix=prefix)
    with os.fdopen(handle, "w") as f:
        f.write("\n".join(lines + ["</launch>", ""]))
    return path


# The processes a launched chain runs, by a word of their command line.
CHAIN_PROCESSES = ("frame_player_node", "detector_node", "pointing_node", "behaviour_node",
                   "rosmaster", "rosout", "roslaunch")


def cpu_seconds(names: Sequence[str] = CHAIN_PROCESSES, root: Optional[int] = None) -> dict:
    """CPU seconds (user + system, all threads) each named process has used so far,
    read from /proc, of the processes descended from `root` (default: this one, whose
    roslaunch started the chain), so that another chain on the machine is not
    counted; a name matched by several of them gets their sum."""
    tick = os.sysconf("SC_CLK_TCK")
    root = os.getpid() if root is None else root
    parent, used_by, words_of = {}, {}, {}
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open("/proc/%s/cmdline" % pid, "rb") as f:
                words = f.read().split(b"\0")
            with open("/proc/%s/stat" % pid) as f:
                # Fields after the command's ")": ppid is the 2nd, utime and stime
                # the 12th and 13th.
                fields = f.read().rsplit(")", 1)[1].split()
        except OSError:   # a process that ended while being read
            continue
        parent[int(pid)] = int(fields[1])
        used_by[int(pid)] = (int(fields[11]) + int(fields[12])) / tick
        words_of[int(pid)] = words

    def descends(pid: int) -> bool:
        seen = set()
        while pid in parent and pid not in seen:
            if parent[pid] == root:
                return True
            seen.add(pid)
            pid = parent[pid]
        return False

    used = dict.fromkeys(names, 0.0)
    for pid, words in words_of.items():
        name = next((n for n in names
                     if any(os.path.basename(w.decode(errors="replace")) == n
                            for w in words[:3])), None)
        if name is not None and descends(pid):
            used[name] += used_by[pid]
    return used


class CpuMeter:
    """Cores each chain process, and this one (as `me`), kept busy from its making to
    `cores()`: where the two cores went while a bench measured."""

    def __init__(self, me: str, names: Sequence[str] = CHAIN_PROCESSES):
        self.me, self.names = me, names
        self.before, self.start, self.own = cpu_seconds(names), time.monotonic(), os.times()

    def cores(self) -> dict:
        used, wall, own = cpu_seconds(self.names), time.monotonic() - self.start, os.times()
        cores = {name: (used[name] - self.before[name]) / wall for name in used}
        cores[self.me] = (own.user + own.system - self.own.user - self.own.system) / wall
        return cores

    @staticmethod
    def line(cores: dict) -> str:
        return "cores (of %d): %s" % (os.cpu_count(),
                                      ", ".join("%s %.2f" % kv for kv in cores.items()))


def host_reference_ms(models_dir: str, runs: int = 100) -> float:
    """The palm model's median time a run on one thread, on a fixed input, with
    nothing of ours running: how fast the host is now. Its cores are shared with
    neighbours, and the same chain's times moved 2.5x within minutes
    (docs/benchmark.md), so a table compares with one measured beside the same
    reference."""
    from pointing_gesture.detection.base import onnx_session

    session = onnx_session(os.path.join(models_dir, "palm_detection_full.onnx"), 1)
    model_input = session.get_inputs()[0]
    x = np.random.default_rng(0).random(tuple(model_input.shape), dtype=np.float32)
    times = []
    for _ in range(runs + 5):   # the first runs warm onnxruntime up
        start = time.perf_counter()
        session.run(None, {model_input.name: x})
        times.append((time.perf_counter() - start) * 1000.0)
    return float(np.median(times[5:]))


def host_reference_line(before: float, after: float) -> str:
    return ("host reference (palm model, one thread, the nodes stopped): %.1f ms before, "
            "%.1f ms after (docs/benchmark.md: 9-11 in quiet minutes)" % (before, after))
