"""Uncertainty as data: seed means with their interval, paired differences, a bootstrap nRMSE,
and the one rule that turns an interval and a band into a verdict.

Seeds are the replicates: each seed pours its own bed, and every scene of a model releases on
that seed's bed, so two scenes (or two models on shared beds) are compared seed by seed
(:func:`paired_difference`), which removes the bed's share of the scatter.  Intervals are 90 %
(:data:`LEVEL`) two-sided Student-t intervals of the mean (spread: seed std with ddof 1), by
``scipy.stats``: the quantiles, the one-sample and Welch intervals and the bootstrap's draws.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass

import numpy as np
from scipy import stats

#: two-sided confidence level of every interval
LEVEL = 0.90

AGREES, DISAGREES, INCONCLUSIVE = "agrees", "disagrees", "inconclusive"
NOT_MEASURED, NOT_COMPARABLE = "not measured", "not comparable"
#: a qualitative "greater than zero" / "less than zero" as a band
POSITIVE: tuple[float, float] = (0.0, math.inf)
NEGATIVE: tuple[float, float] = (-math.inf, 0.0)


def t_quantile(df: float) -> float:
    """The upper quantile of Student's t with ``df`` degrees of freedom (df >= 1) that bounds a
    two-sided :data:`LEVEL` interval (0.95 for 90 %)."""
    if df < 1:
        raise ValueError(f"a t interval needs at least 1 degree of freedom, not {df}")
    return float(stats.t.ppf((1 + LEVEL) / 2, df))


def interval_half_width(std: float | np.ndarray, n: int) -> float | np.ndarray:
    """Half the 90 % t interval of a mean of ``n`` seeds with seed std ``std`` (ddof 1): the one
    rule of every verdict and every figure's band; NaN below two seeds."""
    if n < 2:
        return np.full_like(np.asarray(std, dtype=float), math.nan)[()]
    return t_quantile(n - 1) * np.asarray(std, dtype=float)[()] / math.sqrt(n)


@dataclass(frozen=True)
class Estimate:
    """A seed mean with its spread and 90 % interval (NaN bounds: fewer than two seeds)."""

    mean: float
    std: float
    n: int
    low: float
    high: float

    @property
    def has_interval(self) -> bool:
        return math.isfinite(self.low) and math.isfinite(self.high)

    def text(self, scale: float = 1.0, unit: str = "", digits: int = 2) -> str:
        """"3.20 ± 0.51 cm [2.34, 4.06]" (mean ± seed std [90 % interval]); n = 1: no interval."""
        if self.n == 0:
            return "not measured"
        suffix = f" {unit}" if unit else ""
        if not self.has_interval:
            return f"{self.mean * scale:.{digits}f}{suffix} (1 seed: no interval)"
        spread = f" ± {self.std * scale:.{digits}f}" if math.isfinite(self.std) else ""
        return (f"{self.mean * scale:.{digits}f}{spread}{suffix} "
                f"[{self.low * scale:.{digits}f}, {self.high * scale:.{digits}f}]")


def seed_estimate(values: Iterable[float]) -> Estimate:
    """Mean, seed std (ddof 1) and t-based 90 % interval of the finite values (one per seed)."""
    x = np.asarray(list(values), dtype=float)
    x = x[np.isfinite(x)]
    n = int(x.size)
    if n == 0:
        return Estimate(math.nan, math.nan, 0, math.nan, math.nan)
    mean = float(x.mean())
    if n == 1:
        return Estimate(mean, math.nan, 1, math.nan, math.nan)
    std = float(x.std(ddof=1))
    half = float(interval_half_width(std, n))
    return Estimate(mean, std, n, mean - half, mean + half)


def paired_difference(a: Sequence[float], b: Sequence[float]) -> Estimate:
    """The interval of the mean of per-seed differences a − b (seeds where both are measured):
    what is shared by a seed's bed cancels."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if a.shape != b.shape:
        raise ValueError(f"paired values need one per seed each: {a.shape} against {b.shape}")
    return seed_estimate(a - b)


def unpaired_difference(a: Sequence[float], b: Sequence[float]) -> Estimate:
    """The difference of the seed means a − b of two independent ensembles (rungs on their own
    beds, nothing shared to cancel), with Welch's 90 % t interval: the Welch-Satterthwaite degrees
    of freedom of ``scipy.stats.ttest_ind`` (unequal variances), rounded down, the conservative
    side, as the published intervals were made (scipy's own interval keeps the fraction, which
    moves some published bounds by 0.01).  ``std`` is the difference's standard error, ``n`` the
    finite values of both; fewer than two on either side: no interval."""
    x = np.asarray(a, dtype=float)
    y = np.asarray(b, dtype=float)
    x, y = x[np.isfinite(x)], y[np.isfinite(y)]
    if x.size == 0 or y.size == 0:
        return Estimate(math.nan, math.nan, 0, math.nan, math.nan)
    mean = float(x.mean() - y.mean())
    if x.size < 2 or y.size < 2:
        return Estimate(mean, math.nan, int(x.size + y.size), math.nan, math.nan)
    se = math.sqrt(x.var(ddof=1) / x.size + y.var(ddof=1) / y.size)
    if se == 0.0:
        return Estimate(mean, 0.0, int(x.size + y.size), mean, mean)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # nearly equal values: its t, not df
        df = float(stats.ttest_ind(x, y, equal_var=False).df)
    half = t_quantile(max(1, math.floor(df))) * se
    return Estimate(mean, se, int(x.size + y.size), mean - half, mean + half)


def paired_ratio(a: Sequence[float], b: Sequence[float]) -> Estimate:
    """The interval of the mean of per-seed ratios a / b (a seed with b = 0 is not measured)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        return seed_estimate(np.where(b != 0, a / b, np.nan))


def verdict(estimate: Estimate, band: tuple[float, float]) -> str:
    """Agrees, disagrees or inconclusive: the 90 % interval against the band [low, high].

    Decided before any data: **agrees** when the whole interval lies inside the band,
    **disagrees** when the whole interval lies outside it (the two are disjoint), **inconclusive**
    otherwise, and always with fewer than two seeds (no interval).  So a verdict never rests on a
    point estimate: an interval straddling a band's edge says the seeds cannot decide, and more
    seeds, not a wider cut, settle it.  A qualitative sign is the band (0, inf) or (-inf, 0).
    """
    if estimate.n == 0:
        return NOT_MEASURED
    if not estimate.has_interval:
        return INCONCLUSIVE
    low, high = band
    if low <= estimate.low and estimate.high <= high:
        return AGREES
    if estimate.high < low or estimate.low > high:
        return DISAGREES
    return INCONCLUSIVE


def common_seeds(a: Sequence[float], b: Sequence[float]) -> tuple[np.ndarray, np.ndarray]:
    """Two per-seed value arrays, NaN on the seeds where either has none: a pair counts only
    where both were measured."""
    x, y = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    both = np.isfinite(x) & np.isfinite(y)
    return np.where(both, x, np.nan), np.where(both, y, np.nan)


def change_from_base(mine: Sequence[float], theirs: Sequence[float], paired: bool
                     ) -> tuple[Estimate, float, str]:
    """A model's change from the one it is compared with, per seed: (the difference with its
    interval, the band, the verdict), by the one rule the studies' comparisons share.

    ``paired``: both on the same beds, so the per-seed differences count where both have a value
    (:func:`paired_difference`), and the band is estimated on those seeds; else the difference of
    the seed means (:func:`unpaired_difference`).  The band, fixed before any data, is ± the
    base's seed std (ddof 1): a change within it is one the seeds' own scatter hides.  **agrees**
    (the same result) when the whole interval lies inside it, **disagrees** (a change) when wholly
    outside, else inconclusive; with no std to form a band, a change is one whose interval
    excludes 0."""
    if paired:
        a, b = common_seeds(mine, theirs)
        estimate = paired_difference(a, b)
    else:
        a, b = np.asarray(mine, dtype=float), np.asarray(theirs, dtype=float)
        estimate = unpaired_difference(a, b)
    band = seed_estimate(b).std
    judged = verdict(estimate, (-band, band)) if math.isfinite(band) else verdict(estimate,
                                                                                  (0.0, 0.0))
    return estimate, band, judged


#: precedence of parts when a statement has several: one decided failure fails it; otherwise a
#: part that could not be judged leaves it unjudged; it agrees only when every part agrees
_PRECEDENCE = (DISAGREES, NOT_MEASURED, NOT_COMPARABLE, INCONCLUSIVE, AGREES)


def combine(verdicts: Iterable[str]) -> str:
    """One verdict of a statement made of parts (all must agree; any disagreeing part fails)."""
    found = set(verdicts)
    if not found:
        return NOT_MEASURED
    return next(v for v in _PRECEDENCE if v in found)


def hold_interp(values: np.ndarray, t: np.ndarray, time: np.ndarray) -> np.ndarray:
    """Rows of ``values`` (..., t) at ``time``; past a curve's end its last value is held (runs
    that ended at rest)."""
    values = np.asarray(values, dtype=float)
    flat = values.reshape(-1, values.shape[-1])
    out = np.stack([np.interp(time, t, v) for v in flat])
    return out.reshape(values.shape[:-1] + (len(time),))


def nrmse(model: np.ndarray, reference: np.ndarray) -> float:
    """The paper supplement's error, averaged over intruders: for each intruder (row, on the same
    time grid), the RMS over time of model − reference over the reference's largest |value|.
    Rows whose reference is zero or missing throughout are skipped; none left: NaN."""
    model, reference = np.atleast_2d(model), np.atleast_2d(reference)
    errors = []
    for mod, ref in zip(model, reference, strict=True):
        scale = np.nanmax(np.abs(ref)) if np.isfinite(ref).any() else math.nan
        if not math.isfinite(scale) or scale == 0:
            continue
        errors.append(math.sqrt(np.nanmean((mod - ref) ** 2)) / scale)
    return float(np.mean(errors)) if errors else math.nan


def bootstrap_interval(statistic: Callable[[np.ndarray], float], n: int,
                       resamples: int = 2000, seed: int = 0) -> tuple[float, float]:
    """Percentile 90 % interval of ``statistic(indices)`` over seed indices drawn with
    replacement from ``range(n)``; the RNG is seeded, so the interval is reproducible.

    ``scipy.stats.bootstrap`` draws the indices (one resample of ``n`` a row, from one seeded
    generator); the percentiles are taken here, over the finite draws only: a draw of failed
    runs alone has no value, where scipy's own interval would be NaN."""
    if n < 2:
        return math.nan, math.nan
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # scipy's warning on a NaN draw: dropped below
        draws = stats.bootstrap((np.arange(n),), lambda k: statistic(np.asarray(k, dtype=int)),
                                n_resamples=resamples, vectorized=False, method="percentile",
                                confidence_level=LEVEL, rng=np.random.default_rng(seed)
                                ).bootstrap_distribution
    draws = draws[np.isfinite(draws)]
    if draws.size == 0:
        return math.nan, math.nan
    tail = (1 - LEVEL) / 2 * 100
    low, high = np.percentile(draws, [tail, 100 - tail])
    return float(low), float(high)


def nrmse_interval(model: np.ndarray, model_time: np.ndarray, reference: np.ndarray,
                   reference_time: np.ndarray, paired: bool, resamples: int = 2000,
                   seed: int = 0, shared: int = 0) -> tuple[float, float, float]:
    """(nRMSE, bootstrap low, high) of the model's ensemble mean against the reference's.

    ``model`` and ``reference`` are (seed, intruder, time), NaN where a run failed.  ``paired``:
    the seeds are the same beds (rungs on the reference's beds), so one draw of seeds serves
    both ensembles; otherwise each ensemble is drawn on its own.  ``shared``: only the first
    ``shared`` seeds of both are the same beds (a rung with seeds of its own beyond the
    reference's, or fewer): those are drawn jointly, each side's others on their own.
    """
    model, reference = np.asarray(model, float), np.asarray(reference, float)
    n_mod, n_ref = model.shape[0], reference.shape[0]
    if paired and n_mod != n_ref:
        raise ValueError("paired ensembles need the same seeds")
    shared = n_ref if paired else int(shared)
    if not 0 <= shared <= min(n_mod, n_ref):
        raise ValueError(f"{shared} shared seeds of {n_mod} and {n_ref}")

    def error(mod_seeds: np.ndarray, ref_seeds: np.ndarray) -> float:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)  # a draw of failed runs only: NaN
            mod = np.nanmean(model[mod_seeds], axis=0)
            ref = np.nanmean(reference[ref_seeds], axis=0)
        return nrmse(hold_interp(mod, model_time, reference_time), ref)

    everything = error(np.arange(n_mod), np.arange(n_ref))
    rng = np.random.default_rng(seed + 1)

    def own(n: int) -> np.ndarray:
        """A draw of one side's seeds beyond the shared ones."""
        return shared + rng.integers(0, n - shared, n - shared)

    if shared >= 2:
        def stratified(k: np.ndarray) -> float:
            return error(np.concatenate([k, own(n_mod)]), np.concatenate([k, own(n_ref)]))

        low, high = bootstrap_interval(stratified, shared, resamples, seed)
    else:
        def independent(k: np.ndarray) -> float:
            return error(rng.integers(0, n_mod, n_mod), k)

        low, high = (bootstrap_interval(independent, n_ref, resamples, seed)
                     if n_mod >= 2 else (math.nan, math.nan))
    return everything, low, high


def ratio_of_means(a: Sequence[float], b: Sequence[float]) -> Estimate:
    """mean(a) / mean(b) over the seeds where both are measured, with its 90 % t interval by
    the delta method: R ± t(n-1) sd(a_i - R b_i) / (sqrt(n) |mean(b)|), paired (a seed's bed is
    in both), so as wide as the seed means' own t intervals at few seeds (a bootstrap of two or
    three seeds is far too narrow); no std (the estimate is not a seed mean).  The estimator of
    a paper that averages its curves over repetitions and then divides, rather than averaging
    per-repetition ratios."""
    a, b = common_seeds(a, b)
    a, b = a[np.isfinite(a)], b[np.isfinite(b)]
    n = int(a.size)
    if n == 0 or float(b.mean()) == 0:
        return Estimate(math.nan, math.nan, n, math.nan, math.nan)
    ratio = float(a.mean() / b.mean())
    if n == 1:
        return Estimate(ratio, math.nan, 1, math.nan, math.nan)
    half = float(interval_half_width(float(np.std(a - ratio * b, ddof=1)), n)) / abs(
        float(b.mean()))
    return Estimate(ratio, math.nan, n, ratio - half, ratio + half)
