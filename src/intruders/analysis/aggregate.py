"""All runs of a model in one xarray Dataset with dims (scene, seed, intruder, time).

Runs end at different times (the stop-at-rest rule): the positions of a run that ended ok (at
rest, at the bottom, or at t_max) are held at their final values up to the longest run, its
velocities are NaN after its end (``run_end_time_s``; ``run_at_rest`` says whether it ended at
rest); a failed run is padded with NaN and its ``status`` says why.
Derived: displacements from the start (dx, dz, dtheta), the common centre of mass of each scene's
intruders, and ensemble mean and standard deviation over seeds (NaN-aware).  CF-1.10
(:mod:`intruders.simulate.cf`): ``run_id`` (scene, seed) is the trajectory id; counts and
``run_at_rest`` are stored as integers and read back as floats with NaN for a missing run, as
the older float files read; ``run_resumed_at_s`` is a float (older files: a string, read by
:func:`resumed_at`).
"""

from __future__ import annotations

from collections.abc import Collection, Iterable, Sequence
from pathlib import Path

import numpy as np
import xarray as xr

from intruders.files import benchmark_cpu_s, load_dataset
from intruders.simulate import cf
from intruders.simulate.trajectory import VARIABLES

RUN_ATTRS_PER_RUN = ("status", "stop_reason", "cpu_s", "engine_cpu_s", "steps", "particles",
                     "config_hash", "surface_height_m", "cell_width_m", "step_verdict",
                     "at_rest", "trailing_motion_m", "git_revision", "resumed_at_s",
                     "host_cpu")
NUMERIC_RUN_ATTRS = ("cpu_s", "engine_cpu_s", "steps", "particles", "surface_height_m",
                     "cell_width_m", "at_rest", "trailing_motion_m", "resumed_at_s")
#: the per-run attributes stored as integers (:data:`intruders.simulate.cf.COUNT`)
COUNT_RUN_ATTRS = ("steps", "particles", "at_rest")
#: each per-run variable's CF attributes (``run_<key>``)
RUN_ATTRS_CF: dict[str, dict[str, object]] = {
    "status": {"long_name": "the run's status: ok, or the failure that stopped it"},
    "stop_reason": {"long_name": "why the run stopped (rest, bottom, t_max, or failure)"},
    "cpu_s": {"units": "s", "long_name": "CPU seconds of the release run"},
    "engine_cpu_s": {"units": "s", "long_name": "CPU seconds spent in LAMMPS during the run"},
    "steps": {"units": "1", "long_name": "time steps the release ran"},
    "particles": {"units": "1", "long_name": "atoms the release simulated (grains and "
                  "the intruders' spheres)"},
    "config_hash": {"long_name": "hash of the model identity, scene and seed that made the run"},
    "surface_height_m": {"units": "m", "long_name": "height of the bed's surface at release"},
    "cell_width_m": {"units": "m", "long_name": "width of the cell the run used (the "
                     "container, or its cut at release)"},
    "step_verdict": {"long_name": "the time step's verdict against the contact time"},
    "at_rest": {"long_name": "1: the intruders were at rest when the run ended (the release's "
                "rest rule), 0: still moving", **cf.FLAG, "flag_meanings": "moving at_rest"},
    "trailing_motion_m": {"units": "m", "long_name": "largest excursion of an intruder's "
                          "centre or rim over the rest window before the run's end"},
    "git_revision": {"long_name": "revision of the code the run was made at"},
    "resumed_at_s": {"units": "s", "long_name": "simulated time the run was first resumed at "
                     "from a restart (NaN: made in one process)"},
    "host_cpu": {"long_name": "CPU model of the machine that made the run"},
}


def resumed_at(value: object) -> float:
    """``resumed_at_s`` as a number: a run file's or an older dataset's blank-separated times
    (the first; "" or "nan": NaN), or a newer dataset's float."""
    if isinstance(value, str | bytes):
        words = (value.decode() if isinstance(value, bytes) else value).split()
        return float(words[0]) if words else np.nan
    return float(value)


def _number(key: str, value: object) -> float:
    """A per-run attribute as the dataset's float (NaN: a run written before the attribute)."""
    if key == "resumed_at_s":
        return resumed_at(value)
    return np.nan if value == "" else float(value)


#: what is held at its last value after an ok run's end (positions); the rest is NaN there
HELD_VARIABLES = ("x_m", "z_m", "theta_rad")


def _pad(values: np.ndarray, length: int, hold: bool) -> np.ndarray:
    """Pad the time axis (last) to ``length``: repeat the last sample if ``hold``, else NaN."""
    missing = length - values.shape[-1]
    if missing <= 0:
        return values[..., :length]
    fill = np.repeat(values[..., -1:], missing, axis=-1) if hold else np.full(
        values.shape[:-1] + (missing,), np.nan)
    return np.concatenate([values, fill], axis=-1)


def aggregate_runs(paths: Iterable[str | Path], model: str) -> xr.Dataset:
    """Combine run files of one model; every file must belong to ``model``."""
    runs = [load_dataset(p) for p in paths]
    if not runs:
        raise ValueError(f"no runs to aggregate for model {model}")
    for run in runs:
        if run.attrs["model"] != model:
            raise ValueError(f"run of model {run.attrs['model']} given to aggregate {model}")
    scenes = sorted({r.attrs["scene"] for r in runs})
    seeds = sorted({int(r.attrs["seed"]) for r in runs})
    n_intruders = max(r.sizes["intruder"] for r in runs)
    longest = max(runs, key=lambda r: r.sizes["time"])
    time = longest["time"].values
    shape = (len(scenes), len(seeds), n_intruders, len(time))
    data = {name: np.full(shape, np.nan) for name in VARIABLES}
    x0 = np.full(shape[:3], np.nan)
    z0 = np.full(shape[:3], np.nan)
    mass = np.full(shape[:3], np.nan)
    labels = np.full((len(scenes), n_intruders), "", dtype=object)
    end_time = np.full(shape[:2], np.nan)
    per_run: dict[str, np.ndarray] = {k: np.full(shape[:2], np.nan, dtype=object)
                                      for k in RUN_ATTRS_PER_RUN}
    for run in runs:
        i, j = scenes.index(run.attrs["scene"]), seeds.index(int(run.attrs["seed"]))
        n = run.sizes["intruder"]
        hold = run.attrs.get("status") == "ok"
        for name in VARIABLES:
            # after a run's end its positions are held (an ok run ended at rest, at the bottom
            # or at t_max), its velocities are missing: nothing moves on as if still moving
            held = hold and name in HELD_VARIABLES
            data[name][i, j, :n] = _pad(run[name].values, len(time), held)
        end_time[i, j] = float(run["time"].values[-1]) if run.sizes["time"] else np.nan
        x0[i, j, :n], z0[i, j, :n] = run["x0_m"].values, run["z0_m"].values
        mass[i, j, :n] = run["mass_kg"].values
        labels[i, :n] = run["intruder"].values
        for key in RUN_ATTRS_PER_RUN:
            per_run[key][i, j] = run.attrs.get(key, "")
    dims = ("scene", "seed", "intruder", "time")
    ds = xr.Dataset(
        {name: (dims, data[name], {"units": u, "long_name": ln})
         for name, (u, ln) in VARIABLES.items()},
        coords={"scene": scenes, "seed": seeds, "intruder": np.arange(n_intruders),
                "time": ("time", time, {"units": "s", "long_name": "time since release"})},
        attrs={"title": f"Intruders released near a wall into a granular bed: model {model}",
               "source": "intruders workflow (Snakemake + LAMMPS), after Espinosa et al., "
                         "Granular Matter 24:39 (2022)",
               "comment": "x from the near wall, z up from the floor, theta clockwise positive; "
                          "dims scene x seed x intruder x time; *_mean/*_std over seeds of runs "
                          "with run_status ok (std with ddof=1)",
               "model": model, "featureType": "trajectory", "Conventions": "CF-1.10",
               "lammps_version": runs[0].attrs.get("lammps_version", ""),
               # every revision the runs were made at (one, normally; per run: run_git_revision)
               "git_revision": "; ".join(sorted({str(r.attrs.get("git_revision", ""))
                                                 for r in runs}))},
    )
    ds["intruder_label"] = (("scene", "intruder"), labels.astype(str))
    ds["x0_m"] = (dims[:3], x0, {"units": "m", "long_name": "initial centre x"})
    ds["z0_m"] = (dims[:3], z0, {"units": "m", "long_name": "initial centre height"})
    ds["mass_kg"] = (dims[:3], mass, {"units": "kg", "long_name": "intruder mass"})
    for key in RUN_ATTRS_PER_RUN:
        values = per_run[key]
        if key in NUMERIC_RUN_ATTRS:
            numbers = np.vectorize(lambda v, k=key: _number(k, v), otypes=[float])(values)
            ds[f"run_{key}"] = (("scene", "seed"), numbers)
        else:
            ds[f"run_{key}"] = (("scene", "seed"), values.astype(str))
    ds["run_end_time_s"] = (("scene", "seed"), end_time, {
        "units": "s", "long_name": "time of the run's last sample: later positions are held "
        "at their last value (ok runs), later velocities are NaN"})
    return describe(add_derived(ds))


#: per-run variables of an aggregated dataset besides the trajectories (scene, seed[, intruder])
_PER_RUN_FLOAT = ("x0_m", "z0_m", "mass_kg", "run_end_time_s", "run_benchmark_cpu_s")


def _fit(values: np.ndarray, shape: tuple[int, ...]) -> np.ndarray:
    """Per-intruder values padded with NaN to ``shape`` (a scene with fewer intruders)."""
    if not shape:
        return values
    out = np.full(shape, np.nan)
    out[:values.shape[0]] = values
    return out


def combine_aggregates(parts: Sequence[tuple[xr.Dataset, Collection[tuple[str, int]]]],
                       ) -> xr.Dataset:
    """One model's aggregated dataset from several, each giving the (scene, seed) runs listed
    beside it: what :func:`aggregate_runs` would give of all those runs' files.

    So a committed dataset (:mod:`intruders.store.committed`) can stand in for some of a study's
    runs and new run files for the rest.  A run is taken from one part only; the time axis is the
    longest part's (every run of a model samples at the same times), and a shorter part is padded
    as :func:`aggregate_runs` pads a shorter run: positions of an ok run held, the rest NaN.
    """
    taken = [(ds, sorted((str(sc), int(se)) for sc, se in runs)) for ds, runs in parts]
    every = [run for _, runs in taken for run in runs]
    if not every:
        raise ValueError("no runs to combine")
    if len(set(every)) != len(every):
        raise ValueError("a run is given by more than one dataset")
    models = {str(ds.attrs["model"]) for ds, _ in taken}
    if len(models) != 1:
        raise ValueError(f"datasets of several models to combine: {sorted(models)}")
    longest = max((ds for ds, runs in taken if runs), key=lambda d: d.sizes["time"])
    time = longest["time"].values
    for ds, runs in taken:
        n = min(ds.sizes["time"], len(time))
        if runs and not np.allclose(ds["time"].values[:n], time[:n], rtol=0, atol=1e-12):
            raise ValueError("datasets sampled at different times cannot be combined")
    scenes = sorted({sc for sc, _ in every})
    seeds = sorted({se for _, se in every})
    n_intruders = max(ds.sizes["intruder"] for ds, _ in taken)
    shape = (len(scenes), len(seeds), n_intruders, len(time))
    data = {name: np.full(shape, np.nan) for name in VARIABLES}
    per_run = {name: np.full(shape[:3] if name in ("x0_m", "z0_m", "mass_kg") else shape[:2],
                             np.nan) for name in _PER_RUN_FLOAT}
    text = {f"run_{k}": np.full(shape[:2], "nan", dtype=object) for k in RUN_ATTRS_PER_RUN
            if k not in NUMERIC_RUN_ATTRS}
    numeric = {f"run_{k}": np.full(shape[:2], np.nan) for k in NUMERIC_RUN_ATTRS}
    labels = np.full((len(scenes), n_intruders), "", dtype=object)
    for ds, runs in taken:
        n = ds.sizes["intruder"]
        for scene, seed in runs:
            i, j = scenes.index(scene), seeds.index(seed)
            cell = ds.sel(scene=scene, seed=seed)
            hold = str(cell["run_status"].values) == "ok"
            for name in VARIABLES:
                data[name][i, j, :n] = _pad(cell[name].values, len(time),
                                            hold and name in HELD_VARIABLES)
            for name, values in per_run.items():
                if name in ds:
                    values[i, j, ...] = _fit(cell[name].values, values.shape[2:])
            for name, values in text.items():
                # a dataset made before the attribute: as a run file's
                values[i, j] = cell[name].values if name in ds else ""
            for name, values in numeric.items():
                if name in ds:
                    values[i, j] = _number(name[4:], cell[name].values.item())
            labels[i, :n] = ds["intruder_label"].sel(scene=scene).values
    dims = ("scene", "seed", "intruder", "time")
    out = xr.Dataset(
        {name: (dims, data[name], longest[name].attrs) for name in VARIABLES},
        coords={"scene": scenes, "seed": seeds, "intruder": np.arange(n_intruders),
                "time": ("time", time, longest["time"].attrs)},
        attrs={**longest.attrs, "git_revision": "; ".join(sorted(
            {str(r) for r in text["run_git_revision"].ravel() if str(r) != "nan"}))})
    out["intruder_label"] = (("scene", "intruder"), labels.astype(str))
    for name, values in per_run.items():
        if any(name in ds for ds, _ in taken):
            out[name] = (dims[:values.ndim], values, longest[name].attrs if name in longest
                         else {})
    for name, values in text.items():
        out[name] = (("scene", "seed"), values.astype(str))
    for name, values in numeric.items():
        out[name] = (("scene", "seed"), values, longest[name].attrs if name in longest else {})
    return describe(add_derived(out))


def add_derived(ds: xr.Dataset) -> xr.Dataset:
    """Displacements, centre of mass over intruders, ensemble statistics over seeds."""
    ds["dx_m"] = (ds.x_m - ds.x0_m).assign_attrs(units="m", long_name="horizontal displacement")
    ds["dz_m"] = (ds.z_m - ds.z0_m).assign_attrs(units="m", long_name="vertical displacement")
    ds["dtheta_rad"] = ds.theta_rad.assign_attrs(units="rad",
                                                 long_name="rotation since release, clockwise +")
    weights = ds.mass_kg.fillna(0.0)
    total = weights.sum("intruder")
    for name in ("x_m", "z_m", "dx_m", "dz_m"):
        cm = (ds[name].fillna(0.0) * weights).sum("intruder") / total
        ds[f"cm_{name}"] = cm.assign_attrs(units="m",
                                           long_name=f"common centre of mass: {name}",
                                           cell_methods="intruder: mean (weighted by mass_kg)")
    ds["cm_dtheta_rad"] = ds.dtheta_rad.mean("intruder").assign_attrs(
        units="rad", long_name="rotation averaged over the scene's intruders",
        cell_methods="intruder: mean")
    for name in ("dx_m", "dz_m", "dtheta_rad", "cm_dx_m", "cm_dz_m", "cm_dtheta_rad"):
        ok = ds[name].where(ds.run_status == "ok")
        before = ds[name].attrs.get("cell_methods", "")
        ds[f"{name}_mean"] = ok.mean("seed").assign_attrs(
            units=ds[name].attrs.get("units", ""), long_name=f"ensemble mean of {name}",
            cell_methods=f"{before} {cf.MEAN} (runs with run_status ok)".strip())
        ds[f"{name}_std"] = ok.std("seed", ddof=1).assign_attrs(
            units=ds[name].attrs.get("units", ""), long_name=f"seed-to-seed std of {name}",
            cell_methods=f"{before} {cf.STD} (ddof 1, runs with run_status ok)".strip())
    return ds


def describe(ds: xr.Dataset) -> xr.Dataset:
    """The aggregated dataset's CF attributes (:mod:`intruders.simulate.cf`): its coordinates',
    the per-run variables' (:data:`RUN_ATTRS_CF`), the trajectory id ``run_id`` (scene, seed)
    and the integer storage of counts and flags."""
    model = str(ds.attrs.get("model", ""))
    ds["run_id"] = (("scene", "seed"), np.array(
        [[cf.run_id(model, str(sc), int(se)) for se in ds.seed.values] for sc in ds.scene.values],
        dtype=str).reshape(ds.sizes["scene"], ds.sizes["seed"]), cf.run_id_attrs())
    cf.describe(ds, {
        "scene": {"long_name": "scene: what is released (the intruders and where they start)"},
        "seed": {"long_name": "seed of the bed's preparation (the replicate)"},
        "intruder": {"long_name": "intruder index within its scene (its label: intruder_label)"},
        "time": cf.TIME,
        "intruder_label": {"long_name": "intruder label within its scene (empty: the scene has "
                                        "fewer intruders)"},
        **{f"run_{key}": attrs for key, attrs in RUN_ATTRS_CF.items()}})
    return cf.as_count(ds, *(f"run_{key}" for key in COUNT_RUN_ATTRS))


def attach_benchmarks(ds: xr.Dataset, run_paths: Iterable[str | Path],
                      benchmark_paths: Iterable[str | Path]) -> xr.Dataset:
    """Add ``run_benchmark_cpu_s`` (scene, seed): CPU seconds of each release job."""
    cpu = np.full((ds.sizes["scene"], ds.sizes["seed"]), np.nan)
    for run_path, bench in zip(run_paths, benchmark_paths, strict=True):
        attrs = load_dataset(run_path).attrs
        i = list(ds.scene.values).index(attrs["scene"])
        j = list(ds.seed.values).index(int(attrs["seed"]))
        cpu[i, j] = benchmark_cpu_s(bench)
    ds["run_benchmark_cpu_s"] = (("scene", "seed"), cpu,
                                 {"units": "s", "long_name": "CPU s of the release job "
                                  "(Snakemake benchmark cpu_time)"})
    return ds


def run_of(ds: xr.Dataset, scene: str, seed: int) -> xr.Dataset:
    """One run as its own file would read, recovered from an aggregated dataset: the samples up
    to the run's end (``run_end_time_s``), its intruders, and the per-run attributes the dataset
    keeps (``run_<key>``) with the model, scene and seed.

    What a study that reads runs needs to take a committed dataset run by run
    (:func:`intruders.store.committed.held_runs`).  A run file's other attributes (its bed's
    packing among them) are not in an aggregated dataset, so not here.
    """
    cell = ds.sel(scene=scene, seed=seed)
    labels = [str(label) for label in cell["intruder_label"].values]
    keep = [k for k, label in enumerate(labels) if label]
    end = float(cell["run_end_time_s"])
    n_time = int(np.searchsorted(ds["time"].values, end, side="right")) if np.isfinite(end) else 0
    cell = cell.isel(intruder=keep, time=slice(0, n_time))
    names = [labels[k] for k in keep]
    run = xr.Dataset(
        {name: (("intruder", "time"), cell[name].values, ds[name].attrs) for name in VARIABLES},
        coords={"intruder": names, "time": ("time", cell["time"].values, ds["time"].attrs),
                **{name: ("intruder", cell[name].values, ds[name].attrs)
                   for name in ("x0_m", "z0_m", "mass_kg")}})
    attrs: dict[str, object] = {"model": ds.attrs["model"], "scene": scene, "seed": int(seed)}
    for key in RUN_ATTRS_PER_RUN:
        if f"run_{key}" not in ds:
            continue
        value = cell[f"run_{key}"].values.item()
        if key == "resumed_at_s":  # as its run file says it: blank-separated times, or none
            value = resumed_at(value)
            if np.isfinite(value):
                attrs[key] = f"{value:.6g}"
        elif key in NUMERIC_RUN_ATTRS:
            if np.isfinite(value):
                attrs[key] = int(value) if key in COUNT_RUN_ATTRS else value
        elif str(value) not in ("", "nan"):
            attrs[key] = str(value)
    run.attrs.update(attrs)
    return run
