"""Bed preparation (batch pouring, or a lattice fall) and relaxation to rest.

Pouring: each batch places grains at random, non-overlapping, at rest, in a band that starts
``batch_gap_m`` above the current top of the bed; the batch falls and settles for
``batch_settle_s``; the band rises with the bed.  Radii are uniform in [radius_min, radius_max]
(or triangular, peaked at ``radius_mode_m``).

Lattice fall (``bed.method: lattice``, 3D): all grains at once on a jittered lattice of columns
(:func:`plan_lattice`), one fall with soft contacts and a long step (:func:`lattice_bed`), then
the same relaxation at the model's own contacts.  A pour settles the whole bed once per batch;
the lattice bed falls once.

Rest criterion (relaxation): the root-mean-square grain speed ``sqrt(2 KE / M)`` falls below
``relax.rest_rms_speed_m_s``; checked after every chunk of ``relax.chunk_s``.

Relaxation writes restarts (:mod:`intruders.kernel.restart`) every ``restart.interval_s`` of
simulated time, at a chunk's end, and a rerun of a killed job resumes from the newest.  Pouring does
not: its random insertion state lives in Python and a poured bed costs little next to its
relaxation.
"""

from __future__ import annotations

import json
import math
import os
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from intruders.files import check_data_file, read_json, replacing, write_text
from intruders.kernel import parallel
from intruders.kernel.lammps_input import (
    GRAIN_TYPE,
    box_commands,
    fall_damping_commands,
    grain_commands,
    grain_data_text,
    interaction_commands,
    read_bed_commands,
    read_restart_commands,
    write_bed_commands,
)
from intruders.kernel.restart import RestartStore, file_digest
from intruders.kernel.simulation import Particles, Simulation
from intruders.models import Model, model_identity
from intruders.progress import Progress
from intruders.stability import check_time_step, fall_impact_speed_m_s, fall_model

SURFACE_BIN_M = 0.01


def plan_batch(
    rng: np.random.Generator,
    radii: np.ndarray,
    x_range: tuple[float, float],
    z_range: tuple[float, float],
    y_range: tuple[float, float] | None = None,
    max_attempts: int = 60,
) -> tuple[np.ndarray, np.ndarray]:
    """Random sequential insertion of grains of the given radii, in order, without overlaps.

    Returns (placed rows, radii left over).  Rows are (x, z, r) in 2D, or (x, y, z, r) when
    ``y_range`` is given (3D).  Each grain stays a radius away from the box faces.  The radii are
    drawn beforehand and placed in their drawn order; once a grain finds no room in
    ``max_attempts`` tries the batch is full and it and the rest wait for the next batch, so the
    size distribution of the bed is the drawn one (rejecting big grains instead would skew it).
    """
    dims = 2 if y_range is None else 3
    placed: list[list[float]] = []
    centres = np.empty((len(radii), dims))
    for k, r in enumerate(radii):
        for _ in range(max_attempts):
            x = rng.uniform(x_range[0] + r, x_range[1] - r)
            z = rng.uniform(z_range[0] + r, z_range[1] - r)
            point = [x, z] if dims == 2 else [x, rng.uniform(y_range[0] + r, y_range[1] - r), z]
            if placed:
                n = len(placed)
                gaps = (np.linalg.norm(centres[:n] - point, axis=1)
                        - np.array([row[-1] for row in placed]) - r)
                if np.any(gaps < 0):
                    continue
            centres[len(placed)] = point
            placed.append([*point, float(r)])
            break
        else:
            return np.array(placed).reshape(-1, dims + 1), np.asarray(radii[k:])
    return np.array(placed).reshape(-1, dims + 1), np.asarray(radii[len(radii):])


def plan_lattice(rng: np.random.Generator, radii: np.ndarray, width_m: float,
                 thickness_m: float, columns: tuple[int, int], gap_m: float) -> np.ndarray:
    """All grains at once on a jittered lattice of columns, in their drawn order: rows (x, y, z, r).

    The container's floor is split into ``columns`` = (nx, ny) equal cells, each at least the
    largest diameter plus ``gap_m`` wide.  Grain k goes to column k mod (nx ny), so consecutive
    drawn grains fill a layer of columns side by side and sizes are mixed at every height (the
    bed's size distribution is the drawn one, with no sorting by height).  Inside its cell a grain
    is jittered uniformly, ``gap_m / 2`` plus its radius away from the cell's sides: grains of
    different columns are then at least ``r_i + r_j + gap_m`` apart horizontally, and every grain
    is ``gap_m / 2`` clear of the walls.  In its column a grain is stacked on those below it: as
    low as the floor (gap included) and every grain already in the column allow, at a distance of
    at least ``r_i + r_j + gap_m`` from each; one beside another in a wide cell thus sits lower
    than one on top.  No two grains overlap (a test checks it pair by pair).
    """
    nx, ny = columns
    count = nx * ny
    if count < 1:
        raise ValueError(f"no lattice column fits in {width_m} x {thickness_m} m")
    n = len(radii)
    px, py = width_m / nx, thickness_m / ny
    if 2 * float(np.max(radii, initial=0.0)) + gap_m > min(px, py) * (1 + 1e-12):
        raise ValueError("a grain is wider than its lattice cell")
    column = np.arange(n) % count
    ix, iy = column % nx, column // nx
    margin = radii + gap_m / 2
    x = ix * px + margin + rng.uniform(0.0, 1.0, n) * (px - 2 * margin)
    y = iy * py + margin + rng.uniform(0.0, 1.0, n) * (py - 2 * margin)
    z = np.empty(n)
    layers = math.ceil(n / count)
    reach = np.full(count, -np.inf)  # per column: highest grain top (z + r) so far
    tops: list[np.ndarray] = []  # per layer: the running ``reach`` after it
    for layer in range(layers):
        now = slice(layer * count, min(n, (layer + 1) * count))
        cols = column[now]
        r = radii[now]
        lowest = r + gap_m / 2
        # scan the layers below, nearest first, until none can reach this one's candidates
        for below in range(layer - 1, -1, -1):
            if not np.any(tops[below][cols] + r + gap_m > lowest):
                break
            lower = slice(below * count, below * count + len(cols))
            dh2 = (x[now] - x[lower]) ** 2 + (y[now] - y[lower]) ** 2
            touch = (r + radii[lower] + gap_m) ** 2
            lift = z[lower] + np.sqrt(np.clip(touch - dh2, 0.0, None))
            lowest = np.where(touch > dh2, np.maximum(lowest, lift), lowest)
        z[now] = lowest
        reach[cols] = np.maximum(reach[cols], lowest + r)
        tops.append(reach.copy())
    return np.column_stack([x, y, z, radii])


def grain_mask(particles: Particles) -> np.ndarray:
    return particles.types == GRAIN_TYPE


def surface_profile(x: np.ndarray, tops: np.ndarray, width_m: float,
                    bin_m: float = SURFACE_BIN_M) -> tuple[np.ndarray, np.ndarray]:
    """Free-surface height per horizontal bin: the highest grain top (centre + radius) in it."""
    edges = np.arange(0.0, width_m + bin_m / 2, bin_m)
    centres = 0.5 * (edges[1:] + edges[:-1])
    heights = np.full(len(centres), np.nan)
    index = np.clip(np.digitize(x, edges) - 1, 0, len(centres) - 1)
    np.fmax.at(heights, index, tops)
    return centres, heights


def surface_height_m(particles: Particles, model: Model,
                     x_span: tuple[float, float] | None = None) -> float:
    """Mean free-surface height over ``x_span`` (or the whole width), from the bin profile."""
    grains = grain_mask(particles)
    axis = model.vertical_axis
    x = particles.positions[grains, 0]
    tops = particles.positions[grains, axis] + particles.radii[grains]
    centres, heights = surface_profile(x, tops, model.container.width_m)
    if x_span is not None:
        inside = (centres >= x_span[0]) & (centres <= x_span[1])
        if inside.any():
            centres, heights = centres[inside], heights[inside]
    return float(np.nanmean(heights))


@dataclass
class BedState:
    """What a relaxed (or poured) bed looks like; written beside its LAMMPS data file.

    The statistics (:func:`bed_statistics`): the free-surface profile's mean (``surface_height_m``)
    and spread across the width (standard deviation, min and max of the 1 cm bins' heights, m),
    the packing fraction (:func:`packing_fraction`), the grains' radius distribution (m).
    """

    model: str
    seed: int
    grain_count: int
    surface_height_m: float
    packing_fraction: float
    rms_speed_m_s: float
    time_s: float
    cpu_s: float
    steps: int
    chunks: int = 0
    batches: int = 0
    at_rest: bool = False
    status: str = "ok"
    method: str = "pour"
    surface_height_std_m: float | None = None
    surface_height_min_m: float | None = None
    surface_height_max_m: float | None = None
    radius_mean_m: float | None = None
    radius_std_m: float | None = None
    radius_min_m: float | None = None
    radius_p10_m: float | None = None
    radius_p50_m: float | None = None
    radius_p90_m: float | None = None
    radius_max_m: float | None = None
    #: lattice beds: top of the lattice before the fall (m), and the fall's own step (s)
    lattice_top_m: float | None = None
    fall_time_step_s: float | None = None

    def write(self, path: str | Path) -> None:
        write_text(path, json.dumps(asdict(self), indent=2) + "\n")


def packing_fraction(particles: Particles, model: Model, surface_m: float) -> float:
    """Solid fraction of grains between 2 cm above the floor and 2 cm below the surface.

    Counts grains by centre inside the window; area (2D) or volume (3D) of the whole container
    section.  Edge grains make this approximate to about one grain layer over the window height.
    """
    grains = grain_mask(particles)
    z = particles.positions[grains, model.vertical_axis]
    r = particles.radii[grains]
    low, high = 0.02, surface_m - 0.02
    if high <= low:
        return float("nan")
    inside = (z >= low) & (z <= high)
    c = model.container
    if model.dimension == 2:
        return float(np.sum(math.pi * r[inside] ** 2) / (c.width_m * (high - low)))
    volume = c.width_m * c.thickness_m * (high - low)
    return float(np.sum(4 / 3 * math.pi * r[inside] ** 3) / volume)


def bed_statistics(particles: Particles, model: Model) -> dict[str, float]:
    """The bed's surface profile, packing fraction and radius distribution (SI), for BedState.

    The surface is the profile of :func:`surface_profile` (1 cm bins across the width); its mean
    is :func:`surface_height_m`, its spread the standard deviation of the bins' heights.
    """
    grains = grain_mask(particles)
    x = particles.positions[grains, 0]
    r = particles.radii[grains]
    tops = particles.positions[grains, model.vertical_axis] + r
    _, heights = surface_profile(x, tops, model.container.width_m)
    surface = surface_height_m(particles, model)
    stats = {"surface_height_m": surface,
             "packing_fraction": packing_fraction(particles, model, surface),
             "surface_height_std_m": float(np.nanstd(heights)),
             "surface_height_min_m": float(np.nanmin(heights)),
             "surface_height_max_m": float(np.nanmax(heights))}
    if r.size:
        quantiles = np.quantile(r, [0.0, 0.1, 0.5, 0.9, 1.0])
        stats.update(radius_mean_m=float(r.mean()), radius_std_m=float(r.std()))
        for name, value in zip(("min", "p10", "p50", "p90", "max"), quantiles, strict=True):
            stats[f"radius_{name}_m"] = float(value)
    return stats


def rms_speed_m_s(particles: Particles) -> float:
    """Mass-weighted root-mean-square grain speed."""
    grains = grain_mask(particles)
    v2 = np.sum(particles.velocities[grains] ** 2, axis=1)
    m = particles.masses[grains]
    return float(np.sqrt(np.sum(m * v2) / np.sum(m))) if m.size else 0.0


def _band_capacity(model: Model, band_height_m: float) -> float:
    """How many grains of mean size fill an insertion band of this height completely."""
    b, c = model.bed, model.container
    mean_r = b.radius_moment(1)
    if model.dimension == 2:
        return c.width_m * band_height_m / (math.pi * mean_r**2)
    return c.width_m * c.thickness_m * band_height_m / (4 / 3 * math.pi * mean_r**3)


def pour_bed(model: Model, seed: int, bed_path: str | Path, state_path: str | Path,
             log_path: str | Path | None = None) -> BedState:
    """Fill the container by batch pouring and write the poured bed as a LAMMPS data file."""
    check_time_step(model)
    rng = np.random.default_rng(seed)
    b, c = model.bed, model.container
    target = model.target_grain_count()
    pending = b.draw_radii(rng, target)
    top = 0.0
    created = 0
    batches = 0
    with Simulation(log_path) as sim:
        sim.commands(box_commands(model) + interaction_commands(model))
        progress = Progress(sim.note, "pour", target, "grains")
        while len(pending):
            if batches >= b.max_batches:
                raise RuntimeError(f"bed of model {model.name} not full after {batches} batches")
            z_lo = top + b.batch_gap_m
            z_hi = min(z_lo + b.batch_band_height_m, c.height_m - 2 * b.radius_max_m)
            if z_hi - z_lo < 2 * b.radius_max_m:
                raise RuntimeError(
                    f"bed of model {model.name}, seed {seed}: the poured grains reach "
                    f"{top:.3f} m, no room left below the container's top ({c.height_m} m) for "
                    f"the {len(pending)} grains still to pour (the bed is far looser than "
                    f"bed.packing_fraction_2d/3d expects)")
            y_range = None if model.dimension == 2 else (0.0, c.thickness_m)
            cap = max(1, int(b.batch_area_fraction * _band_capacity(model, z_hi - z_lo)))
            rows, left = plan_batch(rng, pending[:cap], (0.0, c.width_m), (z_lo, z_hi), y_range)
            pending = np.concatenate([left, pending[cap:]])
            # create_atoms numbers new atoms from the largest id present
            next_id = int(sim.particles().ids.max()) + 1 if created else 1
            if model.dimension == 2:
                commands = grain_commands(model, next_id, rows[:, 0], rows[:, 1], rows[:, 2])
            else:
                commands = grain_commands(model, next_id, rows[:, 0], rows[:, 2], rows[:, 3],
                                          depths=rows[:, 1])
            sim.commands(commands)
            created += len(rows)
            batches += 1
            sim.run(model.steps(b.batch_settle_s))
            particles = sim.particles()
            axis = model.vertical_axis
            # the band rises with the bed; a percentile ignores the odd grain still bouncing
            top = float(np.percentile(particles.positions[:, axis] + particles.radii, 99.5))
            progress.update(created, sim.steps_run)
        with replacing(bed_path) as tmp:
            sim.commands(write_bed_commands(str(tmp)))
        particles = sim.particles()
        state = BedState(
            model=model.name, seed=seed, grain_count=sim.natoms,
            **bed_statistics(particles, model),
            rms_speed_m_s=rms_speed_m_s(particles), time_s=sim.time_s,
            cpu_s=parallel.total(sim.engine_cpu_s),
            steps=sim.steps_run, batches=batches,
            status="ok" if sim.natoms == created else "lost_atoms",
        )
    state.write(state_path)
    return state


def lattice_bed(model: Model, seed: int, bed_path: str | Path, state_path: str | Path,
                log_path: str | Path | None = None) -> BedState:
    """Place all grains on a jittered lattice (:func:`plan_lattice`) and let them fall at once.

    The fall runs with :func:`intruders.stability.fall_model`'s soft contacts and step, plus the
    optional damping of ``bed.fall_damping_time_s``, in chunks of ``relax.chunk_s`` until the rms
    grain speed is below ``bed.fall_rest_rms_speed_m_s`` or ``bed.fall_max_s`` has passed; the bed
    is written as it is then (status ``timeout`` if still moving) for :func:`relax_bed`.
    """
    if model.dimension != 3:
        raise ValueError(f"model {model.name}: bed.method lattice is 3D only")
    check_time_step(model)
    soft = fall_model(model)
    check_time_step(soft, impact_speed=fall_impact_speed_m_s(model))
    rng = np.random.default_rng(seed)
    b, c = model.bed, model.container
    radii = b.draw_radii(rng, model.target_grain_count())
    rows = plan_lattice(rng, radii, c.width_m, c.thickness_m, model.lattice_columns(),
                        b.lattice_gap_m)
    top = float(np.max(rows[:, 2] + rows[:, 3]))
    if top > c.height_m:
        raise RuntimeError(
            f"bed of model {model.name}, seed {seed}: the lattice reaches {top:.3f} m, above "
            f"container.height_m = {c.height_m} (raise it, or lower bed.fill_height_m)")
    bed_path = Path(bed_path)
    # one file per process: every MPI rank of a relaunched job writes and reads its own
    lattice_path = bed_path.with_name(f"{bed_path.name}.lattice.{os.getpid()}")
    write_text(lattice_path, grain_data_text(model, rows))
    chunk_steps = soft.steps(model.relax.chunk_s)
    max_chunks = max(1, math.ceil(b.fall_max_s / model.relax.chunk_s))
    with Simulation(log_path) as sim:
        sim.commands(read_bed_commands(model, str(lattice_path)) + interaction_commands(soft)
                     + fall_damping_commands(model, seed))
        lattice_path.unlink()
        progress = Progress(sim.note, "fall", max_chunks * model.relax.chunk_s,
                            "s simulated at most")
        speed = float("nan")
        chunks = 0
        at_rest = False
        while chunks < max_chunks:
            sim.run(chunk_steps)
            chunks += 1
            particles = sim.particles()
            speed = rms_speed_m_s(particles)
            progress.update(chunks * model.relax.chunk_s, sim.steps_run)
            if not np.isfinite(speed) or sim.natoms < len(rows):
                break
            if speed < b.fall_rest_rms_speed_m_s:
                at_rest = True
                break
        with replacing(bed_path) as tmp:
            sim.commands(write_bed_commands(str(tmp)))
        particles = sim.particles()
        if sim.natoms < len(rows):
            status = "lost_atoms"
        elif not np.isfinite(speed):
            status = "unstable"
        else:
            status = "ok" if at_rest else "timeout"
        state = BedState(
            model=model.name, seed=seed, grain_count=sim.natoms, method="lattice",
            **bed_statistics(particles, model),
            rms_speed_m_s=speed, time_s=sim.time_s, cpu_s=parallel.total(sim.engine_cpu_s),
            steps=sim.steps_run, chunks=chunks, at_rest=at_rest, status=status,
            lattice_top_m=top, fall_time_step_s=soft.time_step_s,
        )
    state.write(state_path)
    if status in ("lost_atoms", "unstable"):
        raise RuntimeError(f"bed of model {model.name}, seed {seed}: the lattice fall ended "
                           f"{status} (see {log_path})")
    return state


def prepare_bed(model: Model, seed: int, bed_path: str | Path, state_path: str | Path,
                log_path: str | Path | None = None) -> BedState:
    """The bed before relaxation, by the model's ``bed.method``: ``pour`` or ``lattice``."""
    if model.bed.method == "lattice":
        return lattice_bed(model, seed, bed_path, state_path, log_path)
    return pour_bed(model, seed, bed_path, state_path, log_path)


def relax_bed(model: Model, seed: int, poured_bed: str | Path, bed_path: str | Path,
              state_path: str | Path, chunk_dir: str | Path,
              log_path: str | Path | None = None, restarts: bool = True) -> BedState:
    """Run chunks of ``relax.chunk_s`` until the rest criterion holds (or ``max_chunks``).

    Each chunk leaves ``chunk_NNN.json`` in ``chunk_dir``: the number of chunks depends on the bed,
    which is why ``relax`` is a Snakemake checkpoint.  With ``restarts`` (and
    ``model.restart.interval_s``) it writes restarts beside ``bed_path`` and resumes from one
    left by a killed process of the same relaxation.
    """
    check_time_step(model)
    check_data_file(poured_bed)
    chunk_dir = Path(chunk_dir)
    chunk_dir.mkdir(parents=True, exist_ok=True)
    r = model.relax
    chunk_steps = model.steps(r.chunk_s)
    store = None
    if restarts and model.restart.interval_s:
        store = RestartStore(bed_path, model_identity(model), seed, file_digest(poured_bed))
        store.clear_stale()
    checkpoint = store.latest() if store else None
    with Simulation(log_path, append=checkpoint is not None) as sim:
        if checkpoint is None:
            sim.commands(read_bed_commands(model, str(poured_bed)) + interaction_commands(model))
            saved: dict = {"chunks": 0, "records": [], "start_atoms": sim.natoms,
                           "steps_run": 0, "engine_cpu_s": 0.0}
        else:
            saved = checkpoint.state
            sim.commands(read_restart_commands(str(checkpoint.restart_file))
                         + interaction_commands(model))
            sim.setup_from_restart(checkpoint.forces(), disc=model.dimension == 2)
            sim.steps_run = saved["steps_run"]
        start_atoms, chunks, records = saved["start_atoms"], saved["chunks"], saved["records"]
        for record in records:  # a killed job's chunk records went with its outputs
            _write_record(chunk_dir, record)
        progress = Progress(sim.note, "relax", r.max_chunks * r.chunk_s, "s simulated at most",
                            done=chunks * r.chunk_s, steps=sim.steps_run)
        if checkpoint is not None:
            progress.resumed()
        restart_every = model.steps(model.restart.interval_s) if store else 0
        last_restart = chunks * chunk_steps
        at_rest = False
        speed = float("nan")
        while chunks < r.max_chunks:
            sim.run(chunk_steps)
            chunks += 1
            particles = sim.particles()
            speed = rms_speed_m_s(particles)
            record = {"chunk": chunks, "time_s": sim.time_s, "rms_speed_m_s": speed,
                      "kinetic_energy_J": sim.kinetic_energy_J(), "grain_count": sim.natoms}
            records.append(record)
            _write_record(chunk_dir, record)
            progress.update(chunks * r.chunk_s, sim.steps_run)
            if not np.isfinite(speed) or sim.natoms < start_atoms:
                break
            if speed < r.rest_rms_speed_m_s:
                at_rest = True
                break
            if store and chunks < r.max_chunks and chunks * chunk_steps - last_restart >= \
                    restart_every:
                last_restart = chunks * chunk_steps
                store.save(sim, chunks * chunk_steps, {
                    "chunks": chunks, "records": records, "start_atoms": start_atoms,
                    "steps_run": sim.steps_run,
                    "engine_cpu_s": saved["engine_cpu_s"] + parallel.total(sim.engine_cpu_s)})
        if at_rest:
            sim.commands(["velocity all set 0 0 0 units box"])
        with replacing(bed_path) as tmp:
            sim.commands(write_bed_commands(str(tmp)))
        particles = sim.particles()
        if sim.natoms < start_atoms:
            status = "lost_atoms"
        elif not np.isfinite(speed):
            status = "unstable"
        else:
            status = "ok" if at_rest else "timeout"
        state = BedState(
            model=model.name, seed=seed, grain_count=sim.natoms, method=model.bed.method,
            **bed_statistics(particles, model),
            rms_speed_m_s=speed, time_s=sim.time_s,
            cpu_s=saved["engine_cpu_s"] + parallel.total(sim.engine_cpu_s), steps=sim.steps_run,
            chunks=chunks, at_rest=at_rest, status=status,
        )
    state.write(state_path)
    if store:
        store.remove()
    return state


def _write_record(chunk_dir: Path, record: dict) -> None:
    write_text(chunk_dir / f"chunk_{record['chunk']:03d}.json", json.dumps(record) + "\n")


def bed_history_dataset(chunk_paths: list[str], state_paths: list[str]):  # noqa: ANN201
    """Relaxation records of all beds: rms speed per chunk (dims seed, chunk) and bed states."""
    import xarray as xr  # noqa: PLC0415  (the relaxing jobs need no xarray; only this record)

    states = [read_json(p) for p in state_paths]
    seeds = [s["seed"] for s in states]
    by_seed: dict[int, list[dict]] = {s: [] for s in seeds}
    for path in chunk_paths:
        seed = int(Path(path).parent.parent.name.removeprefix("seed"))
        by_seed.setdefault(seed, []).append(read_json(path))
    n_chunks = max((len(v) for v in by_seed.values()), default=0)
    speed = np.full((len(seeds), n_chunks), np.nan)
    for i, seed in enumerate(seeds):
        for record in by_seed[seed]:
            speed[i, record["chunk"] - 1] = record["rms_speed_m_s"]
    ds = xr.Dataset(
        {"rms_speed_m_s": (("seed", "chunk"), speed,
                           {"units": "m s-1", "long_name": "rms grain speed after chunk"})},
        coords={"seed": seeds, "chunk": np.arange(1, n_chunks + 1)},
        attrs={"model": states[0]["model"] if states else ""},
    )
    for key in ("grain_count", "surface_height_m", "packing_fraction", "cpu_s"):
        ds[key] = ("seed", np.array([s[key] for s in states], dtype=float))
    # bed statistics (states written before they were recorded lack them: NaN)
    for key in ("surface_height_std_m", "surface_height_min_m", "surface_height_max_m",
                "radius_mean_m", "radius_std_m", "radius_p10_m", "radius_p50_m",
                "radius_p90_m"):
        values = [s.get(key) for s in states]
        ds[key] = ("seed", np.array([np.nan if v is None else v for v in values], dtype=float),
                   {"units": "m"})
    ds["chunk_count"] = ("seed", np.array([s["chunks"] for s in states], dtype=int))
    ds["status"] = ("seed", np.array([s["status"] for s in states], dtype=str))
    return ds
