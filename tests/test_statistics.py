"""The interval code on synthetic data with known answers, and the one verdict rule."""

from __future__ import annotations

import math

import numpy as np
import pytest

from intruders.statistics import (
    NEGATIVE,
    POSITIVE,
    Estimate,
    bootstrap_interval,
    combine,
    nrmse,
    nrmse_interval,
    paired_difference,
    paired_ratio,
    seed_estimate,
    t_quantile,
    unpaired_difference,
    verdict,
)
from intruders.studies.ladder.analysis import scene_error


def test_t_interval_matches_a_hand_computed_one():
    # 1, 2, 3, 4, 5: mean 3, std (ddof 1) sqrt(2.5), t(0.95, 4) = 2.131847
    e = seed_estimate([1.0, 2.0, 3.0, 4.0, 5.0])
    half = 2.131847 * math.sqrt(2.5) / math.sqrt(5)
    assert (e.mean, e.std, e.n) == (3.0, pytest.approx(math.sqrt(2.5)), 5)
    assert (e.low, e.high) == (pytest.approx(3 - half), pytest.approx(3 + half))
    assert e.text() == "3.00 ± 1.58 [1.49, 4.51]"


def test_t_quantiles_are_students_at_every_df():
    # published tables' 0.95 quantiles (6 digits); 35 was interpolated in 1/df before scipy
    for df, table in ((1, 6.313752), (4, 2.131847), (9, 1.833113), (35, 1.689572)):
        assert t_quantile(df) == pytest.approx(table, abs=5e-7)
    assert t_quantile(10_000) == pytest.approx(1.644854, abs=1e-3)  # towards the normal
    with pytest.raises(ValueError):
        t_quantile(0)


def test_welch_interval_takes_the_degrees_of_freedom_rounded_down():
    """Welch by hand: v = s²/n per side, df = (vx + vy)² / (vx²/(nx-1) + vy²/(ny-1)); the
    interval is t(0.95, floor(df)) × sqrt(vx + vy) either side of the difference of means."""
    x, y = np.array([1.0, 2.0, 3.0, 4.0]), np.array([2.0, 6.0, 4.0, 9.0, 1.0])
    vx, vy = x.var(ddof=1) / x.size, y.var(ddof=1) / y.size
    df = (vx + vy) ** 2 / (vx**2 / (x.size - 1) + vy**2 / (y.size - 1))
    assert 5 < df < 6
    e = unpaired_difference(x, y)
    half = e.high - e.mean
    assert e.mean == pytest.approx(x.mean() - y.mean())
    assert e.std == pytest.approx(math.sqrt(vx + vy))
    assert half == pytest.approx(t_quantile(5) * math.sqrt(vx + vy))
    assert half > t_quantile(df) * math.sqrt(vx + vy)  # the fraction would be narrower


def test_failed_seeds_drop_out_and_one_seed_has_no_interval():
    e = seed_estimate([0.02, np.nan])
    assert e.n == 1 and not e.has_interval and "no interval" in e.text(100, "cm")
    assert seed_estimate([np.nan]).n == 0
    assert verdict(e, (0.0, 1.0)) == "inconclusive"
    assert verdict(seed_estimate([]), (0.0, 1.0)) == "not measured"


def test_a_paired_design_removes_the_shared_bed_effect():
    """Each seed's bed adds the same offset to both scenes: unpaired, the offsets' scatter hides a
    1 cm difference; paired, it is exact."""
    bed = np.array([-0.05, 0.03, 0.01, -0.02, 0.04])
    a, b = 0.10 + bed, 0.09 + bed
    unpaired = seed_estimate(a).low - seed_estimate(b).high
    assert unpaired < 0  # the two intervals overlap
    paired = paired_difference(a, b)
    assert paired.mean == pytest.approx(0.01) and paired.std == pytest.approx(0.0, abs=1e-12)
    assert verdict(paired, POSITIVE) == "agrees"
    # seeds where either scene failed leave the pairs
    assert paired_difference([1.0, np.nan, 3.0], [0.5, 2.0, np.nan]).n == 1
    with pytest.raises(ValueError):
        paired_difference([1.0], [1.0, 2.0])
    assert paired_ratio([6.0, 6.6], [1.0, 1.1]).mean == pytest.approx(6.0)
    assert paired_ratio([6.0], [0.0]).n == 0


@pytest.mark.parametrize(("low", "high", "expected"), [
    (4.0, 6.0, "agrees"), (3.5, 6.5, "agrees"),      # inside, touching the edges
    (7.0, 8.0, "disagrees"), (1.0, 3.4, "disagrees"),  # wholly outside
    (6.0, 7.0, "inconclusive"), (3.0, 7.0, "inconclusive")])  # straddling one or both edges
def test_verdict_is_the_interval_against_the_band(low, high, expected):
    estimate = Estimate((low + high) / 2, 1.0, 3, low, high)
    assert verdict(estimate, (3.5, 6.5)) == expected


def test_a_sign_is_a_half_line_band():
    assert verdict(Estimate(1.0, 0.1, 3, 0.5, 1.5), POSITIVE) == "agrees"
    assert verdict(Estimate(1.0, 0.1, 3, 0.5, 1.5), NEGATIVE) == "disagrees"
    assert verdict(Estimate(0.1, 0.1, 3, -0.5, 0.7), POSITIVE) == "inconclusive"


def test_combining_parts():
    assert combine(["agrees", "agrees"]) == "agrees"
    assert combine(["agrees", "inconclusive"]) == "inconclusive"
    assert combine(["not comparable", "inconclusive"]) == "not comparable"
    assert combine(["not comparable", "disagrees"]) == "disagrees"
    assert combine([]) == "not measured"


def test_nrmse_is_the_supplements_and_the_ladders():
    t = np.linspace(0, 1, 11)
    ref = np.vstack([t, 2 * t])            # largest |value| 1 and 2
    mod = ref + np.array([[0.1], [0.4]])   # RMS 0.1 and 0.4: nRMSE 0.1 and 0.2
    assert nrmse(mod, ref) == pytest.approx(0.15)
    assert math.isnan(nrmse(np.zeros((1, 3)), np.zeros((1, 3))))


def test_bootstrap_is_deterministic_and_brackets_the_mean():
    values = np.array([1.0, 2.0, 4.0, 8.0, 16.0])

    def mean(k: np.ndarray) -> float:
        return float(values[k].mean())

    first = bootstrap_interval(mean, values.size, seed=3)
    assert first == bootstrap_interval(mean, values.size, seed=3)
    assert first[0] < values.mean() < first[1]
    assert all(math.isnan(v) for v in bootstrap_interval(mean, 1))


def test_bootstrap_drops_a_draw_that_has_no_value():
    """A draw of the failed seed alone has no mean: it is left out, not allowed to make the
    interval NaN."""
    values = np.array([np.nan, 1.0, 3.0])

    def mean(k: np.ndarray) -> float:
        kept = values[k][np.isfinite(values[k])]
        return float(kept.mean()) if kept.size else math.nan

    low, high = bootstrap_interval(mean, values.size, resamples=500, seed=1)
    assert 1.0 <= low < high <= 3.0


def test_nrmse_interval_of_a_paired_ensemble():
    """A model that is the reference plus a per-seed bed effect shared by both: paired, every
    draw cancels the bed and the error is the constant offset alone."""
    t = np.linspace(0, 1, 21)
    bed = np.array([0.3, -0.2, 0.1, -0.1, 0.05])[:, None, None]
    reference = np.broadcast_to(t, (5, 1, t.size)) + bed * t * (1 - t)  # largest |value|: 1
    model = reference + 0.1
    error, low, high = nrmse_interval(model, t, reference, t, paired=True, resamples=200)
    assert error == pytest.approx(0.1)
    assert (low, high) == (pytest.approx(0.1), pytest.approx(0.1))
    _, low_u, high_u = nrmse_interval(model, t, reference, t, paired=False, resamples=200)
    assert high_u - low_u > high - low  # drawn apart, the beds' scatter widens it
    # the model has two seeds of its own beyond the five beds it shares: the five are drawn
    # jointly, so the interval lies between the paired one (the extras add their scatter) and
    # the one drawing every seed apart
    extra = np.broadcast_to(t, (2, 1, t.size)) + 0.1 + np.array([0.2, -0.2])[:, None, None] * t * (
        1 - t)
    more = np.concatenate([model, extra])
    _, low_s, high_s = nrmse_interval(more, t, reference, t, paired=False, resamples=200,
                                      shared=5)
    _, low_a, high_a = nrmse_interval(more, t, reference, t, paired=False, resamples=200)
    assert high - low < high_s - low_s < high_a - low_a
    with pytest.raises(ValueError, match="shared seeds"):
        nrmse_interval(more, t, reference, t, paired=False, shared=6)


def test_the_ladder_error_is_the_shared_nrmse(tiny_ensemble):
    model, reference = tiny_ensemble
    error, floor = scene_error(model, reference, "twins", "dx")
    assert error == pytest.approx(nrmse(model.dx_m.sel(scene="twins").mean("seed").values,
                                        reference.dx_m.sel(scene="twins").mean("seed").values))
    assert floor > 0


@pytest.fixture
def tiny_ensemble():
    import xarray as xr

    t = np.linspace(0, 0.5, 6)
    rng = np.random.default_rng(1)

    def ds(offset: float) -> xr.Dataset:
        dx = offset + t[None, None, None, :] * (1 + 0.1 * rng.standard_normal((1, 3, 2, 1)))
        return xr.Dataset(
            {"dx_m": (("scene", "seed", "intruder", "time"), dx),
             "run_status": (("scene", "seed"), np.full((1, 3), "ok")),
             "intruder_label": (("scene", "intruder"), np.array([["N", "F"]]))},
            coords={"scene": ["twins"], "seed": [1, 2, 3], "intruder": [0, 1], "time": t})

    return ds(0.01), ds(0.0)


def test_unpaired_difference_is_welchs_interval():
    from intruders.statistics import unpaired_difference

    a, b = [1.0, 2.0, 3.0], [0.0, 0.5, 1.0, 1.5]
    estimate = unpaired_difference(a, b)
    assert estimate.mean == pytest.approx(1.25) and estimate.n == 7
    se = np.sqrt(np.var(a, ddof=1) / 3 + np.var(b, ddof=1) / 4)
    assert estimate.std == pytest.approx(se)
    # Welch-Satterthwaite: df = 3.0 here (floored), t_0.95(3) = 2.353
    assert estimate.high - estimate.mean == pytest.approx(2.353 * se, rel=1e-3)
    assert not unpaired_difference([1.0], b).has_interval
    assert unpaired_difference([], b).n == 0


def test_a_change_from_the_base_is_judged_by_the_base_seed_spread():
    from intruders.statistics import change_from_base

    base = [1.0, 2.0, 3.0, np.nan]
    # paired: the fourth seed has no base value, so it is left out of both sides
    same = change_from_base([1.1, 2.1, 3.1, 9.0], base, paired=True)
    assert same[0].n == 3 and same[0].mean == pytest.approx(0.1) and same[1] == pytest.approx(1.0)
    assert same[2] == "agrees"  # +0.1 in every seed, inside ± 1.0
    moved = change_from_base([3.0, 4.0, 5.0, np.nan], base, paired=True)
    assert moved[2] == "disagrees"  # +2 in every seed, outside ± 1.0
    unpaired = change_from_base([3.0, 4.0, 5.0], base, paired=False)
    assert unpaired[0].mean == pytest.approx(2.0) and unpaired[0].n == 6
    assert unpaired[2] == "inconclusive"  # the means' difference is uncertain by more than 1


def test_a_ratio_of_means_carries_a_t_interval_as_wide_as_its_seeds_allow():
    """mean(a) / mean(b) with the delta method's paired t interval: exact seeds (a = 4 b) give
    none; two seeds are judged with t(1) = 6.31, not a bootstrap of two seeds' three draws."""
    from intruders.statistics import ratio_of_means, t_quantile

    exact = ratio_of_means([0.04, 0.08, 0.06], [0.01, 0.02, 0.015])
    assert exact.mean == pytest.approx(4.0) and exact.high - exact.low == pytest.approx(0.0)
    a, b = np.array([0.06, 0.08]), np.array([0.02, 0.01])
    two = ratio_of_means(a, b)
    ratio = a.mean() / b.mean()
    half = t_quantile(1) * np.std(a - ratio * b, ddof=1) / np.sqrt(2) / b.mean()
    assert two.mean == pytest.approx(ratio) and two.high == pytest.approx(ratio + half)
    # a seed missing on either side leaves the pair out
    assert ratio_of_means([0.06, np.nan, 0.08], [0.02, 0.5, 0.01]).n == 2
