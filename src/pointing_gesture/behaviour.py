"""When to send the robot: the stability window over pointing targets and the goal
state machine of the behaviour node, without ROS.

As in the paper, the robot keeps the last 30 targets; once a full window is steady
(its covariance small) its mean is the goal. The window may span up to 3.5 s, so the
paper's 30 targets work from a 30 Hz stream (1 s) down to the ~10 Hz the paper's own
system reached far away (3 s); a gap over `max_gap` (0.35 s) clears it, so a stream
slower than ~3 Hz, or one with holes, never makes a goal of stale targets. The gap
is also measured on the wall clock of arrival, so targets that were queued (a stalled
link, a paused bag) count as a gap too. Stamps or the ROS clock going back (a bag
looping, a simulator reset) restart everything kept in time.
After the goal ends the robot observes again. Times are seconds (header stamps).
"""
from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field
from typing import Deque, Dict, Hashable, Optional, Tuple

import numpy as np

OBSERVING = "OBSERVING"
NAVIGATING = "NAVIGATING"

# Outcomes of a goal, as actionlib names its terminal states.
SUCCEEDED, ABORTED, PREEMPTED, REJECTED, TIMED_OUT, CANCELLED = (
    "SUCCEEDED", "ABORTED", "PREEMPTED", "REJECTED", "TIMED_OUT", "CANCELLED")
SERVER_LOST = "SERVER_LOST"   # the action server stopped answering mid-goal


@dataclass(frozen=True)
class WindowOptions:
    window_size: int = 30
    window_duration: float = 3.5      # seconds the full window may span (10 Hz works)
    covariance_threshold: float = 0.01  # m^2, largest eigenvalue of the 2x2 covariance
    max_gap: float = 0.35             # seconds between targets; longer clears the window
    max_jump: float = 0.5             # metres from the window mean; farther clears it

    def __post_init__(self):
        if self.window_size < 2:
            raise ValueError("window_size must be at least 2")
        if min(self.window_duration, self.covariance_threshold, self.max_gap,
               self.max_jump) <= 0:
            raise ValueError("window_duration, covariance_threshold, max_gap and max_jump "
                             "must be positive")


@dataclass(frozen=True)
class Observation:
    """One usable pointing target, already in the goal frame."""

    stamp: float
    target: Tuple[float, float]   # x, y on the floor, goal frame
    heading: float                # yaw of the pointing direction on the floor, radians
    face_track_id: int = 0
    face_position: Tuple[float, float, float] = (0.0, 0.0, 0.0)  # camera frame

    @property
    def is_finite(self) -> bool:
        return all(math.isfinite(v) for v in (self.stamp, self.heading) + tuple(self.target)
                   + tuple(self.face_position))


class TargetWindow:
    """The most recent targets of one person, cleared by gaps and jumps."""

    def __init__(self, options: WindowOptions):
        self.options = options
        self.items: Deque[Observation] = deque(maxlen=options.window_size)
        self.last_arrival: Optional[float] = None   # wall clock, seconds
        self.last_reason = ""

    def __len__(self) -> int:
        return len(self.items)

    def clear(self, reason: str = "") -> None:
        self.items.clear()
        self.last_reason = reason

    def add(self, obs: Observation, arrival: Optional[float] = None) -> bool:
        """Adds `obs`, which came at wall-clock time `arrival` (seconds, any origin);
        False (and nothing added) if it is older than the newest one."""
        if self.items:
            newest = self.items[-1].stamp
            if obs.stamp < newest:
                self.last_reason = "target stamped before the newest: ignored"
                return False
            waited = (arrival - self.last_arrival
                      if arrival is not None and self.last_arrival is not None else 0.0)
            if obs.stamp - newest > self.options.max_gap:
                self.clear("gap of %.2f s" % (obs.stamp - newest))
            elif waited > self.options.max_gap:
                self.clear("no target for %.2f s (wall clock)" % waited)
            elif np.hypot(*(np.asarray(obs.target) - self.mean_target())) > self.options.max_jump:
                self.clear("target jumped")
        self.items.append(obs)
        self.last_arrival = arrival
        return True

    def targets(self) -> np.ndarray:
        return np.array([o.target for o in self.items], dtype=float).reshape(-1, 2)

    def mean_target(self) -> np.ndarray:
        return self.targets().mean(axis=0)

    def span(self) -> float:
        return self.items[-1].stamp - self.items[0].stamp if self.items else 0.0

    def spread(self) -> float:
        """Largest eigenvalue of the targets' 2x2 covariance, m^2."""
        if len(self.items) < 2:
            return math.inf
        return float(np.linalg.eigvalsh(np.cov(self.targets().T)).max())

    def is_live(self, stamp: float) -> bool:
        """Still being fed at `stamp`: its newest target no more than max_gap older."""
        return bool(self.items) and stamp - self.items[-1].stamp <= self.options.max_gap

    def is_full(self) -> bool:
        return len(self.items) == self.options.window_size

    def is_steady(self) -> bool:
        return (self.is_full() and self.span() <= self.options.window_duration
                and self.spread() < self.options.covariance_threshold)

    def mean_heading(self) -> float:
        headings = np.array([o.heading for o in self.items])
        return float(math.atan2(np.sin(headings).mean(), np.cos(headings).mean()))


@dataclass(frozen=True)
class Goal:
    x: float
    y: float
    yaw: float
    stamp: float       # newest gesture stamp in the window
    person: Hashable
    spread: float      # m^2
    count: int

    @property
    def is_finite(self) -> bool:
        return all(math.isfinite(v) for v in (self.x, self.y, self.yaw, self.stamp))


@dataclass(frozen=True)
class BehaviourOptions:
    window: WindowOptions = field(default_factory=WindowOptions)
    person_selection: str = "steadiest"   # or "nearest" (face closest to the camera)
    person_match_distance: float = 0.5    # metres: untracked faces this close are one person
    person_timeout: float = 2.0           # seconds without a gesture: forget the person
    max_goal_distance: float = 10.0       # metres from the robot
    goal_timeout: float = 120.0           # seconds
    cooldown: float = 3.0                 # seconds after a goal ends (or is sent) before the next
    allow_redirect: bool = False

    def __post_init__(self):
        if self.person_selection not in ("steadiest", "nearest"):
            raise ValueError("person_selection must be 'steadiest' or 'nearest'")
        if min(self.max_goal_distance, self.goal_timeout, self.person_match_distance) <= 0 \
                or self.cooldown < 0:
            raise ValueError("distances and timeouts must be positive, cooldown non-negative")


def goal_problem(goal: Goal, robot_xy: Optional[Tuple[float, float]],
                 max_goal_distance: float) -> str:
    """Why a goal must not be sent, or "" when it may."""
    if not goal.is_finite:
        return "goal contains NaN or infinity"
    if robot_xy is None or not all(math.isfinite(v) for v in robot_xy):
        return "robot position unknown"
    distance = math.hypot(goal.x - robot_xy[0], goal.y - robot_xy[1])
    if distance > max_goal_distance:
        return "goal %.1f m from the robot, beyond max_goal_distance %.1f m" % (
            distance, max_goal_distance)
    return ""


class Behaviour:
    """OBSERVING: fill per-person windows until one is steady, then NAVIGATING until
    the goal ends or times out; a cooldown follows every goal."""

    def __init__(self, options: BehaviourOptions = BehaviourOptions()):
        self.options = options
        self.state = OBSERVING
        self.windows: Dict[Hashable, TargetWindow] = {}
        self.last_seen: Dict[Hashable, Tuple[float, Tuple[float, float, float]]] = {}
        self.goal: Optional[Goal] = None
        self.goal_sent_at: Optional[float] = None
        self.quiet_until = -math.inf
        self._untracked = 0
        self.newest_stamp = -math.inf
        self.time_resets = 0          # times stamps or the clock went back
        self.last_time_reset = ""

    # --- people -------------------------------------------------------------------
    def person_of(self, obs: Observation) -> Hashable:
        if obs.face_track_id:
            return ("track", obs.face_track_id)
        face = np.asarray(obs.face_position)
        best, best_distance = None, self.options.person_match_distance
        for key, (_, position) in self.last_seen.items():
            if key[0] != "untracked":
                continue
            distance = float(np.linalg.norm(face - np.asarray(position)))
            if distance <= best_distance:
                best, best_distance = key, distance
        if best is None:
            self._untracked += 1
            best = ("untracked", self._untracked)
        return best

    def _forget_stale(self, now: float) -> None:
        for key in [k for k, (t, _) in self.last_seen.items()
                    if now - t > self.options.person_timeout]:
            del self.last_seen[key]
            self.windows.pop(key, None)

    # --- time going back ----------------------------------------------------------
    def _forget_time(self, why: str) -> None:
        self.windows.clear()
        self.last_seen.clear()
        self.newest_stamp = -math.inf
        self.time_resets += 1
        self.last_time_reset = why

    def clock_moved(self, delta: float) -> None:
        """The node's clock jumped by `delta` seconds (negative: back). Goal and
        cooldown timings keep the time already elapsed; every window starts again."""
        if self.goal_sent_at is not None:
            self.goal_sent_at += delta
        if math.isfinite(self.quiet_until):
            self.quiet_until += delta
        self._forget_time("clock moved %.1f s" % delta)

    # --- events -------------------------------------------------------------------
    def observe(self, obs: Observation, now: float,
                arrival: Optional[float] = None) -> Optional[Goal]:
        """Adds a target (arrived at wall-clock `arrival`, seconds); returns a goal to
        send now, or None."""
        if not obs.is_finite:
            return None
        if obs.stamp < self.newest_stamp - self.options.window.max_gap:
            # Far older than a target already seen: a bag looped or a simulator reset.
            self._forget_time("stamps went back %.1f s" % (self.newest_stamp - obs.stamp))
        self.newest_stamp = max(self.newest_stamp, obs.stamp)
        self._forget_stale(obs.stamp)
        person = self.person_of(obs)
        self.last_seen[person] = (obs.stamp, obs.face_position)
        window = self.windows.setdefault(person, TargetWindow(self.options.window))
        window.add(obs, arrival)
        if now < self.quiet_until:
            return None
        if self.state == NAVIGATING and not self.options.allow_redirect:
            return None
        # Only a window still being fed: one filled during the cooldown by a gesture
        # that has since ended (a person resting, or a track gone) must not send the
        # robot when the cooldown is over (the real-frames rostest: a goal for a
        # gesture 2 s old, then none for the next one, still in its cooldown).
        steady = [(k, w) for k, w in self.windows.items()
                  if w.is_steady() and w.is_live(obs.stamp)]
        if not steady:
            return None
        if self.options.person_selection == "steadiest":
            person, window = min(steady, key=lambda kw: kw[1].spread())
        else:
            person, window = min(steady, key=lambda kw: np.linalg.norm(
                self.last_seen[kw[0]][1]))
        mean = window.mean_target()
        return Goal(float(mean[0]), float(mean[1]), window.mean_heading(),
                    window.items[-1].stamp, person, window.spread(), len(window))

    def goal_sent(self, goal: Goal, now: float) -> None:
        self.state = NAVIGATING
        self.goal = goal
        self.goal_sent_at = now
        # Targets gathered before the goal must not trigger it again.
        for window in self.windows.values():
            window.clear("goal sent")
        self.quiet_until = now + self.options.cooldown

    def goal_done(self, outcome: str, now: float) -> None:
        if self.state != NAVIGATING:
            return
        self.state = OBSERVING
        self.goal = None
        self.goal_sent_at = None
        for window in self.windows.values():
            window.clear("goal ended: " + outcome)
        self.quiet_until = now + self.options.cooldown

    def timed_out(self, now: float) -> bool:
        return (self.state == NAVIGATING and self.goal_sent_at is not None
                and now - self.goal_sent_at > self.options.goal_timeout)
