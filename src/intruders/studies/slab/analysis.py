"""The paper's own geometry: 3D slab rungs against the 2D reference and the paper's numbers.

The question it answers: does a quasi-2D slab of spheres between plates 5.3 cm apart reproduce
what every 2D model misses, a single at x0 = 4 cm that hardly feels the wall, so that CMTwin's Δx
is ~6x that single's?  Config section ``slab_study``: ``models`` (each with its seeds), the
``scenes`` (singles at 0, 4 and 11.25 cm and the twins) and ``reference_2d``, the committed
dataset of the 2D reference whose runs are not repeated here.

Per model and seed: every intruder's final Δx, Δz, Δθ (final means at rest,
:func:`intruders.simulate.trajectory.final_mask`), CMTwin's, the ratio CMTwin / Single(4 cm) paired
per seed (the scenes of one seed share its bed), and when the twins stop sinking.  Each seed mean
carries its 90 % t interval and the paper's numbers their verdict (:mod:`intruders.statistics`).  A
run capped while moving has no final value; the 2D reference's runs end at their cap (its dataset's
last time), most still moving, so its column shows its values at the end, marked, and is never
judged.
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping
from pathlib import Path

import numpy as np
import xarray as xr

from intruders.figures.tables import markdown_table
from intruders.paper import BY_NAME, Stated
from intruders.simulate import cf
from intruders.simulate.trajectory import final_mask, settle_time_of
from intruders.statistics import (
    NEGATIVE,
    POSITIVE,
    Estimate,
    paired_ratio,
    seed_estimate,
    verdict,
)
from intruders.studies.slab.comparison import paired_markdown, unpaired_markdown
from intruders.studies.slab.decision import decision_markdown
from intruders.studies.slab.quantities import (
    CLOCKWISE,
    CM,
    PAPER_OF,
    QUANTITIES,
    SINGLE_X0_M,
    shown,
    unit_of,
)
from intruders.studies.slab.stiffness import stiffness_markdown


def _values(ds: xr.Dataset, scene: str, var: str, index: int | None,
            final_only: bool) -> np.ndarray:
    """Per-seed last values of a scene's variable: finals only (NaN where a run's end is not
    at rest), or whatever the run ended with (the capped 2D reference)."""
    if scene not in ds.scene.values or var not in ds:
        return np.full(ds.sizes["seed"], np.nan)
    keep = final_mask(ds) if final_only else ds.run_status == "ok"
    sub = ds[var].sel(scene=scene).where(keep.sel(scene=scene))
    if index is not None:
        sub = sub.isel(intruder=index)
    return sub.isel(time=-1).values.astype(float)


def seed_table(ds: xr.Dataset, final_only: bool = True) -> dict[str, np.ndarray]:
    """Every quantity per seed (SI) of one model's aggregated dataset."""
    table = {name: _values(ds, scene, var, index, final_only)
             for name, scene, var, index in QUANTITIES}
    single4 = table["single_x0_4cm_dx"]
    table["twin_single_dx_ratio"] = np.where(single4 > 0, table["CMTwin_dx"] / np.where(
        single4 > 0, single4, 1.0), np.nan)
    settle = np.full(ds.sizes["seed"], np.nan)
    if "twins" in ds.scene.values and "cm_dz_m" in ds:
        keep = final_mask(ds) if final_only else ds.run_status == "ok"
        series = ds.cm_dz_m.sel(scene="twins").where(keep.sel(scene="twins"))
        for k in range(ds.sizes["seed"]):
            settle[k] = settle_time_of(ds.time.values, series.isel(seed=k).values)
    table["twins_settle_time"] = settle
    # the paper: NearTwin ends deeper than FarTwin (paired per seed: below zero)
    table["NearTwin_minus_FarTwin_dz"] = table["NearTwin_dz"] - table["FarTwin_dz"]
    return table


def study_dataset(datasets: Mapping[str, xr.Dataset], reference_2d: tuple[str, xr.Dataset]
                  ) -> xr.Dataset:
    """(model, quantity, seed) of every slab model's finals and the 2D reference's values at its
    cap, with the paper's numbers; per-seed values kept so anyone can recompute."""
    names = [q[0] for q in QUANTITIES] + ["twin_single_dx_ratio", "twins_settle_time",
                                          "NearTwin_minus_FarTwin_dz"]
    ref_name, ref_ds = reference_2d
    cap_s = float(np.nanmax(ref_ds.time.values))
    tables = {m: seed_table(ds) for m, ds in datasets.items()}
    tables[ref_name] = seed_table(ref_ds, final_only=False)
    seeds = sorted({int(s) for ds in [*datasets.values(), ref_ds] for s in ds.seed.values})
    models = list(tables)
    value = np.full((len(models), len(names), len(seeds)), np.nan)
    for i, model in enumerate(models):
        source = datasets.get(model, ref_ds)
        for k, seed in enumerate(source.seed.values):
            for j, name in enumerate(names):
                value[i, j, seeds.index(int(seed))] = tables[model][name][k]
    ds = xr.Dataset(
        {"value": (("model", "quantity", "seed"), value,
                   {"long_name": "final value per seed (SI: m, rad, s or 1)"})},
        coords={"model": models, "quantity": names, "seed": seeds,
                "paper": ("quantity", [BY_NAME[PAPER_OF[n]].value if n in PAPER_OF else np.nan
                                       for n in names])},
        attrs={"reference_2d": ref_name, "reference_2d_cap_s": cap_s,
               "comment": f"{ref_name}: values at the end of its runs (capped at {cap_s:.3g} s, "
                          "most still moving), not finals; the slab models' values are finals "
                          "at rest"})
    ds["cell_width_m"] = ("model", [float(np.nanmax(d.run_cell_width_m.values))
                                    if "run_cell_width_m" in d else np.nan
                                    for d in [*datasets.values(), ref_ds]])
    ds["cpu_s"] = ("model", [float(np.nansum(d.run_cpu_s.values)) if "run_cpu_s" in d
                             else np.nan for d in [*datasets.values(), ref_ds]])
    ds["run_final"] = _run_finals(datasets, list(SCENES), seeds, models, ref_name)
    ds["unit"] = ("quantity", [unit_of(n) for n in names])
    in_unit = {"ancillary_variables": "unit", "comment": "each quantity in its own unit (unit)"}
    cf.describe(ds, {
        "model": {"long_name": "model: a slab rung or the 2D reference"},
        "quantity": {"long_name": "quantity of the table (scene or body, and what)"},
        "seed": {"long_name": "seed of the bed's preparation (the replicate)"},
        "scene": {"long_name": "scene: what is released (the intruders and where they start)"},
        "value": in_unit, "paper": {"long_name": "the paper's value, where it states one",
                                    **in_unit},
        "unit": {"long_name": "the quantity's unit (SI; 1: dimensionless)"},
        "cell_width_m": {"units": "m", "long_name": "widest cell the model's runs used"},
        "cpu_s": {"units": "s", "long_name": "CPU seconds of all the model's runs"},
        "run_final": {**cf.FLAG, "flag_meanings": "no_final final"}})
    return cf.as_count(ds, "run_final")


#: the scenes a slab study may run, in its table's order
SCENES = ("twins", "single_x0_4cm", "single_x0_0cm", "single_x0_11.25cm")


def _run_finals(datasets: Mapping[str, xr.Dataset], scenes: list[str], seeds: list[int],
                models: list[str], reference: str) -> xr.DataArray:
    """(model, scene, seed): 1 where the run ended final (at rest or at the floor), 0 where it
    ran but has no final (capped while moving, or failed), NaN where it did not run; the 2D
    reference's runs are not judged for it (NaN)."""
    out = np.full((len(models), len(scenes), len(seeds)), np.nan)
    for i, model in enumerate(models):
        if model == reference:
            continue
        ds = datasets[model]
        final = final_mask(ds)
        for scene in ds.scene.values:
            if str(scene) not in scenes:
                continue
            for seed in ds.seed.values:
                ended = ds.run_end_time_s.sel(scene=scene, seed=seed) if "run_end_time_s" in ds \
                    else ds.run_status.sel(scene=scene, seed=seed)
                ran = bool(np.isfinite(float(ended))) if "run_end_time_s" in ds \
                    else str(ended.values) not in ("", "nan")
                if ran:
                    out[i, scenes.index(str(scene)), seeds.index(int(seed))] = float(
                        bool(final.sel(scene=scene, seed=seed)))
    return xr.DataArray(out, dims=("model", "scene", "seed"),
                        coords={"model": models, "scene": scenes, "seed": seeds},
                        attrs={"long_name": "1: the run ended final (at rest or at the floor); "
                               "0: it ran without a final (capped while moving, or failed); "
                               "NaN: not run"})


def _judge(name: str, estimate: Estimate) -> str:
    if name in PAPER_OF:
        return verdict(estimate, BY_NAME[PAPER_OF[name]].band)
    if name in CLOCKWISE:
        return verdict(estimate, POSITIVE)
    if name.endswith("_dz"):
        return verdict(estimate, NEGATIVE)
    return ""


def summary_markdown(ds: xr.Dataset) -> str:
    """The side-by-side table: paper, the 2D reference (at its cap, unjudged), each slab rung
    (finals at rest, mean ± seed std [90 % interval], verdict against the paper's band)."""
    ref = ds.attrs["reference_2d"]
    models = [str(m) for m in ds.model.values]
    slab = [m for m in models if m != ref]
    cap = f"{ds.attrs['reference_2d_cap_s']:.3g} s"
    header = ["quantity", "paper", f"{ref} (2D, at its {cap} cap)", *slab]
    lines = ["# The paper's geometry in 3D: slab rungs against the 2D reference", "",
             "Finals at rest, mean ± seed std [90 % t interval], per seed in `slab.nc`; the "
             "verdict is the interval against the paper's band (± 30 % unless it gives one; "
             "rotations and depths by their sign).  The 2D reference's runs end at their "
             f"{cap} cap, most still moving: its column is its value there, not judged.", ""]
    table = []
    for name in [str(q) for q in ds.quantity.values]:
        paper: Stated | None = BY_NAME.get(PAPER_OF.get(name, ""))
        stated = {"NearTwin_minus_FarTwin_dz": "NearTwin ends deeper (< 0; main text)"}
        row = [name.replace("_", " "), paper.text() if paper else
               ("clockwise (> 0)" if name in CLOCKWISE else stated.get(name, "")
                or ("no number: the sign only (sinks, < 0)" if name.endswith("_dz") else ""))]
        for model in [ref, *slab]:  # the header's order
            values = ds.value.sel(model=model, quantity=name).values
            est = (paired_ratio(ds.value.sel(model=model, quantity="CMTwin_dx").values,
                                ds.value.sel(model=model, quantity="single_x0_4cm_dx").values)
                   if name == "twin_single_dx_ratio" else seed_estimate(values))
            cell = shown(name, est)
            if model != ref and est.n:
                judged = _judge(name, est)
                # a sign check reads as one: "< 0: agrees" is not a number met
                sign = "" if name in PAPER_OF else "> 0: " if name in CLOCKWISE else "< 0: "
                cell += f" **{sign}{judged}**" if judged else ""
            row.append(cell)
        table.append(row)
    lines += [*markdown_table(header, table), "", "Cell width (m): " + ", ".join(
        f"{m} {float(ds.cell_width_m.sel(model=m)):g}" for m in models),
        "CPU s of the runs: " + ", ".join(
        f"{m} {float(ds.cpu_s.sel(model=m)):.0f}" for m in models), ""]
    committed = [f"{m} ({ds.attrs[f'{m}_committed']})" for m in models
                 if f"{m}_committed" in ds.attrs]
    if committed:
        lines += ["Runs taken from committed datasets (made earlier by the same model: the "
                  "same hashes; the revisions of each rung's runs: `<rung>_git_revision` in "
                  "slab.nc): " + "; ".join(committed) + ".", ""]
    if "run_final" in ds:
        lines += ["Runs with a final (at rest or at the floor) / runs made: " + "; ".join(
            f"{m} " + ", ".join(
                f"{sc} {int(np.nansum(v))}/{int(np.isfinite(v).sum())}"
                for sc in ds.scene.values
                if np.isfinite(v := ds.run_final.sel(model=m, scene=sc).values).any())
            for m in slab) + ".  A run capped while still moving has no final value.", ""]
    lines += paired_markdown(ds)
    lines += stiffness_markdown(ds)
    lines += unpaired_markdown(ds)
    lines += decision_markdown(ds)
    return "\n".join(lines) + ("\n" if lines[-1] else "")


#: the ratio panel's span: an interval reaching past it is drawn to the edge with an arrow, so
#: that a two-seed interval does not squash the rest
RATIO_AXIS = (0.0, 12.0)


def figure(ds: xr.Dataset, path_png: str | Path) -> None:
    """(a) final Δx and (b) final Δz of the singles against x0, each rung's seed mean with its
    90 % interval, the paper's numbers and the 2D reference at its cap (hollow); (c) the twins'
    ratio CMTwin / Single(4 cm) and (d) the twins' settle time, each against the paper's band.
    Points are points: each x0 is its own ensemble, rungs side by side (offset ±0.3 cm)."""
    from intruders.figures.paper_figures import (  # noqa: PLC0415  (figures only)
        foot,
        is_derived,
        plt,
        save,
    )

    ref = ds.attrs["reference_2d"]
    models = [str(m) for m in ds.model.values]
    fig, axes = plt.subplots(2, 2, figsize=(12, 8.4))
    (ax_x, ax_z), (ax_ratio, ax_settle) = axes
    markers = itertools.cycle("osD^vPX")  # as many rungs as the study names
    style_of = {m: (next(markers), f"C{i}") for i, m in enumerate(models)}
    width = 0.6 / max(len(models) - 1, 1)
    for ax, quantity, unit in ((ax_x, "dx", "Δx"), (ax_z, "dz", "Δz")):
        first = True
        for scene, x0 in SINGLE_X0_M.items():
            stated = BY_NAME.get(PAPER_OF.get(f"{scene}_{quantity}", ""))
            if stated is not None:
                derived = is_derived(stated)
                ax.errorbar([x0 * CM], [stated.value * CM], yerr=[stated.allowed * CM],
                            fmt="ks" if derived else "k*", ms=9, mfc="none" if derived else "k",
                            capsize=4, zorder=5,
                            label=("paper (band; square: derived from its words)" if first
                                   else None))
                first = False
        for i, model in enumerate(models):
            marker, color = style_of[model]
            xs, means, errs = [], [], []
            for scene, x0 in SINGLE_X0_M.items():
                est = seed_estimate(ds.value.sel(model=model, quantity=f"{scene}_{quantity}")
                                    .values)
                if est.n:
                    xs.append(x0 * CM + (i - (len(models) - 1) / 2) * width)
                    means.append(est.mean * CM)
                    errs.append((est.mean - est.low) * CM if est.has_interval else 0.0)
            if not xs:  # a rung with no single at rest has no point here
                continue
            label = (f"{model} at its {ds.attrs['reference_2d_cap_s']:.3g} s cap (2D)"
                     if model == ref else model)
            ax.errorbar(xs, means, yerr=errs, fmt=marker, color=color, capsize=3,
                        mfc="none" if model == ref else color, label=label)
        ax.axhline(0.0, color="0.6", lw=0.8)
        ax.set_xlabel("x0: gap between the wall and the intruder (cm)")
        ax.set_ylabel(f"final {unit} (cm)")
    ax_x.legend(fontsize=7, loc="upper right")  # one legend for both: the same markers
    ax_x.set_title("(a) single intruders: the wall's push", fontsize=10)
    ax_z.set_title("(b) single intruders: how deep they sink", fontsize=10)
    for ax, name, title in ((ax_ratio, "twin_single_dx_ratio",
                             "(c) cooperation: CMTwin Δx / Single(x0 = 4 cm) Δx"),
                            (ax_settle, "twins_settle_time",
                             "(d) the twins stop sinking (CMTwin at 90 % of its final Δz, s)")):
        stated = BY_NAME[name]
        ax.axhspan(*stated.band, color="0.88", label=f"paper {stated.text()}")
        ticks = []
        for model in models:
            marker, color = style_of[model]
            est = (paired_ratio(ds.value.sel(model=model, quantity="CMTwin_dx").values,
                                ds.value.sel(model=model, quantity="single_x0_4cm_dx").values)
                   if name == "twin_single_dx_ratio" else
                   seed_estimate(ds.value.sel(model=model, quantity=name).values))
            if not est.n or (model == ref and name == "twins_settle_time"):
                continue  # no tick for a rung without the value (the 2D ref has no rest)
            k = len(ticks)
            ticks.append(f"{model}\n(n = {est.n})")
            low, high = (est.low, est.high) if est.has_interval else (est.mean, est.mean)
            if name == "twin_single_dx_ratio":
                lo_axis, hi_axis = RATIO_AXIS
                for edge, beyond, arrow in ((hi_axis, high > hi_axis, "^"),
                                            (lo_axis, low < lo_axis, "v")):
                    if beyond:  # the interval runs past the panel: say so at its edge
                        ax.plot([k], [edge], arrow, color=color, ms=7, clip_on=False)
                low, high = max(low, lo_axis), min(high, hi_axis)
            ax.errorbar([k], [est.mean], yerr=[[est.mean - low], [high - est.mean]], fmt=marker,
                        color=color, mfc="none" if model == ref else color, capsize=4)
        ax.set_xticks(range(len(ticks)), ticks, rotation=20, ha="right", fontsize=7)
        ax.set_title(title, fontsize=10)
        ax.legend(fontsize=7, loc="upper right")
    ax_ratio.set_ylim(*RATIO_AXIS)
    ax_settle.set_ylim(bottom=0.0)
    fig.tight_layout(rect=(0, 0.08, 1, 1))
    sources = "; ".join(f"{stated.description}: {stated.source}, {stated.where}"
                        for stated in {BY_NAME[v].name: BY_NAME[v] for v in PAPER_OF.values()
                                       if v in BY_NAME}.values())
    foot(fig, ["Seed means with 90 % t intervals (ratio: paired per seed); an arrow at a panel's "
               "edge: the interval runs past it.  Paper: " + sources + "."])
    save(fig, path_png)
