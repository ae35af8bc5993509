"""Speed against accuracy over a ladder of models, and the choice of a model by data.

Error: for each model, scene and quantity q in (dx, dz, dtheta), the normalised RMSE of the model's
ensemble-mean q(t) against the reference's, over the reference's time span, divided by the largest
|q| of the reference (the paper's supplement), averaged over the scene's intruders; a rung on its
baseline's beds is compared on the seeds both have (:func:`on_shared_seeds`).  Noise floor:
the same measure expected from seed-to-seed scatter alone, sqrt(mean_t(std_ref^2) * 2 / n_seeds)
over the same scale, i.e. what two independent n-seed ensembles of the reference would differ by.
Cost: CPU seconds per release run, measured in the release process itself (``time.process_time``,
LAMMPS runs in-process), beside the ``cpu_time`` of the Snakemake ``benchmark:`` files.  The latter
is sampled by psutil at intervals and stalled at about 15 s for jobs that were shorter (measured
here), so it is kept as a cross-check, not as the cost.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping

import numpy as np
import xarray as xr

from intruders.figures.tables import markdown_table
from intruders.simulate.cf import CONVENTIONS
from intruders.statistics import hold_interp, nrmse, nrmse_interval

QUANTITIES = ("dx", "dz", "dtheta")
VARIABLE = {"dx": "dx_m", "dz": "dz_m", "dtheta": "dtheta_rad"}


def _ensemble(ds: xr.Dataset, scene: str, quantity: str) -> tuple[xr.DataArray, xr.DataArray]:
    sub = ds[VARIABLE[quantity]].sel(scene=scene)
    sub = sub.where(ds.run_status.sel(scene=scene) == "ok")
    n = int((ds.intruder_label.sel(scene=scene) != "").sum())
    sub = sub.isel(intruder=slice(0, n))
    return sub.mean("seed"), sub.std("seed", ddof=1)


def _seed_curves(ds: xr.Dataset, scene: str, quantity: str) -> xr.DataArray:
    """(seed, intruder, time) of a quantity over the scene's intruders, NaN where a run failed."""
    sub = ds[VARIABLE[quantity]].sel(scene=scene)
    sub = sub.where(ds.run_status.sel(scene=scene) == "ok")
    n = int((ds.intruder_label.sel(scene=scene) != "").sum())
    return sub.isel(intruder=slice(0, n)).transpose("seed", "intruder", "time")


def scene_error(model_ds: xr.Dataset, reference_ds: xr.Dataset, scene: str,
                quantity: str) -> tuple[float, float]:
    """(nRMSE of the model against the reference, noise floor) for one scene and quantity."""
    ref_mean, ref_std = _ensemble(reference_ds, scene, quantity)
    mod_mean, _ = _ensemble(model_ds, scene, quantity)
    time = ref_mean.time.values
    ref = ref_mean.values
    mod = hold_interp(mod_mean.values, mod_mean.time.values, time)
    n_seeds = int((reference_ds.run_status.sel(scene=scene) == "ok").sum())
    if not (model_ds.run_status.sel(scene=scene) == "ok").any():
        return float("nan"), float("nan")  # every run failed: no error, the status says why
    floors = []
    for k in range(ref.shape[0]):
        scale = np.nanmax(np.abs(ref[k]))
        if np.isfinite(scale) and scale != 0:
            floors.append(np.sqrt(np.nanmean(ref_std.values[k] ** 2) * 2 / max(n_seeds, 1))
                          / scale)
    if not floors:
        return float("nan"), float("nan")
    return nrmse(mod, ref), float(np.mean(floors))


def on_shared_seeds(model_ds: xr.Dataset, base_ds: xr.Dataset) -> tuple[xr.Dataset, xr.Dataset]:
    """Both datasets on the seeds they both have, in the base's order: a rung on its base's beds
    is compared bed by bed, so a seed only one of them ran (a base with more seeds, or a rung
    with seeds of its own) would add the beds' scatter to a numerics error, and make a rung look
    worse as its base gains seeds."""
    mine = set(model_ds.seed.values.tolist())
    common = [s for s in base_ds.seed.values.tolist() if s in mine]
    return model_ds.sel(seed=common), base_ds.sel(seed=common)


def scene_error_interval(model_ds: xr.Dataset, reference_ds: xr.Dataset, scene: str,
                         quantity: str, resamples: int = 2000,
                         shared_beds: bool = False) -> tuple[float, float, float]:
    """(nRMSE, bootstrap 90 % low, high) of one scene and quantity; seeds drawn jointly only where
    the model ran on the reference's beds (``shared_beds``: the seeds both have), independently
    otherwise: equal seed numbers on other beds (another cell, other grains, 3D) share nothing."""
    model = _seed_curves(model_ds, scene, quantity)
    reference = _seed_curves(reference_ds, scene, quantity)
    model_seeds = set(model.seed.values)
    common = [s for s in reference.seed.values if s in model_seeds] if shared_beds else []
    if common:  # the same beds first, in the same order; each side's own seeds after them
        model = model.sel(seed=common + [s for s in model.seed.values if s not in common])
        reference = reference.sel(seed=common + [s for s in reference.seed.values
                                                 if s not in common])
    return nrmse_interval(model.values, model.time.values, reference.values,
                          reference.time.values, False, resamples, shared=len(common))


def speed_accuracy_table(datasets: Mapping[str, xr.Dataset], reference: str,
                         scenes: Iterable[str], beds: Mapping[str, str] | None = None,
                         baselines: Mapping[str, str] | None = None) -> xr.Dataset:
    """Error (model, scene, quantity), noise floor (scene, quantity) and cost (model); ``beds``
    (model -> the model whose beds it releases on) says which rungs share their baseline's beds,
    so that only their error intervals are paired by seed (none, where it is not given).

    ``baselines`` (rung -> model): what a rung is measured against where not the reference,
    i.e. the reference's numerics at the rung's intruder (:meth:`LadderSection.baseline_of`);
    its error, speed-up and steps ratio are then against that model."""
    beds = dict(beds or {})
    base_of = {name: (baselines or {}).get(name, reference) for name in datasets}
    scenes = list(scenes)
    models = list(datasets)
    error = np.full((len(models), len(scenes), len(QUANTITIES)), np.nan)
    floor = np.full((len(scenes), len(QUANTITIES)), np.nan)
    cost = np.full(len(models), np.nan)
    bench_cost = np.full(len(models), np.nan)
    particles = np.full(len(models), np.nan)
    steps = np.full(len(models), np.nan)
    per_step = np.full((len(models), 2), np.nan)
    ok_fraction = np.full(len(models), np.nan)
    # each rung beside its baseline, on the seeds both have where they share beds
    compared = {name: _compared(datasets[name], datasets[base_of[name]],
                                _shares_beds(name, base_of[name], beds)) for name in models}
    for i, name in enumerate(models):
        ds = datasets[name]
        ok_fraction[i] = float((ds.run_status.sel(scene=scenes) == "ok").mean())
        cost[i] = float(np.nanmean(ds["run_cpu_s"].sel(scene=scenes).values))
        if "run_benchmark_cpu_s" in ds:
            bench_cost[i] = float(np.nanmean(ds["run_benchmark_cpu_s"].sel(scene=scenes).values))
        particles[i] = float(np.nanmean(ds["run_particles"].sel(scene=scenes).values))
        run_steps = ds["run_steps"].sel(scene=scenes).values.astype(float)
        steps[i] = float(np.nanmean(run_steps))
        with np.errstate(divide="ignore", invalid="ignore"):
            ms = 1e3 * ds["run_cpu_s"].sel(scene=scenes).values / run_steps
        if np.isfinite(ms).any():
            per_step[i] = np.nanmin(ms), np.nanmax(ms)
        mine, base_ds = compared[name]
        for j, scene in enumerate(scenes):
            for q, quantity in enumerate(QUANTITIES):
                error[i, j, q] = scene_error(mine, base_ds, scene, quantity)[0]
    for j, scene in enumerate(scenes):
        for q, quantity in enumerate(QUANTITIES):
            floor[j, q] = scene_error(datasets[reference], datasets[reference], scene,
                                      quantity)[1]
    table = xr.Dataset(
        {
            "nrmse": (("model", "scene", "quantity"), error,
                      {"units": "1", "long_name": "normalised RMSE of the ensemble mean "
                       "against the reference"}),
            "noise_floor": (("scene", "quantity"), floor,
                            {"units": "1",
                             "long_name": "nRMSE expected from seed-to-seed scatter alone"}),
            "cpu_s_per_run": ("model", cost, {"units": "s", "long_name": "CPU s per release"}),
            "benchmark_cpu_s_per_run": ("model", bench_cost, {
                "units": "s", "long_name": "CPU s per release job, Snakemake benchmark"}),
            "particles": ("model", particles, {"units": "1",
                                               "long_name": "mean particle count of a run"}),
            "steps_per_run": ("model", steps, {"units": "1",
                                               "long_name": "mean time steps of a release"}),
            "cpu_ms_per_step_low": ("model", per_step[:, 0], {
                "units": "ms", "long_name": "least CPU per step among its runs"}),
            "cpu_ms_per_step_high": ("model", per_step[:, 1], {
                "units": "ms", "long_name": "most CPU per step among its runs"}),
            "ok_fraction": ("model", ok_fraction, {"units": "1",
                                                   "long_name": "share of runs that ended ok"}),
            "baseline": ("model", [base_of[m] for m in models], {
                "long_name": "the model it is measured against: the reference, or the "
                             "reference's numerics at its intruder"}),
        },
        coords={"model": ("model", models, {"long_name": "rung of the ladder (a model)"}),
                "scene": ("scene", scenes, {"long_name": "ladder scene"}),
                "quantity": ("quantity", list(QUANTITIES),
                             {"long_name": "compared displacement: dx, dz or dtheta"})},
        attrs={"reference": reference, "Conventions": CONVENTIONS},
    )
    worst = table.nrmse.sel(quantity=["dx", "dz"]).max(["scene", "quantity"])
    table["error"] = worst.assign_attrs(units="1",
                                        long_name="worst nRMSE over the ladder scenes, dx and dz")
    low, high = np.full(len(models), np.nan), np.full(len(models), np.nan)
    for i, name in enumerate(models):
        base = base_of[name]
        if name == base:
            continue
        mine, base_ds = compared[name]
        _, low[i], high[i] = worst_error(mine, base_ds, scenes, _shares_beds(name, base, beds),
                                         table.nrmse.sel(model=name, quantity=["dx", "dz"]).values)
    table["error_low"] = ("model", low, {"units": "1", "long_name": "90 % bootstrap low of the "
                                         "worst nRMSE (seeds resampled; the scene and quantity "
                                         "that set it)"})
    table["error_high"] = ("model", high, {"units": "1",
                                           "long_name": "90 % bootstrap high of the worst nRMSE"})
    against = xr.DataArray([base_of[m] for m in models], dims="model")
    speedup = table.cpu_s_per_run.sel(model=against).values / table.cpu_s_per_run
    table["speedup"] = speedup.assign_attrs(units="1",
                                            long_name="baseline CPU per run / model CPU per run")
    # CPU per run is what the runs cost under the load they ran beside (on two shared cores the
    # same bed's step cost 3.6-8 ms); the steps ratio is the part of the gain no load changes
    step_ratio = table.steps_per_run.sel(model=against).values / table.steps_per_run
    table["step_speedup"] = step_ratio.assign_attrs(
        units="1",
        long_name="baseline steps per run / model steps per run (independent of the load)")
    return table


def _compared(model_ds: xr.Dataset, base_ds: xr.Dataset, shared_beds: bool
              ) -> tuple[xr.Dataset, xr.Dataset]:
    """A rung and its baseline as compared: on the seeds both have where they share beds."""
    return on_shared_seeds(model_ds, base_ds) if shared_beds else (model_ds, base_ds)


def _shares_beds(name: str, base: str, beds: Mapping[str, str]) -> bool:
    """Whether a rung releases on its base's beds (``beds``: model -> whose beds it uses)."""
    return name in beds and beds.get(name) == beds.get(base)


def pareto_front(cost: np.ndarray, error: np.ndarray) -> list[int]:
    """Indices of the models no other model beats on both cost and error, cheapest first."""
    order = np.argsort(cost)
    front, best = [], np.inf
    for i in order:
        if np.isfinite(error[i]) and error[i] < best:
            front.append(int(i))
            best = error[i]
    return front


def select_model(table: xr.Dataset, tolerance: float,
                 scene: str | None = None) -> tuple[str | None, str]:
    """The cheapest model whose error is within ``tolerance`` by its interval, and why.

    Decided by the interval, not the point (set before any data): a model qualifies when the
    upper bound of its 90 % bootstrap interval of the worst nRMSE (``error_high``) is within
    the tolerance; where the point is within it but the interval reaches past it, the data
    cannot decide, and if no model qualifies the answer is (None, "inconclusive: ...").  A table
    without intervals (older ones) can decide nothing: (None, "inconclusive").  With a scene of
    the ladder, that scene's own worst nRMSE on dx and dz is the point; the interval is the
    model's overall one (no narrower per scene).  Models with failed runs never qualify, nor
    rungs measured against another baseline than the reference (another intruder: they measure
    numerics, but are not the reference's physics).
    """
    if scene is not None and scene in table.scene.values:
        errors = table.nrmse.sel(scene=scene, quantity=["dx", "dz"]).max("quantity")
        basis = f"its nRMSE on dx and dz for scene {scene}"
    else:
        errors = table.error
        basis = "its worst nRMSE on dx and dz over the ladder scenes"
    if "error_high" not in table:
        return None, (f"inconclusive: the table holds no interval of {basis}, and a point "
                      "estimate against the tolerance decides nothing (re-run the ladder)")
    reference = table.attrs.get("reference")
    physics = [m for m in table.model.values
               if "baseline" not in table or str(table.baseline.sel(model=m).item()) == reference]
    ranked = sorted(physics, key=lambda m: float(table.cpu_s_per_run.sel(model=m)))
    undecided = []
    for name in ranked:
        err = float(errors.sel(model=name))
        high = max(err, float(table.error_high.sel(model=name)))
        if "ok_fraction" in table and float(table.ok_fraction.sel(model=name)) < 1.0:
            continue  # a model some of whose runs failed does not qualify, whatever its error
        cost = float(table.cpu_s_per_run.sel(model=name))
        if str(name) == reference:
            if undecided:
                break  # a cheaper rung might do: the data cannot say
            return str(name), (f"no model cheaper than the reference qualifies ({basis}: its "
                               f"interval's upper bound above {tolerance:g} for all); the "
                               f"reference itself ({cost:.0f} CPU s per run)")
        if high <= tolerance:
            return str(name), (f"cheapest model ({cost:.0f} CPU s per run) with {basis} = "
                               f"{err:.3f}, 90 % upper bound {high:.3f} <= tolerance "
                               f"{tolerance:g}")
        if err <= tolerance:
            undecided.append(f"{name} ({err:.3f}, upper bound {high:.3f})")
    if undecided:
        return None, (f"inconclusive: within {tolerance:g} by the point but not by the interval: "
                      + ", ".join(undecided) + "; more seeds decide")
    others = [m for m in ranked if str(m) != reference]
    if not others:
        return None, f"no rung of the reference's physics ({reference}) beside it is measured"
    best = str(min(others, key=lambda m: float(errors.sel(model=m))))
    return None, (f"no model has {basis} within {tolerance:g}; the most accurate is {best} "
                  f"({float(errors.sel(model=best)):.3f})")


def select_model_for_scenes(table: xr.Dataset, tolerance: float, stopped: Iterable[str] = (),
                            scene: str | None = None) -> tuple[str | None, str]:
    """:func:`select_model` among the rungs that hold every scene asked of them: ``stopped``
    names rungs that a run of one of those scenes stopped on a guard (classified not ``ok``,
    e.g. ``overlap``).  The ladder measures its own scenes only; a softer rung that qualifies
    there may still overlap past the guard in a heavier scene (a drop), and then the next
    qualified rung is the one that can run them all.  ``scene``: as :func:`select_model`'s."""
    stopped = {str(m) for m in stopped} - {str(table.attrs.get("reference"))}
    keep = [m for m in table.model.values if str(m) not in stopped]
    pick, why = select_model(table.sel(model=keep), tolerance, scene)
    if stopped:
        why += f" (not {', '.join(sorted(stopped))}: a scene asked of it stopped on a guard)"
    return pick, why


def baseline_choices(table: xr.Dataset, tolerance: float) -> dict[str, tuple[str | None, str]]:
    """For each baseline other than the reference (the reference's numerics at another
    intruder), :func:`select_model` among the rungs measured against it: which numerics that
    intruder may run at.  Not the ladder's choice (that is of the reference's physics), but what
    a calibration of the intruder on the ladder's numerics needs to know."""
    if "baseline" not in table:
        return {}
    reference = table.attrs.get("reference")
    bases = sorted({str(b) for b in table.baseline.values} - {reference})
    out = {}
    for base in bases:
        members = [m for m in table.model.values
                   if str(m) == base or str(table.baseline.sel(model=m).item()) == base]
        sub = table.sel(model=members)
        sub["baseline"] = ("model", [base] * len(members))
        sub.attrs = {**table.attrs, "reference": base}
        out[base] = select_model(sub, tolerance)
    return out


def _interval(row: xr.Dataset) -> str:
    """" [low, high]" of a model's worst nRMSE where the table has it, else nothing."""
    if "error_low" not in row or not np.isfinite(float(row.error_low)):
        return ""
    return f" [{float(row.error_low):.3f}, {float(row.error_high):.3f}]"


CONVERGED, NOT_CONVERGED, UNDECIDED = "converged", "not converged", "inconclusive"


def convergence_verdict(low: float, high: float, tolerance: float) -> str:
    """The reference's convergence in one knob, from the changed rung's 90 % interval of its
    worst nRMSE: converged when the whole interval is within ``tolerance`` (the ladder's, set
    before the runs), not converged when wholly beyond it, inconclusive otherwise."""
    if not (np.isfinite(low) and np.isfinite(high)):
        return UNDECIDED
    if high <= tolerance:
        return CONVERGED
    return NOT_CONVERGED if low > tolerance else UNDECIDED


def scene_errors(model_ds: xr.Dataset, base_ds: xr.Dataset, scenes: Iterable[str]) -> np.ndarray:
    """(scene, dx / dz) nRMSE of a model against a base (:func:`scene_error`)."""
    return np.array([[scene_error(model_ds, base_ds, scene, q)[0] for q in ("dx", "dz")]
                     for scene in scenes]).reshape(-1, 2)


def worst_error(model_ds: xr.Dataset, base_ds: xr.Dataset, scenes: Iterable[str],
                shared_beds: bool, errors: np.ndarray | None = None
                ) -> tuple[float, float, float]:
    """(worst nRMSE over the scenes on dx and dz, its 90 % bootstrap low, high) of a model against
    a base: the interval is that of the scene and quantity that set the worst, seeds paired
    where the two share beds (:func:`scene_error_interval`); ``errors``: the
    :func:`scene_errors` where the caller has them."""
    scenes = list(scenes)
    errors = scene_errors(model_ds, base_ds, scenes) if errors is None else errors
    if not np.isfinite(errors).any():
        return (float("nan"),) * 3
    j, q = np.unravel_index(int(np.nanargmax(errors)), errors.shape)
    _, low, high = scene_error_interval(model_ds, base_ds, scenes[j], ("dx", "dz")[q],
                                        shared_beds=shared_beds)
    return float(errors[j, q]), low, high


def convergence_table(datasets: Mapping[str, xr.Dataset], scenes: Iterable[str],
                      beds: Mapping[str, str], convergence: Iterable[str],
                      tolerance: float) -> xr.Dataset:
    """Each convergence rung against the rung whose beds it releases on (its base: the reference,
    or another rung, such as the narrow cell when the reference is the whole cell), paired by
    seed: the worst nRMSE (dx, dz), its interval and the verdict (:func:`convergence_verdict`)."""
    scenes, convergence = list(scenes), list(convergence)
    base = [beds[name] for name in convergence]
    pairs = [on_shared_seeds(datasets[name], datasets[b])
             for name, b in zip(convergence, base, strict=True)]
    per_scene = np.array([scene_errors(mine, theirs, scenes) for mine, theirs in pairs]
                         ).reshape(len(convergence), len(scenes), 2)
    rows = [worst_error(mine, theirs, scenes, True, errors)
            for (mine, theirs), errors in zip(pairs, per_scene, strict=True)]
    return xr.Dataset({
        "against": ("rung", base, {"long_name": "the rung whose beds it shares (its base)"}),
        "worst_nrmse": ("rung", [r[0] for r in rows], {"long_name": "worst nRMSE against the "
                                                       "base, dx and dz over the scenes"}),
        "worst_low": ("rung", [r[1] for r in rows], {"long_name": "its 90 % bootstrap low"}),
        "worst_high": ("rung", [r[2] for r in rows], {"long_name": "its 90 % bootstrap high"}),
        "nrmse": (("rung", "scene", "quantity"), per_scene,
                  {"long_name": "nRMSE against the base per scene"}),
        "verdict": ("rung", [convergence_verdict(r[1], r[2], tolerance) for r in rows]),
    }, coords={"rung": convergence, "scene": scenes, "quantity": ["dx", "dz"]})


def convergence_markdown(convergence: xr.Dataset, reference: str, tolerance: float,
                         descriptions: Mapping[str, str]) -> list[str]:
    """The report's convergence section: each rung that changes one numerical knob of its base
    (the rung whose beds it shares), paired, with its verdict."""
    if not convergence.sizes.get("rung"):
        return []
    lines = ["", "## Convergence in the numerical knobs", "",
             "Each rung is its base (the rung whose beds it releases on) with one numerical knob "
             "changed, its seeds paired with the base's in the bootstrap.  Verdict on its worst "
             f"nRMSE against the base (dx, dz, over the ladder's scenes) against the ladder's "
             f"tolerance {tolerance:g}: **{CONVERGED}** when the whole 90 % interval lies within "
             f"it, **{NOT_CONVERGED}** when wholly beyond, {UNDECIDED} otherwise.  Where the base "
             f"is not the reference (`{reference}`), the verdict is the base's convergence; it "
             "speaks for the reference as far as the two share grains, contacts and step (the "
             "descriptions say what differs).", ""]
    rows = []
    for name in convergence.rung.values:
        row = convergence.sel(rung=name)
        scenes = ", ".join(f"{s}: {float(row.nrmse.sel(scene=s, quantity='dx')):.3f} / "
                           f"{float(row.nrmse.sel(scene=s, quantity='dz')):.3f}"
                           for s in convergence.scene.values)
        rows.append([name, row.against.values, descriptions.get(str(name), ""),
                     f"{float(row.worst_nrmse):.3f} [{float(row.worst_low):.3f}, "
                     f"{float(row.worst_high):.3f}]", scenes, f"**{row.verdict.values}**"])
    return lines + markdown_table(["rung", "against", "physics and numerics",
                                   "worst nRMSE [90 % interval]", "per scene dx / dz", "verdict"],
                                  rows)
