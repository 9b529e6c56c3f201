import math

import numpy as np

from pointing_gesture.sim.evaluate import main as evaluate
from pointing_gesture.sim.experiments import (METHODS, Trial, experiment_a_trials,
                                              experiment_b_trials, run, summarise_angles,
                                              summarise_ground)
from pointing_gesture.sim.scenario import Scenario
from pointing_gesture.sim.sensor import DepthNoise, DetectorModel

TRIALS = [Trial(d, math.radians(b), 1.75, t) for d, b, t in
          ((2.0, 0.0, (1.0, 1.5)), (2.0, 10.0, (1.2, -1.4)), (3.5, -5.0, (2.5, 1.6)))]


def errors(scenario, frames=6):
    runs = run(TRIALS, scenario, {"cobb/mean": METHODS["cobb/mean"]}, frames)
    rows = [r for _, res in runs for r in res["cobb/mean"] if r.found]
    assert len(rows) >= 0.9 * len(TRIALS) * frames, "too few frames with a vector"
    return (np.mean([max(r.pitch_error, r.yaw_error) for r in rows]),
            np.mean([r.ground_error for r in rows]))


def test_noise_free_scene_gives_under_one_degree():
    clean = Scenario(noise=DepthNoise.none(), detector=DetectorModel.perfect())
    angle, ground = errors(clean)
    assert angle < 1.0
    assert ground < 0.05


def test_error_grows_with_depth_noise():
    clean = Scenario(noise=DepthNoise.none(), detector=DetectorModel.perfect())
    noisy = Scenario(noise=DepthNoise(), detector=DetectorModel.perfect())
    very_noisy = Scenario(noise=DepthNoise().scaled(4.0), detector=DetectorModel.perfect())
    a0, g0 = errors(clean)
    a1, g1 = errors(noisy)
    a2, g2 = errors(very_noisy)
    assert a0 < a1 < a2
    assert g0 < g2


def test_trial_grids_match_the_paper():
    a = experiment_a_trials()
    assert len(a) == 2 * 25 * 4
    assert {t.distance for t in a} == {1.5, 2.5, 3.5, 4.5, 5.5}
    b = experiment_b_trials()
    assert len(b) == 5 * 3 * 2


def test_summaries_by_distance():
    runs = run(TRIALS[:1], Scenario(noise=DepthNoise.none(), detector=DetectorModel.perfect()),
               METHODS, frames=2)
    angles = summarise_angles(runs)
    assert set(angles) == set(METHODS)
    assert angles["cobb/mean"][2.0]["coverage"] == 1.0
    ground = summarise_ground(runs)
    assert ground[2.0]["valid"] == 1.0 and ground[2.0]["mean"] < 0.05


def test_evaluate_writes_tables_and_figures(tmp_path, capsys):
    assert evaluate([str(tmp_path), "--quick", "--frames", "2"]) == 0
    for name in ("experiment_a.md", "experiment_b.md", "real_frames.md",
                 "experiment_a.png", "experiment_b.png"):
        assert (tmp_path / name).stat().st_size > 100, name
    printed = capsys.readouterr().out
    assert "| cobb/mean |" in printed and "paper mean (cm)" in printed
    with open(tmp_path / "experiment_a.png", "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
