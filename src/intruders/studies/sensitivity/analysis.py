"""One knob at a time around a base model: which physics choices move the paper's numbers.

Each point is the base model with one model parameter changed (a dotted key of the model config,
e.g. ``contact.rolling_friction``).  Its step keeps the base's number of steps per Hertz contact
(``dt = t_c / k``, :mod:`intruders.stability`), so that a stiffer point is resolved as finely as
the base, and a knob that leaves the contact time alone keeps the base's step exactly.  Points
release on the base model's relaxed beds; a ``bed.*`` knob pours beds of its own.  What is
compared is each run's final Δx, Δz and Δθ (the last sample, m and rad), mean and spread over
seeds, with the paper's single-intruder numbers (:data:`PAPER_TARGETS`, from
:mod:`intruders.paper`) judged by the seeds' interval against each number's band
(:func:`intruders.statistics.verdict`).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import fields
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from intruders.files import load_dataset
from intruders.paper import BY_NAME, Stated
from intruders.statistics import AGREES, DISAGREES, INCONCLUSIVE, seed_estimate, verdict
from intruders.trajectory import final_values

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
    for i, point in enumerate(points):
        for path in runs[point]:
            run = load_dataset(path)
            j, k = scenes.index(run.attrs["scene"]), seeds.index(int(run.attrs["seed"]))
            status[i, j, k] = run.attrs.get("status", "")
            cpu[i, j, k] = float(run.attrs.get("cpu_s", np.nan))
            packing[i, k] = float(run.attrs.get("bed_packing_fraction", np.nan))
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
    ds["status"] = (("point", "scene", "seed"), status.astype(str))
    ds["cpu_s"] = (("point", "scene", "seed"), cpu, {"units": "s"})
    ds["bed_packing_fraction"] = (("point", "seed"), packing,
                                  {"long_name": "area (2D) or volume (3D) fraction of the bed"})
    for q in QUANTITIES:
        ok = ds[VARIABLE[q]]
        ds[VARIABLE[q] + "_mean"] = ok.mean("seed").assign_attrs(units=units[q])
        ds[VARIABLE[q] + "_std"] = ok.std("seed", ddof=1).assign_attrs(units=units[q])
    for (scene, q), target in PAPER_TARGETS.items():
        ds.attrs[f"paper_{scene}_{q}_m"] = target.value
        ds.attrs[f"paper_{scene}_{q}_band_m"] = list(target.band)
    return ds


def base_point(ds: xr.Dataset) -> str:
    """Name of the base model's point in a sensitivity dataset."""
    return str(ds.point.values[list(ds.knob.values).index("base")])


def target_verdict(values: np.ndarray, target: Stated) -> str:
    """A point's seeds against the paper's number: the interval rule of intruders.statistics."""
    return verdict(seed_estimate(values), target.band)


MARK = {AGREES: " ✓", DISAGREES: " ✗", INCONCLUSIVE: " ?"}


def effects(ds: xr.Dataset) -> list[tuple[str, str, str, float, float]]:
    """(knob, scene, quantity, largest change of the mean from the base, base seed spread),
    largest first relative to the spread: the tornado's bars."""
    base = ds.sel(point=base_point(ds))
    rows = []
    for knob in dict.fromkeys(str(k) for k in ds.knob.values if k != "base"):
        sub = ds.sel(point=ds.point[ds.knob == knob])
        for scene in ds.scene.values:
            for q in QUANTITIES:
                mean = VARIABLE[q] + "_mean"
                change = sub[mean].sel(scene=scene) - base[mean].sel(scene=scene)
                if not np.isfinite(change).any():
                    continue
                biggest = float(change[np.nanargmax(np.abs(change.values))])
                rows.append((knob, str(scene), q, biggest,
                             float(base[VARIABLE[q] + "_std"].sel(scene=scene))))
    def rank(row: tuple[str, str, str, float, float]) -> tuple[int, float]:
        spread = row[4]
        if np.isfinite(spread) and spread > 0:
            return (0, -abs(row[3]) / spread)
        return (1, -abs(row[3]))  # one seed: no spread, ranked after, by size alone

    return sorted(rows, key=rank)


def summary_markdown(ds: xr.Dataset, base: str) -> str:
    """Each point's final values against the paper's targets, and the knobs ranked."""
    lines = [f"# Sensitivity around `{base}` (one knob at a time)", "",
             "Final values of the first intruder, mean ± seed std (ddof 1; cm, rad).  Against the "
             "paper's numbers: ✓ the seeds' 90 % t interval lies inside the paper's band (±30 %; "
             "±1 cm for 'barely any'), ✗ wholly outside it, ? inconclusive.", ""]
    header = "| knob | value | runs ok |"
    rule = "| --- | --- | --- |"
    for scene in ds.scene.values:
        for q in QUANTITIES:
            header += f" {scene} {q} |"
            rule += " --- |"
    lines += [header, rule]
    for point in ds.point.values:
        row = ds.sel(point=point)
        ok = int((row.status == "ok").sum())
        text = f"| {str(row.knob.values)} | {float(row.value):g} | {ok}/{row.status.size} |"
        for scene in ds.scene.values:
            for q in QUANTITIES:
                scale = 1.0 if q == "dtheta" else 100.0
                mean = float(row[VARIABLE[q] + "_mean"].sel(scene=scene))
                std = float(row[VARIABLE[q] + "_std"].sel(scene=scene))
                target = PAPER_TARGETS.get((str(scene), q))
                seeds = row[VARIABLE[q]].sel(scene=scene).values
                mark = MARK.get(target_verdict(seeds, target), "") if target is not None else ""
                text += f" {mean * scale:.2f} ± {std * scale:.2f}{mark} |"
        lines.append(text)
    lines += ["", "Paper: " + "; ".join(f"{s} {q} {v.text()}"
                                        for (s, q), v in PAPER_TARGETS.items()) + ".", "",
              "## Knobs ranked (largest change of a mean from the base, over the base's seed "
              "spread)", "", "| knob | scene | quantity | change | base spread | ratio |",
              "| --- | --- | --- | --- | --- | --- |"]
    for knob, scene, q, change, spread in effects(ds):
        scale, unit = (1.0, "rad") if q == "dtheta" else (100.0, "cm")
        ratio = f"{abs(change) / spread:.1f}" if np.isfinite(spread) and spread > 0 else "n/a"
        lines.append(f"| {knob} | {scene} | {q} | {change * scale:+.2f} {unit} | "
                     f"{spread * scale:.2f} {unit} | {ratio} |")
    packing = ds.bed_packing_fraction.sel(point=base_point(ds))
    lines += ["", f"Bed packing (area fraction, base beds): {float(packing.mean()):.3f} "
              f"± {float(packing.std(ddof=1)):.3f}."]
    return "\n".join(lines) + "\n"
