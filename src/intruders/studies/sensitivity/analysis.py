"""One knob at a time around a base model: which physics choices move the paper's numbers.

Each point is the base model with one model parameter changed (a dotted key of the model config,
e.g. ``contact.rolling_friction``).  Its step keeps the base's number of steps per Hertz contact
(``dt = t_c / k``, :mod:`intruders.kernel.step_bounds`), so that a stiffer point is resolved as
finely as the base, and a knob that leaves the contact time alone keeps the base's step exactly.
Points release on the base model's relaxed beds; a ``bed.*`` knob pours beds of its own.  What is
compared is each run's final Δx, Δz and Δθ (m and rad): its last sample where the run came to rest
or reached the floor (:func:`intruders.simulate.trajectory.is_final`); a run capped while moving
has none. Each point gets its seed mean with interval against the paper's single-intruder numbers
(:data:`PAPER_TARGETS`, from :mod:`intruders.paper`; :func:`intruders.statistics.verdict`), and
its effect as the paired per-seed difference from the base on the shared beds, judged against the
base's own seed spread, the band fixed before any data (:func:`effects`).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import fields
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from intruders.figures.tables import markdown_table
from intruders.files import load_dataset
from intruders.paper import BY_NAME, Stated
from intruders.simulate import cf
from intruders.simulate.trajectory import final_values, is_final
from intruders.statistics import (
    AGREES,
    DISAGREES,
    INCONCLUSIVE,
    Estimate,
    change_from_base,
    seed_estimate,
    verdict,
)

#: The paper's single-intruder numbers by (scene, quantity): those of intruders.paper whose name
#: is "<scene>_<dx|dz>" of a single scene ("barely any Δx" keeps its ±1 cm band there).
PAPER_TARGETS: dict[tuple[str, str], Stated] = {
    tuple(name.rsplit("_", 1)): stated for name, stated in BY_NAME.items()
    if name.startswith("single_x0_") and name.endswith(("_dx", "_dz"))}

QUANTITIES = {"dx": "final Δx", "dz": "final Δz", "dtheta": "final Δθ"}
#: dataset variable of each quantity (SI unit in the name)
VARIABLE = {"dx": "final_dx_m", "dz": "final_dz_m", "dtheta": "final_dtheta_rad"}


def _value_text(value: Any) -> str:
    """A wildcard-safe rendering of a knob value: 0.5 -> 0p5, 5e+08 -> 5e08."""
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, float) and value.is_integer() and abs(value) < 1e4:
        value = int(value)
    text = f"{value:g}" if isinstance(value, (int, float)) else str(value)
    return text.replace(".", "p").replace("+", "").replace("-", "m")


def point_name(base: str, key: str, value: Any) -> str:
    """Model name of a sensitivity point, e.g. ``2d__rolling_friction_0p5``."""
    return f"{base}__{key.split('.')[-1]}_{_value_text(value)}"


def knob_points(section: Mapping[str, Any]) -> list[tuple[str, str, Any]]:
    """(model name, dotted key, value) of every point of a ``sensitivity`` config section."""
    base = section["base_model"]
    return [(point_name(base, knob["key"], value), knob["key"], value)
            for knob in section.get("knobs", []) for value in knob["values"]]


def check_knob(key: str, sections: Mapping[str, type]) -> str | None:
    """Why a dotted key names no model parameter (None when it does)."""
    section, _, name = key.partition(".")
    if section not in sections:
        return f"its section {section!r} is none of {sorted(sections)}"
    if name not in {f.name for f in fields(sections[section])}:
        return f"{section} has no parameter {name!r}"
    return None


#: parameters whose None means "the value of another one"
FALLBACK = {"contact.intruder_friction": "contact.friction"}


def base_value(model: Any, key: str) -> Any:
    """The base model's value of a dotted key (following :data:`FALLBACK` for a None)."""
    section, _, name = key.partition(".")
    value = getattr(getattr(model, section), name)
    if value is None and key in FALLBACK:
        return base_value(model, FALLBACK[key])
    return value


def sensitivity_dataset(runs: Mapping[str, Iterable[str | Path]], knobs: Mapping[str, tuple],
                        scenes: list[str], seeds: list[int]) -> xr.Dataset:
    """Final values in dims (point, scene, seed) with each point's knob and value.

    ``runs`` maps a point name to its run files; ``knobs`` maps it to (dotted key, value); the
    base model's point has key ``base``.
    """
    points = list(runs)
    shape = (len(points), len(scenes), len(seeds))
    data = {q: np.full(shape, np.nan) for q in QUANTITIES}
    status = np.full(shape, "missing", dtype=object)
    cpu = np.full(shape, np.nan)
    packing = np.full((len(points), len(seeds)), np.nan)
    final = np.zeros(shape, dtype=bool)
    revision = np.full(shape, "", dtype=object)
    for i, point in enumerate(points):
        for path in runs[point]:
            run = load_dataset(path)
            j, k = scenes.index(run.attrs["scene"]), seeds.index(int(run.attrs["seed"]))
            status[i, j, k] = run.attrs.get("status", "")
            cpu[i, j, k] = float(run.attrs.get("cpu_s", np.nan))
            packing[i, k] = float(run.attrs.get("bed_packing_fraction", np.nan))
            revision[i, j, k] = str(run.attrs.get("git_revision", ""))
            final[i, j, k] = is_final(run)
            if final[i, j, k]:  # a run capped while moving keeps its status, not a value
                for q, value in final_values(run).items():
                    data[q][i, j, k] = value
    units = {"dx": "m", "dz": "m", "dtheta": "rad"}
    ds = xr.Dataset(
        {VARIABLE[q]: (("point", "scene", "seed"), data[q],
                        {"units": units[q], "long_name": QUANTITIES[q] + " of the first intruder"})
         for q in QUANTITIES},
        coords={"point": points, "scene": scenes, "seed": seeds,
                "knob": ("point", [knobs[p][0] for p in points]),
                "value": ("point", [float(knobs[p][1]) if knobs[p][1] is not None else np.nan
                                    for p in points])},
    )
    ds["status"] = (("point", "scene", "seed"), status.astype(str),
                    {"long_name": "the run's status (missing: not made)"})
    ds["cpu_s"] = (("point", "scene", "seed"), cpu,
                   {"units": "s", "long_name": "CPU seconds of the release run"})
    ds["final"] = (("point", "scene", "seed"), final.astype(np.int8),
                   {"long_name": "1: the run ended at rest or at the floor (its values count)"})
    ds["run_git_revision"] = (("point", "scene", "seed"), revision.astype(str),
                              {"long_name": "revision of the code the run was made at"})
    ds.attrs["git_revision"] = "; ".join(sorted({r for r in revision.ravel() if r}))
    ds["bed_packing_fraction"] = (("point", "seed"), packing,
                                  {"units": "1",
                                   "long_name": "area (2D) or volume (3D) fraction of the bed"})
    for q in QUANTITIES:
        ok = ds[VARIABLE[q]]
        ds[VARIABLE[q] + "_mean"] = ok.mean("seed").assign_attrs(
            units=units[q], long_name=f"seed mean of {VARIABLE[q]}", cell_methods=cf.MEAN)
        ds[VARIABLE[q] + "_std"] = ok.std("seed", ddof=1).assign_attrs(
            units=units[q], long_name=f"seed-to-seed std of {VARIABLE[q]}",
            cell_methods=f"{cf.STD} (ddof 1)")
    for (scene, q), target in PAPER_TARGETS.items():
        ds.attrs[f"paper_{scene}_{q}_m"] = target.value
        ds.attrs[f"paper_{scene}_{q}_band_m"] = list(target.band)
    return cf.describe(ds, {
        "point": {"long_name": "point of the study: the base model or one knob changed"},
        "scene": {"long_name": "scene: what is released (the intruders and where they start)"},
        "seed": {"long_name": "seed of the bed's preparation (the replicate)"},
        "knob": {"long_name": "the model key the point changes (base: none)"},
        "value": {"long_name": "the knob's value at this point",
                  "comment": "in its key's unit (docs/configuration.md); NaN at the base"}})


def base_point(ds: xr.Dataset) -> str:
    """Name of the base model's point in a sensitivity dataset."""
    return str(ds.point.values[list(ds.knob.values).index("base")])


def target_verdict(values: np.ndarray, target: Stated) -> str:
    """A point's seeds against the paper's number: the interval rule of intruders.statistics."""
    return verdict(seed_estimate(values), target.band)


MARK = {AGREES: " ✓", DISAGREES: " ✗", INCONCLUSIVE: " ?"}


Effect = tuple[str, str, float, str, str, Estimate, float, str]


def effects(ds: xr.Dataset) -> list[Effect]:
    """(knob, value's point, value, scene, quantity, paired change from the base, the base's
    seed std, verdict), largest first relative to that std: the tornado's bars.

    The change is the mean of per-seed differences point − base on the shared beds (seeds where
    both have a final), with its 90 % t interval; **changes** (disagrees with the base) when the
    whole interval lies outside ± the base's seed std, **same** (agrees) when inside, otherwise
    inconclusive.  A bed knob pours its own beds, so nothing is shared to pair: its change is the
    unpaired difference of the seed means (Welch's interval)."""
    base = ds.sel(point=base_point(ds))
    rows = []
    for point in ds.point.values:
        knob = str(ds.knob.sel(point=point).values)
        if knob == "base":
            continue
        for scene in ds.scene.values:
            for q in QUANTITIES:
                mine = ds[VARIABLE[q]].sel(point=point, scene=scene).values
                theirs = base[VARIABLE[q]].sel(scene=scene).values
                # a bed knob pours its own beds: nothing shared to pair
                change, spread, judged = change_from_base(mine, theirs,
                                                          paired=not knob.startswith("bed."))
                if change.n == 0:
                    continue
                rows.append((knob, str(point), float(ds.value.sel(point=point)), str(scene), q,
                             change, spread, judged))

    def rank(row: Effect) -> tuple[int, float]:
        change, spread = row[5], row[6]
        if np.isfinite(spread) and spread > 0:
            return (0, -abs(change.mean) / spread)
        return (1, -abs(change.mean))  # one seed: no spread, ranked after, by size alone

    return sorted(rows, key=rank)


def summary_markdown(ds: xr.Dataset, base: str) -> str:
    """Each point's final values against the paper's targets, and the knobs' paired effects."""
    lines = [f"# Sensitivity around `{base}` (one knob at a time)", "",
             "Finals of the first intruder (at rest or at the floor; a run capped while moving "
             "has none), mean ± seed std (ddof 1) [90 % t interval], cm and rad.  Against the "
             "paper's numbers: ✓ the interval lies inside the paper's band (±30 %; ±1 cm for "
             "'barely any'), ✗ wholly outside it, ? inconclusive.", ""]
    rows = []
    for point in ds.point.values:
        row = ds.sel(point=point)
        finals = int(row.final.sum()) if "final" in row else int((row.status == "ok").sum())
        cells = [str(row.knob.values), f"{float(row.value):g}", f"{finals}/{row.status.size}"]
        for scene in ds.scene.values:
            for q in QUANTITIES:
                scale = 1.0 if q == "dtheta" else 100.0
                seeds = row[VARIABLE[q]].sel(scene=scene).values
                target = PAPER_TARGETS.get((str(scene), q))
                mark = MARK.get(target_verdict(seeds, target), "") if target is not None else ""
                cells.append(f"{seed_estimate(seeds).text(scale)}{mark}")
        rows.append(cells)
    lines += markdown_table(["knob", "value", "finals / runs",
                             *(f"{scene} {q}" for scene in ds.scene.values for q in QUANTITIES)],
                            rows)
    lines += ["", "Paper: " + "; ".join(f"{s} {q} {v.text()}"
                                        for (s, q), v in PAPER_TARGETS.items()) + ".", "",
              "## Effects, paired on the shared beds, largest first", "",
              "Per-seed difference point − base, mean ± std [90 % t interval] (a bed knob: its "
              "own beds, the difference of the means ± its standard error [Welch]); the band, "
              "fixed before the data, is ± the base's seed std: **changes** when the interval lies "
              "wholly outside it, **same** when inside, inconclusive otherwise.", ""]
    words = {AGREES: "same", DISAGREES: "**changes**"}
    rows = []
    for knob, _, value, scene, q, change, spread, judged in effects(ds):
        scale, unit = (1.0, "rad") if q == "dtheta" else (100.0, "cm")
        band = f"± {spread * scale:.2f} {unit}" if np.isfinite(spread) else "—"
        rows.append([knob, f"{value:g}", scene, q, change.n, change.text(scale, unit), band,
                     words.get(judged, judged)])
    lines += markdown_table(["knob", "value", "scene", "quantity", "finals compared", "change",
                             "band", "verdict"], rows)
    packing = ds.bed_packing_fraction.sel(point=base_point(ds))
    lines += ["", f"Bed packing (base beds): {seed_estimate(packing.values).text()}."]
    if ds.attrs.get("git_revision"):
        lines += ["", f"Runs made at revision(s) {ds.attrs['git_revision']}."]
    return "\n".join(lines) + "\n"
