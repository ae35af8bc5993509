"""Calibration of the reference against the paper's measured numbers (the fidelity issue).

Each candidate model releases the calibration scenes; every target (a number of
:mod:`intruders.paper`, with its band) is measured per seed and judged by the one interval rule,
:func:`intruders.statistics.verdict`: the seeds' 90 % interval inside the band agrees, wholly
outside disagrees, otherwise inconclusive.  The candidate with most agreeing targets (ties: the
smaller summed miss of its means) is the calibrated reference; the config names it and a test
checks the committed table agrees.

Rotation is not a banded target (the paper's DEM got it only qualitatively, its supplement says):
its statement "both twins clockwise, FarTwin > NearTwin > Single(x0 = 0)" is judged on paired
per-seed differences by the same rule.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from intruders.analysis.claims import rotation_parts
from intruders.figures.tables import markdown_table
from intruders.files import load_dataset
from intruders.paper import (
    NEAR_TWIN_OVER_SINGLE_ROTATION,
    RELATIVE_BAND,
    Stated,
    number,
    shown_in,
)
from intruders.simulate.trajectory import final_values, is_final, settle_time_of
from intruders.statistics import (
    AGREES,
    DISAGREES,
    INCONCLUSIVE,
    NOT_MEASURED,
    Estimate,
    change_from_base,
    combine,
    ratio_of_means,
    seed_estimate,
    verdict,
)

#: the paper's numbers the calibration judges, and the scenes each needs
TARGET_SCENES: dict[str, tuple[str, ...]] = {
    "single_x0_0cm_dx": ("single_x0_0cm",), "single_x0_0cm_dz": ("single_x0_0cm",),
    "single_x0_4cm_dx": ("single_x0_4cm",),
    "single_x0_11.25cm_dx": ("single_x0_11.25cm",), "single_x0_11.25cm_dz": ("single_x0_11.25cm",),
    "cmtwin_dx": ("twins",), "twin_single_dx_ratio": ("twins", "single_x0_4cm"),
    "twins_settle_time": ("twins",), "sink_race_0p2s": ("twins", "single_x0_4cm"),
    "packing_3d_equivalent": ()}
TARGETS: tuple[Stated, ...] = tuple(number(name) for name in TARGET_SCENES)
BY_NAME = {t.name: t for t in TARGETS}
#: the settling signal beside the settle time: the share of its final depth the twins' centre
#: has sunk at this time (s; the paper: nearly all of it by 0.2 s); not a banded target
EARLY_TIME_S = 0.2
EARLY_DEPTH = "twins_dz_fraction_at_0p2s"
#: the time of the sink race (s): the paper's "before 0.2 s, there is little difference"
SINK_RACE_TIME_S = 0.2
#: a target judged as a ratio of seed means (the paper averages its curves over its
#: repetitions, then compares them), not as the mean of per-seed ratios: (numerator, denominator)
RATIO_OF_MEANS = {"twin_single_dx_ratio": ("cmtwin_dx", "single_x0_4cm_dx")}
#: a miss (distance from the paper's number over the band's half-width) counts at most this much
MISS_CAP = 10.0
#: the rotation bodies, their scene and intruder index
ROTATION = {"single_x0_0cm": ("single_x0_0cm", 0), "NearTwin": ("twins", 0),
            "FarTwin": ("twins", 1)}


def _cm_series(run: xr.Dataset, axis: str) -> xr.DataArray:
    """Mass-weighted displacement of the scene's common centre of mass over time (m)."""
    mass = run.mass_kg
    start = (run[f"{axis}0_m"] * mass).sum("intruder") / mass.sum()
    return (run[f"{axis}_m"] * mass).sum("intruder") / mass.sum() - start


def settle_time_s(run: xr.Dataset, fraction: float = 0.9) -> float:
    """First time the common centre of mass has sunk ``fraction`` of its final Δz (s)."""
    return settle_time_of(run.time.values, _cm_series(run, "z").values, fraction)


def packing_3d_equivalent(run: xr.Dataset, model: Any) -> float:
    """The bed's packing as a 3D packing: in 2D, that of a 3D bed of the same weight per unit
    area under the 2D mass convention (phi2d_measured / phi2d_assumed * phi3d_assumed)."""
    measured = float(run.attrs.get("bed_packing_fraction", math.nan))
    if model.dimension == 3:
        return measured
    return measured / model.bed.packing_fraction_2d * model.bed.packing_fraction_3d


def reached(run: xr.Dataset | None, time_s: float) -> bool:
    """A run that ended ok at or after ``time_s`` (its value then is measured, at rest or not)."""
    return (run is not None and run.attrs.get("status") == "ok"
            and float(run.time[-1]) >= time_s - 1e-9)


def _ok(run: xr.Dataset | None) -> bool:
    """A run with final values: ended ok and at rest
    (:func:`intruders.simulate.trajectory.is_final`)."""
    return run is not None and is_final(run)


def seed_values(runs: Mapping[str, xr.Dataset], model: Any) -> dict[str, float]:
    """Every target's and rotation's value for one seed; ``runs`` maps scene -> its run."""
    nan = math.nan
    values = {t.name: nan for t in TARGETS}
    single0, single11 = runs.get("single_x0_0cm"), runs.get("single_x0_11.25cm")
    twins, single4 = runs.get("twins"), runs.get("single_x0_4cm")
    for name, run in (("single_x0_0cm", single0), ("single_x0_11.25cm", single11)):
        if _ok(run):
            final = final_values(run)
            values[f"{name}_dx"], values[f"{name}_dz"] = final["dx"], final["dz"]
    values[EARLY_DEPTH] = nan
    if _ok(single4):
        values["single_x0_4cm_dx"] = final_values(single4)["dx"]
    if reached(twins, SINK_RACE_TIME_S) and reached(single4, SINK_RACE_TIME_S):
        at = {"time": SINK_RACE_TIME_S, "method": "nearest"}
        values["sink_race_0p2s"] = float(_cm_series(twins, "z").sel(**at)
                                         - _cm_series(single4, "z").sel(**at))
    if _ok(twins):
        values["twins_settle_time"] = settle_time_s(twins)
        values["cmtwin_dx"] = float(_cm_series(twins, "x").isel(time=-1))
        sunk = _cm_series(twins, "z")
        final_dz = float(sunk.isel(time=-1))
        if final_dz < 0 and float(twins.time[-1]) >= EARLY_TIME_S:
            values[EARLY_DEPTH] = float(sunk.sel(time=EARLY_TIME_S, method="nearest")) / final_dz
        if _ok(single4):
            single_dx = final_values(single4)["dx"]
            cm_dx = float(_cm_series(twins, "x").isel(time=-1))
            values["twin_single_dx_ratio"] = cm_dx / single_dx if single_dx > 0 else nan
    packings = [packing_3d_equivalent(run, model) for run in runs.values() if run is not None]
    if packings:
        values["packing_3d_equivalent"] = float(np.nanmean(packings))
    for body, (scene, index) in ROTATION.items():
        run = runs.get(scene)
        values[f"dtheta_{body}"] = final_values(run, index)["dtheta"] if _ok(run) else nan
    near, far, single = (values[f"dtheta_{b}"] for b in ("NearTwin", "FarTwin", "single_x0_0cm"))
    values["rotation_order"] = (float(far > near > 0 and near > single)
                                if all(map(math.isfinite, (near, far, single))) else nan)
    return values


def calibration_dataset(runs: Mapping[str, Iterable[str | Path | xr.Dataset]],
                        models: Mapping[str, Any], seeds: list[int]) -> xr.Dataset:
    """Per-seed values of every target in dims (candidate, target, seed), with the paper's.

    ``runs`` maps a candidate model to its run files (any of the calibration scenes), or to
    runs already read (a committed dataset's, :func:`intruders.analysis.aggregate.run_of`).
    """
    candidates = list(runs)
    names = ([t.name for t in TARGETS] + [f"dtheta_{b}" for b in ROTATION]
             + ["rotation_order", EARLY_DEPTH])
    data = np.full((len(candidates), len(names), len(seeds)), np.nan)
    cpu = np.zeros((len(candidates), len(seeds)))
    ran = np.zeros((len(candidates), len(seeds)), dtype=bool)
    status: dict[str, list[str]] = {}
    finals: dict[str, list[int]] = {}
    revisions: dict[str, set[str]] = {}
    for i, candidate in enumerate(candidates):
        by_seed: dict[int, dict[str, xr.Dataset]] = {seed: {} for seed in seeds}
        for path in runs[candidate]:
            run = path if isinstance(path, xr.Dataset) else load_dataset(path)
            seed = int(run.attrs["seed"])
            if seed in by_seed:
                by_seed[seed][str(run.attrs["scene"])] = run
                k = seeds.index(seed)
                cpu[i, k] += float(run.attrs.get("cpu_s", 0.0))
                ran[i, k] = True
                revisions.setdefault(candidate, set()).add(str(run.attrs.get("git_revision", "")))
                tally = finals.setdefault(candidate, [0, 0])
                tally[0] += int(is_final(run))
                tally[1] += 1
                if run.attrs.get("status") != "ok":
                    status.setdefault(candidate, []).append(
                        f"{run.attrs['scene']} seed {seed}: {run.attrs.get('status')}")
        for k, seed in enumerate(seeds):
            values = seed_values(by_seed[seed], models[candidate])
            data[i, :, k] = [values[name] for name in names]
    ds = xr.Dataset(
        {"value": (("candidate", "target", "seed"), data,
                   {"long_name": "measured value per seed (SI: m, s, rad, or 1)"})},
        coords={"candidate": candidates, "target": names, "seed": seeds,
                "paper": ("target", [BY_NAME[n].value if n in BY_NAME else np.nan
                                     for n in names]),
                "band_low": ("target", [BY_NAME[n].band[0] if n in BY_NAME else np.nan
                                        for n in names]),
                "band_high": ("target", [BY_NAME[n].band[1] if n in BY_NAME else np.nan
                                         for n in names]),
                "unit": ("target", [BY_NAME[n].unit if n in BY_NAME else
                                    ("1" if n in ("rotation_order", EARLY_DEPTH) else "rad")
                                    for n in names])})
    ds["mean"] = ds.value.mean("seed")
    ds["std"] = ds.value.std("seed", ddof=1)
    ds["cpu_s"] = (("candidate", "seed"), np.where(ran, cpu, np.nan), {
        "units": "s", "long_name": "CPU time of the seed's runs (NaN: the candidate did not run)"})
    ds["ran"] = (("candidate", "seed"), ran, {
        "long_name": "whether the candidate released at this seed (candidates have own seeds)"})
    for candidate in candidates:
        model = models[candidate]
        ds.attrs[f"{candidate}_dimension"] = model.dimension
        ds.attrs[f"{candidate}_cell_width_m"] = model.container.width_m
        done, made = finals.get(candidate, [0, 0])
        ds.attrs[f"{candidate}_runs_final"] = f"{done} of {made}"
        ds.attrs[f"{candidate}_git_revision"] = "; ".join(sorted(revisions.get(candidate, ())))
        ds.attrs[f"{candidate}_rolling_friction"] = model.contact.rolling_friction
        ds.attrs[f"{candidate}_friction"] = model.contact.friction
        ds.attrs[f"{candidate}_wall_friction"] = model.contact.wall_friction
        ds.attrs[f"{candidate}_mass_factor"] = model.intruder_mass_kg(1.0)
        ds.attrs[f"{candidate}_youngs_modulus_Pa"] = model.contact.youngs_modulus_Pa
        ds.attrs[f"{candidate}_time_step_s"] = model.time_step_s
        ds.attrs[f"{candidate}_runs_not_ok"] = "; ".join(status.get(candidate, [])) or "none"
    ds.attrs["tolerance"] = RELATIVE_BAND
    return ds


def _seeds(ds: xr.Dataset, candidate: str, target: str) -> np.ndarray:
    """A target's per-seed values (none: a table made before the target was judged)."""
    if target not in ds.target.values:
        return np.full(ds.sizes["seed"], np.nan)
    return ds.value.sel(candidate=candidate, target=target).values


def target_estimate(ds: xr.Dataset, candidate: str, target: str) -> Estimate:
    """A target's estimate for a candidate: its seed mean with the 90 % t interval, or for a
    :data:`RATIO_OF_MEANS` target the ratio of the seed means with its paired t (delta method)
    interval (a table made before a part was kept falls back to the per-seed values)."""
    if target in RATIO_OF_MEANS and all(p in ds.target.values for p in RATIO_OF_MEANS[target]):
        top, bottom = RATIO_OF_MEANS[target]
        return ratio_of_means(_seeds(ds, candidate, top), _seeds(ds, candidate, bottom))
    return seed_estimate(_seeds(ds, candidate, target))


def verdicts(ds: xr.Dataset, candidate: str) -> dict[str, str]:
    """Each target's verdict for a candidate: its interval against the paper's band."""
    return {t.name: verdict(target_estimate(ds, candidate, t.name), t.band) for t in TARGETS}


def rotation_verdict(ds: xr.Dataset, candidate: str) -> str:
    """The rotation statement for a candidate: :func:`rotation_parts`, combined."""
    near, far, single = (_seeds(ds, candidate, f"dtheta_{b}")
                         for b in ("NearTwin", "FarTwin", "single_x0_0cm"))
    return combine(rotation_parts(near, far, single))


def score(ds: xr.Dataset, candidate: str) -> tuple[int, int, float]:
    """(targets agreeing, disagreeing, summed miss of the means over what each band allows; a
    target not measured misses by MISS_CAP)."""
    judged = verdicts(ds, candidate)
    miss = 0.0
    for t in TARGETS:
        mean = target_estimate(ds, candidate, t.name).mean
        miss += min(abs(mean - t.value) / t.allowed, MISS_CAP) if math.isfinite(mean) else MISS_CAP
    return (sum(v == AGREES for v in judged.values()),
            sum(v == DISAGREES for v in judged.values()), miss)


#: what a paired comparison reports: every banded target but the bed's packing (the beds are
#: shared), the rotations and the early-depth signal
PAIRED_QUANTITIES = (tuple(t.name for t in TARGETS if t.name != "packing_3d_equivalent")
                     + tuple(f"dtheta_{b}" for b in ROTATION) + (EARLY_DEPTH,))
PAIRED_WORD = {AGREES: "same", DISAGREES: "**changes**", INCONCLUSIVE: "inconclusive",
               NOT_MEASURED: "not measured"}


def paired_changes(ds: xr.Dataset, candidate: str, base: str
                   ) -> list[tuple[str, Estimate, float, str]]:
    """(quantity, per-seed change candidate − base on the shared beds, the band, the verdict)
    for each :data:`PAIRED_QUANTITIES` either measured: the one rule of
    :func:`intruders.statistics.change_from_base` (the band, fixed before the data: ± the base's
    seed std; **same** inside it, **changes** wholly outside)."""
    rows = []
    for name in PAIRED_QUANTITIES:
        mine, theirs = _seeds(ds, candidate, name), _seeds(ds, base, name)
        change, band, judged = change_from_base(mine, theirs, paired=True)
        if change.n:
            rows.append((name, change, band, judged))
    return rows


def best_candidate(ds: xr.Dataset) -> str:
    """The candidate with most agreeing targets; ties (with few seeds, most are: inconclusive
    agrees with nothing) go to the smaller summed miss of the means, as before the intervals."""
    scores = {str(c): score(ds, str(c)) for c in ds.candidate.values}
    return max(scores, key=lambda c: (scores[c][0], -scores[c][2]))


MARK = {AGREES: " ✓", DISAGREES: " ✗", INCONCLUSIVE: " ?", NOT_MEASURED: ""}


def display_unit(name: str) -> tuple[float, str, int]:
    """(scale, unit shown, digits) of a target or paired quantity (:func:`intruders.paper.shown_in`;
    angles in rad), the packing to three digits."""
    unit = BY_NAME[name].unit if name in BY_NAME else "1" if name == EARLY_DEPTH else "rad"
    return (*shown_in(unit), 3 if name == "packing_3d_equivalent" else 2)


def _fmt(target: str, mean: float, std: float) -> str:
    if not math.isfinite(mean):
        return "not measured"
    scale, shown, digits = display_unit(target)
    spread = f" ± {std * scale:.{digits}f}" if math.isfinite(std) else ""
    return f"{mean * scale:.{digits}f}{spread} {shown}".rstrip()


def _cell(ds: xr.Dataset, candidate: str, target: Stated) -> str:
    """Mean ± seed std [90 % interval] and the verdict's mark."""
    estimate = target_estimate(ds, candidate, target.name)
    if estimate.n == 0:
        return "not measured"
    scale, _, digits = display_unit(target.name)
    interval = (f" [{estimate.low * scale:.{digits}f}, {estimate.high * scale:.{digits}f}]"
                if estimate.has_interval else "")
    return (_fmt(target.name, estimate.mean, estimate.std) + interval
            + MARK[verdict(estimate, target.band)])


def summary_markdown(ds: xr.Dataset, chosen: str) -> str:
    """Targets against candidates, with intervals and verdicts, the score and the rotation."""
    candidates = [str(c) for c in ds.candidate.values]
    lines = ["# Calibration of the reference against the paper", "",
             "Mean ± seed std (ddof 1) [90 % t interval] over each candidate's own seeds "
             "(listed below), of final values: at rest or at the floor; a run capped while "
             "still moving has none, so its targets are not measured.  ✓ the whole "
             "interval lies inside the paper's band (±30 % unless the paper gives one), ✗ wholly "
             "outside, ? inconclusive (the interval straddles an edge of the band, or one seed).  "
             f"Chosen reference: `{chosen}`; the best by targets agreeing: "
             f"`{best_candidate(ds)}`.  The ratio CMTwin / Single(4 cm) is the ratio of the seed "
             "means [its paired 90 % t interval, delta method], the paper's estimator (it "
             "averages curves over its repetitions), not the mean of per-seed ratios (the "
             "table's rule until 2026-12-25).  The sink race is read at "
             f"{SINK_RACE_TIME_S:g} s on every ok run, at rest or not.", ""]
    named = [f"`{c}`" for c in candidates]
    rows = [[target.description, target.text(), target.provenance,
             *(_cell(ds, c, target) for c in candidates)] for target in TARGETS]
    scores = {c: score(ds, c) for c in candidates}
    rows.append(["agrees / disagrees", "", "", *(
        f"{scores[c][0]}/{len(TARGETS)} / {scores[c][1]} (miss {scores[c][2]:.1f})"
        for c in candidates)])
    lines += markdown_table(["target", "paper", "source", *named], rows)
    lines += ["", "## Rotation (final Δθ, rad, clockwise +; the paper: both twins clockwise, "
              "FarTwin > NearTwin > Single(x0 = 0))", ""]
    rows = []
    for body in ROTATION:
        cells = []
        for c in candidates:
            seeds = ds.value.sel(candidate=c, target=f"dtheta_{body}").values
            cells.append(", ".join(f"{v:+.2f}" if math.isfinite(v) else "—" for v in seeds))
        rows.append([f"{body} (per seed)", *cells])
    cells = []
    for c in candidates:
        estimate = seed_estimate(_seeds(ds, c, "dtheta_single_x0_0cm"))
        sense = {AGREES: "clockwise", DISAGREES: "counter-clockwise"}.get(
            verdict(estimate, (0.0, math.inf)), "either sense")
        cells.append(f"{estimate.text(1.0, 'rad')}: {sense}" if estimate.n else "—")
    rows.append(["Single(0)'s sense (its interval against 0; the paper implies clockwise)",
                 *cells])
    cells = []
    for c in candidates:
        order = ds.value.sel(candidate=c, target="rotation_order").values
        measured = order[np.isfinite(order)]
        seeds = f"{int(measured.sum())}/{measured.size} seeds" if measured.size else "—"
        cells.append(f"{seeds}; **{rotation_verdict(ds, c)}**")
    rows.append(["Far > Near > Single(0), Near > 0 (seeds in that order; verdict by paired "
                 "intervals)", *cells])
    cells = []
    for c in candidates:
        near, single = (float(ds["mean"].sel(candidate=c, target=f"dtheta_{b}"))
                        for b in ("NearTwin", "single_x0_0cm"))
        cells.append(f"{near / single:.1f}" if math.isfinite(near / single) and single else "—")
    rows.append(["mean NearTwin / mean Single(0) (source, not the published text: about "
                 f"{NEAR_TWIN_OVER_SINGLE_ROTATION:g})", *cells])
    lines += markdown_table(["body", *named], rows)
    lines += _early_depth_lines(ds, candidates) + _paired_lines(ds, candidates)
    rows = []
    for c in candidates:
        seeds = ", ".join(str(int(s)) for s in ds.seed.values[ds.ran.sel(candidate=c).values])
        rows.append([f"`{c}`", f"{ds.attrs.get(f'{c}_dimension', '')}D",
                     f"{ds.attrs.get(f'{c}_cell_width_m', math.nan):g}", seeds,
                     ds.attrs.get(f"{c}_runs_final", ""),
                     *(f"{ds.attrs.get(f'{c}_{key}', math.nan):g}" for key in (
                         "rolling_friction", "friction", "wall_friction", "mass_factor")),
                     f"{ds.attrs[f'{c}_youngs_modulus_Pa']:.3g}",
                     f"{ds.attrs[f'{c}_time_step_s']:.3g}",
                     f"{float(ds.cpu_s.sel(candidate=c).mean(skipna=True)):.0f}",
                     ds.attrs[f"{c}_runs_not_ok"]])
    lines += ["", *markdown_table(
        ["candidate", "dimension", "cell width (m)", "seeds", "runs with a final",
         "rolling friction", "grain friction", "plate and wall friction", "intruder mass factor",
         "E (Pa)", "step (s)", "CPU s per seed, all its scenes", "runs not ok"], rows)]
    return "\n".join(lines) + "\n"


def _early_depth_lines(ds: xr.Dataset, candidates: list[str]) -> list[str]:
    """The settling signal: the share of the final depth the twins' centre has sunk by 0.2 s."""
    if EARLY_DEPTH not in ds.target.values:
        return []
    cells = [seed_estimate(_seeds(ds, c, EARLY_DEPTH)).text() for c in candidates]
    return ["", f"Settling: the share of its final Δz the twins' centre has sunk at "
            f"{EARLY_TIME_S:g} s, mean ± seed std [90 % t interval] (the paper: nearly all of it; "
            "not a banded target).", "",
            *markdown_table(["", *(f"`{c}`" for c in candidates)],
                            [[f"CMTwin Δz({EARLY_TIME_S:g} s) / final Δz", *cells]])]


def _quantity_text(name: str) -> tuple[str, float, str]:
    """(label, scale, unit shown) of a paired quantity."""
    scale, unit, _ = display_unit(name)
    if name in BY_NAME:
        return BY_NAME[name].description, scale, unit
    if name == EARLY_DEPTH:
        return f"CMTwin Δz({EARLY_TIME_S:g} s) / final Δz", scale, unit
    return f"final Δθ of {name.removeprefix('dtheta_')}", scale, unit


def _paired_lines(ds: xr.Dataset, candidates: list[str]) -> list[str]:
    """Each candidate against the one it shares beds with (``paired_with``), seed by seed."""
    pairs = [(c, str(ds.attrs[f"{c}_paired_with"])) for c in candidates
             if ds.attrs.get(f"{c}_paired_with") in candidates]
    if not pairs:
        return []
    lines = ["", "## Paired on shared beds", "",
             "Per-seed change candidate − base on the seeds where both have a final, mean ± std "
             "[90 % t interval]; the band, fixed before the data, is ± the base's seed std: "
             "**changes** when the interval lies wholly outside it, same when inside, "
             "inconclusive otherwise.", ""]
    rows = []
    for candidate, base in pairs:
        for name, change, band, judged in paired_changes(ds, candidate, base):
            label, scale, unit = _quantity_text(name)
            band_text = (f"± {band * scale:.2f} {unit}".rstrip() if math.isfinite(band)
                         else "— (one seed: none)")
            rows.append([f"`{candidate}`", f"`{base}`", label, change.n,
                         change.text(scale, unit), band_text, PAIRED_WORD[judged]])
    return lines + markdown_table(["candidate", "base", "quantity", "seeds", "change", "band",
                                   "verdict"], rows)
