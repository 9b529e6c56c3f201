import math

import numpy as np
import pytest

from pointing_gesture.behaviour import (ABORTED, NAVIGATING, OBSERVING, Behaviour,
                                        BehaviourOptions, Goal, Observation, TargetWindow,
                                        WindowOptions, goal_problem)


def stream(n=45, rate=30.0, start=100.0, target=(2.0, 1.0), noise=0.02, drift=(0.0, 0.0),
           track=1, seed=0, heading=0.3):
    rng = np.random.default_rng(seed)
    for i in range(n):
        t = start + i / rate
        xy = np.array(target) + np.array(drift) * (i / rate) + rng.normal(0, noise, 2)
        yield Observation(t, (float(xy[0]), float(xy[1])), heading, track, (0.0, 0.0, 2.5))


def feed(behaviour, observations, send=True):
    goals = []
    for obs in observations:
        goal = behaviour.observe(obs, now=obs.stamp)
        if goal is not None:
            goals.append(goal)
            if send:
                behaviour.goal_sent(goal, obs.stamp)
    return goals


def test_steady_stream_gives_one_goal_at_the_mean():
    b = Behaviour()
    goals = feed(b, stream(n=45))
    assert len(goals) == 1
    g = goals[0]
    assert g.count == 30 and math.hypot(g.x - 2.0, g.y - 1.0) < 0.02
    assert g.yaw == pytest.approx(0.3)
    assert b.state == NAVIGATING


def test_goal_comes_with_the_thirtieth_target_not_before():
    b = Behaviour()
    obs = list(stream(n=30))
    assert feed(b, obs[:29]) == []
    assert len(feed(b, obs[29:])) == 1


@pytest.mark.parametrize("kwargs", [
    dict(noise=0.2),                    # unsteady: covariance far above threshold
    dict(drift=(0.6, 0.0), noise=0.0),  # drifting 0.6 m/s: spread over the window too big
    dict(rate=4.0, n=60),               # 4 Hz: every gap (0.25 s) fine, but 30 take 7.3 s
    dict(rate=2.5, n=60),               # 2.5 Hz: each gap over max_gap clears the window
])
def test_no_goal_for_unsteady_drifting_or_slow_streams(kwargs):
    assert feed(Behaviour(), stream(**kwargs)) == []


@pytest.mark.parametrize("rate", [10.0, 15.0, 20.0, 25.0, 30.0])
def test_one_goal_at_any_rate_from_10_to_30_hz(rate):
    """The paper's 30 targets, whether they come at 30 Hz (1 s) or 10 Hz (2.9 s)."""
    goals = feed(Behaviour(), stream(n=int(3 * rate), rate=rate))
    assert len(goals) == 1 and goals[0].count == 30
    assert math.hypot(goals[0].x - 2.0, goals[0].y - 1.0) < 0.03


def test_window_duration_bounds_the_span():
    """30 targets at 8 Hz span 3.6 s, over the default 3.5 s: no goal."""
    assert feed(Behaviour(), stream(n=60, rate=8.0)) == []
    wider = BehaviourOptions(window=WindowOptions(window_duration=4.0))
    assert len(feed(Behaviour(wider), stream(n=60, rate=8.0))) == 1


def test_gap_clears_the_window():
    obs = list(stream(n=40))
    gapped = obs[:20] + [Observation(o.stamp + 0.5, o.target, o.heading, o.face_track_id,
                                     o.face_position) for o in obs[20:40]]
    b = Behaviour()
    assert feed(b, gapped) == []
    assert len(b.windows[("track", 1)]) == 20  # only the targets after the gap


def test_jump_clears_the_window():
    w = TargetWindow(WindowOptions())
    for o in stream(n=20, noise=0.0):
        w.add(o)
    w.add(Observation(200.0 + 0.0, (5.0, 5.0), 0.0))  # far: clears (gap too, so re-check)
    w2 = TargetWindow(WindowOptions())
    obs = list(stream(n=20, noise=0.0))
    for o in obs:
        w2.add(o)
    w2.add(Observation(obs[-1].stamp + 0.03, (3.0, 1.0), 0.0))
    assert len(w2) == 1 and w2.last_reason == "target jumped"


def test_out_of_order_targets_are_ignored():
    obs = list(stream(n=45))
    shuffled = obs[:10] + [obs[12], obs[11]] + obs[13:]  # 11 arrives after 12
    b = Behaviour()
    goals = feed(b, shuffled, send=False)
    assert len(b.windows[("track", 1)]) == 30
    assert all(np.diff([o.stamp for o in b.windows[("track", 1)].items]) > 0)
    assert goals  # still becomes steady


def test_cooldown_and_return_to_observing():
    options = BehaviourOptions(cooldown=2.0)
    b = Behaviour(options)
    obs = list(stream(n=200))
    goals = feed(b, obs[:31])
    assert len(goals) == 1
    b.goal_done(ABORTED, now=obs[31].stamp)
    assert b.state == OBSERVING
    # Within 2 s of the abort no new goal, even though the stream is steady.
    assert feed(b, obs[31:31 + 59]) == []
    assert len(feed(b, obs[31 + 59:])) >= 1


def test_a_window_filled_in_the_cooldown_by_a_gesture_that_ended_sends_nothing():
    b = Behaviour(BehaviourOptions(cooldown=2.0))
    first = list(stream(n=31))
    assert len(feed(b, first)) == 1
    b.goal_done(ABORTED, now=first[-1].stamp)
    # Track 1 points 1.2 s more (a full, steady window, all inside the cooldown), then
    # rests; 1 s after the cooldown, track 2 (another track of him) starts to point.
    after = first[-1].stamp + 0.1
    assert feed(b, stream(n=36, start=after, track=1)) == []
    assert b.windows[("track", 1)].is_steady()
    late = list(stream(n=40, start=first[-1].stamp + 3.0, track=2, target=(3.0, -1.0)))
    goals = feed(b, late)
    # No goal from track 1's stale window; track 2's own, once its window is full.
    assert len(goals) == 1 and goals[0].person == ("track", 2)
    assert goals[0].stamp == pytest.approx(late[29].stamp)


def test_navigating_ignores_gestures_unless_redirect_allowed():
    obs = list(stream(n=200))
    b = Behaviour(BehaviourOptions(cooldown=0.5))
    assert len(feed(b, obs)) == 1
    r = Behaviour(BehaviourOptions(cooldown=0.5, allow_redirect=True))
    assert len(feed(r, obs)) > 1


def test_timeout():
    b = Behaviour(BehaviourOptions(goal_timeout=5.0))
    feed(b, stream(n=31))
    assert not b.timed_out(now=104.0)
    assert b.timed_out(now=106.1)


def test_person_selection_and_identity():
    # Two people both steady: the steadier wins by default, the nearer with "nearest".
    a = list(stream(n=30, noise=0.01, track=1, target=(1.0, 0.0)))
    near = [Observation(o.stamp, o.target, o.heading, 1, (0.0, 0.0, 1.5)) for o in a]
    far = [Observation(o.stamp + 0.001, (o.target[0] + 1.0, o.target[1]), o.heading, 2,
                       (0.0, 0.0, 4.0)) for o in stream(n=30, noise=0.002, track=2, seed=5)]
    mixed = [x for pair in zip(near, far) for x in pair]
    steadiest = feed(Behaviour(), mixed, send=False)
    nearest = feed(Behaviour(BehaviourOptions(person_selection="nearest")), mixed, send=False)
    assert steadiest[-1].person == ("track", 2)
    assert nearest[-1].person == ("track", 1)
    # Untracked faces: the same position is the same person, another position another.
    b = Behaviour()
    p1 = b.person_of(Observation(0.0, (0, 0), 0, 0, (0.0, 0.0, 2.0)))
    b.last_seen[p1] = (0.0, (0.0, 0.0, 2.0))
    assert b.person_of(Observation(0.1, (0, 0), 0, 0, (0.1, 0.0, 2.0))) == p1
    assert b.person_of(Observation(0.1, (0, 0), 0, 0, (1.5, 0.0, 2.0))) != p1


def test_goal_checks():
    good = Goal(2.0, 1.0, 0.0, 0.0, 1, 0.001, 30)
    assert goal_problem(good, (0.0, 0.0), 10.0) == ""
    assert "NaN" in goal_problem(Goal(float("nan"), 1.0, 0.0, 0.0, 1, 0.0, 30), (0, 0), 10.0)
    assert "beyond" in goal_problem(good, (20.0, 0.0), 10.0)
    assert "unknown" in goal_problem(good, None, 10.0)
    b = Behaviour()
    assert b.observe(Observation(1.0, (float("nan"), 0.0), 0.0), 1.0) is None
    assert b.windows == {}


def test_a_wall_clock_gap_clears_the_window_even_with_contiguous_stamps():
    """Targets queued behind a stall arrive late with contiguous stamps: a gap too."""
    obs = list(stream(n=45))
    b = Behaviour()
    for i, o in enumerate(obs[:20]):
        assert b.observe(o, now=o.stamp, arrival=1000.0 + i / 30.0) is None
    # The next 10 arrive after 3 s of silence on the wall clock, stamps unbroken.
    goals = [b.observe(o, now=o.stamp, arrival=1003.0 + i / 30.0)
             for i, o in enumerate(obs[20:30])]
    assert goals == [None] * 10
    assert len(b.windows[("track", 1)]) == 10
    assert "wall clock" in b.windows[("track", 1)].last_reason
    # Without the stall the same 30 targets make a goal.
    c = Behaviour()
    assert any(c.observe(o, now=o.stamp, arrival=1000.0 + i / 30.0) is not None
               for i, o in enumerate(obs[:30]))


def test_stamps_going_back_restart_the_windows_and_a_new_gesture_is_served():
    b = Behaviour()
    feed(b, stream(n=20, start=100.0), send=False)
    assert len(b.windows[("track", 1)]) == 20
    # A bag loops: stamps 10 s earlier. Without a restart every one would be
    # "stamped before the newest" and ignored until 100 s came round again.
    goals = feed(b, stream(n=31, start=90.0), send=False)
    assert b.time_resets == 1 and "went back" in b.last_time_reset
    assert len(goals) >= 1 and goals[0].stamp < 100.0
    # Small reordering (under max_gap) is no time jump.
    assert b.time_resets == 1


def test_the_clock_moving_back_keeps_goal_timeout_and_cooldown_elapsed_times():
    b = Behaviour(BehaviourOptions(goal_timeout=5.0, cooldown=3.0))
    goals = feed(b, stream(n=31))
    assert len(goals) == 1 and b.state == NAVIGATING
    sent = b.goal_sent_at
    # 2 s into the goal the clock jumps back 10 s.
    b.clock_moved(-10.0)
    assert b.windows == {} and b.time_resets == 1
    assert not b.timed_out(now=sent - 10.0 + 4.9)
    assert b.timed_out(now=sent - 10.0 + 5.1)  # not 15 s after the jump
    b.goal_done(ABORTED, now=sent - 10.0 + 2.0)
    b.clock_moved(-5.0)
    assert b.quiet_until == pytest.approx(sent - 15.0 + 2.0 + 3.0)
