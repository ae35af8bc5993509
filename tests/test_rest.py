"""The rest rule on synthetic trajectories with a known answer, and what aggregation holds."""

from __future__ import annotations

import numpy as np

from intruders.analysis.aggregate import aggregate_runs
from intruders.simulate.rest import at_rest, trailing_motion_m
from intruders.simulate.trajectory import VARIABLES, run_dataset, write_atomic

RADIUS_M = 0.0375
HOLD_S = 0.1
LIMIT_M = 5e-4


def motion(x: np.ndarray, z: np.ndarray, theta: np.ndarray, t: np.ndarray) -> float:
    return trailing_motion_m(t, x[:, None], z[:, None], theta[:, None], np.array([RADIUS_M]),
                             HOLD_S)


def test_jitter_is_rest_and_a_slow_creep_is_not():
    t = np.arange(0.0, 0.5, 1e-3)
    # jitter: 5 mm/s peak speed at 200 Hz is a 4 um amplitude
    jitter = 5e-3 / (2 * np.pi * 200) * np.sin(2 * np.pi * 200 * t)
    assert at_rest(motion(0.1 + jitter, 0.2 + jitter, jitter / RADIUS_M, t), LIMIT_M)
    creep = 1e-2 * t  # 1 cm/s: 1 mm over the window
    m = motion(0.1 + creep, np.full_like(t, 0.2), np.zeros_like(t), t)
    assert abs(m - 1e-3) < 2e-5 and not at_rest(m, LIMIT_M)


def test_a_rolling_rim_counts_and_a_short_record_cannot_be_judged():
    t = np.arange(0.0, 0.5, 1e-3)
    still = np.zeros_like(t)
    spin = 0.02 * t  # rad: the rim moves 0.02 * 0.1 * R = 75 um over the window
    assert abs(motion(still, still, spin, t) - 0.02 * HOLD_S * RADIUS_M) < 1e-6
    spin = 0.5 * t  # 1.9 mm of rim over the window
    assert not at_rest(motion(still, still, spin, t), LIMIT_M)
    short = t[:50]
    assert np.isnan(motion(still[:50], still[:50], still[:50], short))
    assert not at_rest(float("nan"), LIMIT_M)


def test_aggregation_holds_positions_and_drops_velocities_after_a_run_ends(tmp_path):
    paths = []
    for seed, n in ((1, 100), (2, 60)):
        t = np.arange(n) * 1e-3
        samples = {name: np.column_stack([np.linspace(0.0, 1.0, n)]) for name in VARIABLES}
        ds = run_dataset(t, ["Single"], samples, x0_m=np.array([0.0]), z0_m=np.array([0.0]),
                         mass_kg=np.array([0.255]), radius_m=np.array([RADIUS_M]),
                         attrs={"scene": "single", "model": "m", "seed": seed, "status": "ok",
                                "stop_reason": "rest" if seed == 2 else "t_max",
                                "at_rest": 1, "trailing_motion_m": 1e-5,
                                "git_revision": f"rev{seed}"})
        paths.append(tmp_path / f"seed{seed}.nc")
        write_atomic(ds, paths[-1])
    agg = aggregate_runs(paths, "m")
    short = agg.sel(scene="single", seed=2, intruder=0)
    assert abs(float(agg.run_end_time_s.sel(scene="single", seed=2)) - 0.059) < 1e-12
    assert np.all(short.x_m.values[60:] == 1.0)  # held at the final position
    assert np.all(np.isnan(short.vx_m_s.values[60:]))  # nothing moves on after the end
    assert np.all(np.isfinite(short.vx_m_s.values[:60]))
    assert agg.run_at_rest.sel(scene="single", seed=2) == 1
    # each run's revision is kept, and the dataset names every one (not only the first run's)
    assert str(agg.run_git_revision.sel(scene="single", seed=2).values) == "rev2"
    assert agg.attrs["git_revision"] == "rev1; rev2"
