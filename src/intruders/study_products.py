"""A study's products in one call each: its dataset (netCDF), figure (PNG/PDF) and markdown
summary.  Apart from the studies' computations (:mod:`intruders.calibration`,
:mod:`intruders.sensitivity`) so that those import no figures and the figures may import them."""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path
from typing import Any

import xarray as xr

from intruders import calibration, sensitivity
from intruders.files import write_text
from intruders.study_figures import calibration_figure, sensitivity_figure
from intruders.trajectory import write_atomic


def write_calibration_products(study: Any, run_paths: Iterable[str | Path], out: Any) -> xr.Dataset:
    """The dataset (netCDF), the figure (PNG/PDF) and the markdown table of the calibration.

    ``run_paths`` are ``{results}/{model}/runs/{scene}/seed{seed}.nc``: grouped by model.
    """
    section = study.calibration
    runs: dict[str, list[str]] = {c: [] for c in section["candidates"]}
    for path in run_paths:
        runs[Path(path).parts[-4]].append(str(path))
    ds = calibration.calibration_dataset(runs, study.models, list(section["seeds"]))
    ds.attrs["chosen"] = section["chosen"]
    write_atomic(ds, out.data)
    calibration_figure(ds, out.png)
    write_text(out.summary, calibration.summary_markdown(ds, section["chosen"]))
    return ds


def write_sensitivity_products(study: Any, run_paths: Iterable[str | Path],
                               out: Any) -> xr.Dataset:
    """The dataset (netCDF), the figure (PNG/PDF) and the markdown summary of the study.

    ``run_paths`` are ``{results}/{point}/runs/{scene}/seed{seed}.nc``: grouped by point.
    """
    section = study.sensitivity
    scenes, seeds = list(section["scenes"]), list(section["seeds"])
    runs: dict[str, list[str]] = {point: [] for point in section["points"]}
    for path in run_paths:
        runs[Path(path).parts[-4]].append(str(path))
    ds = sensitivity.sensitivity_dataset(runs, section["points"], scenes, seeds)
    base = study.models[section["base_model"]]
    ds.attrs.update(base_model=base.name, base_time_step_s=base.time_step_s)
    base_values = {}
    for key, _ in section["points"].values():
        if key != "base":
            value = sensitivity.base_value(base, key)
            base_values[key] = float(value) if value is not None else None
    for key, value in base_values.items():
        ds.attrs[f"base_{key}"] = value if value is not None else "none"
    write_atomic(ds, out.data)
    sensitivity_figure(ds, base_values, out.png)
    write_text(out.summary, sensitivity.summary_markdown(ds, base.name))
    return ds
