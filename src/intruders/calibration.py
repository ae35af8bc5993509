"""Calibration of the reference against the paper's measured numbers (the fidelity issue).

Each candidate model releases the calibration scenes; every target is measured per seed and
compared with the paper's number: within ±30 % (:data:`TOLERANCE`), or within an absolute band
where the paper gives a band ("barely any Δx": 1 cm; packing 0.65 ± 0.01).  The candidate that
meets most targets (ties: the smaller summed relative miss) is the calibrated reference; the
config names it and a test checks the committed table agrees.

Rotation is not a ±30 % target (the paper's DEM got it only qualitatively, its supplement says):
its statement "both twins clockwise, FarTwin > NearTwin > Single(x0 = 0)" is checked seed by seed.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from intruders.files import load_dataset, write_text

#: relative tolerance of a target (the fidelity issue's ±30 %)
TOLERANCE = 0.30
#: what "barely any Δx" allows, m (the claims report's threshold)
BARELY_M = 0.01
#: the 3D packing the 2D mass convention stands for (intruders.models.Bed.packing_fraction_3d)
PACKING_3D = 0.65


@dataclass(frozen=True)
class Target:
    """One number the paper measured: what it is, its value, how close counts as met."""

    name: str
    description: str
    paper: float
    unit: str
    #: absolute band (None: ±TOLERANCE relative)
    band: float | None = None
    #: scenes it needs
    scenes: tuple[str, ...] = ()

    @property
    def allowed(self) -> float:
        """How far from the paper's number still counts as met."""
        return self.band if self.band is not None else TOLERANCE * abs(self.paper)

    def met(self, value: float) -> bool | None:
        """Whether a value meets the target (None when it was not measured)."""
        if not math.isfinite(value):
            return None
        return abs(value - self.paper) <= self.allowed

    def miss(self, value: float) -> float:
        """How far a value is from the paper's, in units of what is allowed (<= 1: met)."""
        return abs(value - self.paper) / self.allowed if math.isfinite(value) else math.inf


TARGETS: tuple[Target, ...] = (
    Target("single_x0_0cm_dx", "Single x0 = 0: final Δx", 0.05, "m",
           scenes=("single_x0_0cm",)),
    Target("single_x0_0cm_dz", "Single x0 = 0: final Δz", -0.14, "m",
           scenes=("single_x0_0cm",)),
    Target("single_x0_11.25cm_dx", "Single x0 = 11.25 cm: final Δx (barely any: ±1 cm)", 0.0, "m",
           band=BARELY_M, scenes=("single_x0_11.25cm",)),
    Target("single_x0_11.25cm_dz", "Single x0 = 11.25 cm: final Δz", -0.15, "m",
           scenes=("single_x0_11.25cm",)),
    Target("twin_single_dx_ratio", "CMTwin final Δx / Single(x0 = 4 cm) final Δx", 6.0, "1",
           scenes=("twins", "single_x0_4cm")),
    Target("twins_settle_time", "twins stop sinking: time CMTwin reaches 90 % of its final Δz",
           0.2, "s", scenes=("twins",)),
    Target("packing_3d_equivalent", "bed packing (2D: the 3D packing of equal weight per area)",
           PACKING_3D, "1", band=0.01),
)
BY_NAME = {t.name: t for t in TARGETS}
#: the rotation bodies, their scene and intruder index
ROTATION = {"single_x0_0cm": ("single_x0_0cm", 0), "NearTwin": ("twins", 0),
            "FarTwin": ("twins", 1)}


def final_values(run: xr.Dataset, intruder: int = 0) -> dict[str, float]:
    """Final Δx, Δz (m) and Δθ (rad) of one intruder of a run: its last sample against its
    release (NaN unless the run ended ``ok``)."""
    if not _ok(run):
        return {"dx": math.nan, "dz": math.nan, "dtheta": math.nan}
    last, first = run.isel(intruder=intruder, time=-1), run.isel(intruder=intruder, time=0)
    return {"dx": float(last.x_m - run.x0_m.isel(intruder=intruder)),
            "dz": float(last.z_m - run.z0_m.isel(intruder=intruder)),
            "dtheta": float(last.theta_rad - first.theta_rad)}


def _cm_series(run: xr.Dataset, axis: str) -> xr.DataArray:
    """Mass-weighted displacement of the scene's common centre of mass over time (m)."""
    mass = run.mass_kg
    start = (run[f"{axis}0_m"] * mass).sum("intruder") / mass.sum()
    return (run[f"{axis}_m"] * mass).sum("intruder") / mass.sum() - start


def settle_time_s(run: xr.Dataset, fraction: float = 0.9) -> float:
    """First time the common centre of mass has sunk ``fraction`` of its final Δz (s)."""
    dz = _cm_series(run, "z")
    final = float(dz.isel(time=-1))
    if final >= 0:
        return math.nan
    reached = np.nonzero(dz.values <= fraction * final)[0]
    return float(run.time.values[reached[0]])


def packing_3d_equivalent(run: xr.Dataset, model: Any) -> float:
    """The bed's packing as a 3D packing: in 2D, that of a 3D bed of the same weight per unit
    area under the 2D mass convention (phi2d_measured / phi2d_assumed * phi3d_assumed)."""
    measured = float(run.attrs.get("bed_packing_fraction", math.nan))
    if model.dimension == 3:
        return measured
    return measured / model.bed.packing_fraction_2d * model.bed.packing_fraction_3d


def _ok(run: xr.Dataset | None) -> bool:
    return run is not None and run.attrs.get("status") == "ok" and run.sizes.get("time", 0) > 0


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
    if _ok(twins):
        values["twins_settle_time"] = settle_time_s(twins)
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


def calibration_dataset(runs: Mapping[str, Iterable[str | Path]], models: Mapping[str, Any],
                        seeds: list[int]) -> xr.Dataset:
    """Per-seed values of every target in dims (candidate, target, seed), with the paper's.

    ``runs`` maps a candidate model to its run files (any of the calibration scenes).
    """
    candidates = list(runs)
    names = [t.name for t in TARGETS] + [f"dtheta_{b}" for b in ROTATION] + ["rotation_order"]
    data = np.full((len(candidates), len(names), len(seeds)), np.nan)
    cpu = np.full((len(candidates), len(seeds)), 0.0)
    status: dict[str, list[str]] = {}
    for i, candidate in enumerate(candidates):
        by_seed: dict[int, dict[str, xr.Dataset]] = {seed: {} for seed in seeds}
        for path in runs[candidate]:
            run = load_dataset(path)
            seed = int(run.attrs["seed"])
            if seed in by_seed:
                by_seed[seed][str(run.attrs["scene"])] = run
                cpu[i, seeds.index(seed)] += float(run.attrs.get("cpu_s", 0.0))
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
                "paper": ("target", [BY_NAME[n].paper if n in BY_NAME else np.nan
                                     for n in names]),
                "unit": ("target", [BY_NAME[n].unit if n in BY_NAME else
                                    ("1" if n == "rotation_order" else "rad") for n in names])})
    ds["mean"] = ds.value.mean("seed")
    ds["std"] = ds.value.std("seed", ddof=1)
    ds["cpu_s"] = (("candidate", "seed"), cpu, {"units": "s",
                                               "long_name": "CPU time of the seed's runs"})
    for candidate in candidates:
        model = models[candidate]
        ds.attrs[f"{candidate}_rolling_friction"] = model.contact.rolling_friction
        ds.attrs[f"{candidate}_friction"] = model.contact.friction
        ds.attrs[f"{candidate}_youngs_modulus_Pa"] = model.contact.youngs_modulus_Pa
        ds.attrs[f"{candidate}_time_step_s"] = model.time_step_s
        ds.attrs[f"{candidate}_runs_not_ok"] = "; ".join(status.get(candidate, [])) or "none"
    ds.attrs["tolerance"] = TOLERANCE
    return ds


def verdicts(ds: xr.Dataset, candidate: str) -> dict[str, bool | None]:
    """Which targets a candidate's seed mean meets (None: not measured)."""
    row = ds["mean"].sel(candidate=candidate)
    return {t.name: t.met(float(row.sel(target=t.name))) for t in TARGETS}


def score(ds: xr.Dataset, candidate: str) -> tuple[int, float]:
    """(targets met, summed miss over measured targets): more met first, then the smaller miss."""
    row = ds["mean"].sel(candidate=candidate)
    met = sum(bool(v) for v in verdicts(ds, candidate).values())
    miss = sum(min(t.miss(float(row.sel(target=t.name))), 10.0) for t in TARGETS)
    return met, miss


def best_candidate(ds: xr.Dataset) -> str:
    """The candidate meeting most targets (ties: the smaller summed miss)."""
    scores = {str(c): score(ds, str(c)) for c in ds.candidate.values}
    return max(scores, key=lambda c: (scores[c][0], -scores[c][1]))


def _fmt(target: str, mean: float, std: float) -> str:
    if not math.isfinite(mean):
        return "not measured"
    unit = BY_NAME[target].unit if target in BY_NAME else "rad"
    scale, shown = (100.0, "cm") if unit == "m" else (1.0, "" if unit == "1" else unit)
    digits = 3 if target == "packing_3d_equivalent" else 2
    spread = f" ± {std * scale:.{digits}f}" if math.isfinite(std) else ""
    return f"{mean * scale:.{digits}f}{spread} {shown}".rstrip()


def summary_markdown(ds: xr.Dataset, chosen: str) -> str:
    """Targets against candidates, with ✓/✗, the score and the rotation check."""
    candidates = [str(c) for c in ds.candidate.values]
    lines = ["# Calibration of the reference against the paper", "",
             f"Mean ± seed std over seeds {list(map(int, ds.seed.values))} (final values: last "
             f"sample); ✓ within ±{TOLERANCE:.0%} of the paper's number or its band.  Chosen "
             f"reference: `{chosen}`; the best by targets met: `{best_candidate(ds)}`.", "",
             "| target | paper | " + " | ".join(f"`{c}`" for c in candidates) + " |",
             "| --- | --- |" + " --- |" * len(candidates)]
    for target in TARGETS:
        band = (f" ± {target.band * (100 if target.unit == 'm' else 1):g}" if target.band
                else f" ± {TOLERANCE:.0%}")
        paper = _fmt(target.name, target.paper, math.nan) + band
        cells = []
        for c in candidates:
            mean = float(ds["mean"].sel(candidate=c, target=target.name))
            std = float(ds["std"].sel(candidate=c, target=target.name))
            mark = {True: " ✓", False: " ✗", None: ""}[target.met(mean)]
            cells.append(_fmt(target.name, mean, std) + mark)
        lines.append(f"| {target.description} | {paper} | " + " | ".join(cells) + " |")
    lines.append("| targets met | | " + " | ".join(
        f"{score(ds, c)[0]}/{len(TARGETS)} (miss {score(ds, c)[1]:.1f})" for c in candidates)
        + " |")
    lines += ["", "## Rotation (final Δθ, rad, clockwise +; the paper: both twins clockwise, "
              "FarTwin > NearTwin > Single(x0 = 0))", "",
              "| body | " + " | ".join(f"`{c}`" for c in candidates) + " |",
              "| --- |" + " --- |" * len(candidates)]
    for body in ROTATION:
        cells = []
        for c in candidates:
            seeds = ds.value.sel(candidate=c, target=f"dtheta_{body}").values
            cells.append(", ".join(f"{v:+.2f}" if math.isfinite(v) else "—" for v in seeds))
        lines.append(f"| {body} (per seed) | " + " | ".join(cells) + " |")
    cells = []
    for c in candidates:
        order = ds.value.sel(candidate=c, target="rotation_order").values
        measured = order[np.isfinite(order)]
        cells.append(f"{int(measured.sum())}/{measured.size} seeds" if measured.size else "—")
    lines.append("| Far > Near > Single(0), Near > 0 | " + " | ".join(cells) + " |")
    cells = []
    for c in candidates:
        near, single = (float(ds["mean"].sel(candidate=c, target=f"dtheta_{b}"))
                        for b in ("NearTwin", "single_x0_0cm"))
        cells.append(f"{near / single:.1f}" if math.isfinite(near / single) and single else "—")
    lines.append("| mean NearTwin / mean Single(0) (paper: about 2) | " + " | ".join(cells)
                 + " |")
    lines += ["", "| candidate | rolling friction | grain friction | E (Pa) | step (s) | CPU s per "
              "seed, all its scenes | runs not ok |", "| --- | --- | --- | --- | --- | --- | --- |"]
    for c in candidates:
        lines.append(f"| `{c}` | {ds.attrs[f'{c}_rolling_friction']:g} | "
                     f"{ds.attrs[f'{c}_friction']:g} | "
                     f"{ds.attrs[f'{c}_youngs_modulus_Pa']:.3g} | "
                     f"{ds.attrs[f'{c}_time_step_s']:.3g} | "
                     f"{float(ds.cpu_s.sel(candidate=c).mean()):.0f} | "
                     f"{ds.attrs[f'{c}_runs_not_ok']} |")
    return "\n".join(lines) + "\n"


def write_calibration_products(study: Any, run_paths: Iterable[str | Path], out: Any) -> xr.Dataset:
    """The dataset (netCDF), the figure (PNG/PDF) and the markdown table of the calibration.

    ``run_paths`` are ``{results}/{model}/runs/{scene}/seed{seed}.nc``: grouped by model.
    """
    from intruders.study_figures import calibration_figure  # noqa: PLC0415
    from intruders.trajectory import write_atomic  # noqa: PLC0415

    section = study.calibration
    runs: dict[str, list[str]] = {c: [] for c in section["candidates"]}
    for path in run_paths:
        runs[Path(path).parts[-4]].append(str(path))
    ds = calibration_dataset(runs, study.models, list(section["seeds"]))
    ds.attrs["chosen"] = section["chosen"]
    write_atomic(ds, out.data)
    calibration_figure(ds, out.png)
    write_text(out.summary, summary_markdown(ds, section["chosen"]))
    return ds
