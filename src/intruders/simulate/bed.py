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
``relax.rest_rms_speed_m_s`` (less the fastest ``relax.rest_leave_out_fastest_fraction`` of the
grains); checked after every chunk of ``relax.chunk_s``.

Relaxation writes restarts (:mod:`intruders.kernel.restart`) every ``restart.interval_s`` of
simulated time, at a chunk's end, and a rerun of a killed job resumes from the newest.  Pouring does
not: its random insertion state lives in Python and a poured bed costs little next to its
relaxation.
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import numpy as np

from intruders.files import check_data_file, replacing, write_text
from intruders.kernel import parallel
from intruders.kernel.lammps_input import (
    box_commands,
    fall_damping_commands,
    grain_commands,
    grain_data_text,
    interaction_commands,
    read_bed_commands,
    read_restart_commands,
    write_bed_commands,
)
from intruders.kernel.native.build import sources_digest
from intruders.kernel.restart import RestartStore, file_digest
from intruders.kernel.simulation import Particles, Simulation
from intruders.kernel.step_bounds import check_time_step, fall_impact_speed_m_s, fall_model
from intruders.models import Model, model_identity
from intruders.simulate.bed_state import (
    BedState,
    bed_statistics,
    rms_speed_m_s,
    rms_speeds_leaving_out,
)
from intruders.simulate.progress import GRAINS, Progress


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


def band_capacity(model: Model, band_height_m: float) -> float:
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
        progress = Progress(sim.note, "pour", target, "grains", terminal=sim.tell,
                            terminal_label=f"prepare_bed {model.name} seed {seed} (pour)",
                            terminal_end="the last grain", quantity=GRAINS)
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
            cap = max(1, int(b.batch_area_fraction * band_capacity(model, z_hi - z_lo)))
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
            # a full LAMMPS setup, the batch being new atoms (Simulation.run): forces, ghosts and
            # neighbour list include them from the first step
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


def _write_bed(sim: Simulation, bed_path: str | Path, start_atoms: int, speed: float,
               at_rest: bool) -> tuple[Particles, str]:
    """Write the bed's data file; return its particles and its status: ``lost_atoms``,
    ``unstable`` (a non-finite speed), ``ok`` at rest, else ``timeout``."""
    with replacing(bed_path) as tmp:
        sim.commands(write_bed_commands(str(tmp)))
    particles = sim.particles()
    if sim.natoms < start_atoms:
        return particles, "lost_atoms"
    if not np.isfinite(speed):
        return particles, "unstable"
    return particles, "ok" if at_rest else "timeout"


def lattice_bed(model: Model, seed: int, bed_path: str | Path, state_path: str | Path,
                log_path: str | Path | None = None) -> BedState:
    """Place all grains on a jittered lattice (:func:`plan_lattice`) and let them fall at once.

    The fall runs with :func:`intruders.kernel.step_bounds.fall_model`'s soft contacts and step,
    plus the optional damping of ``bed.fall_damping_time_s``, in chunks of ``relax.chunk_s`` until
    the rms grain speed is below ``bed.fall_rest_rms_speed_m_s`` or ``bed.fall_max_s`` has passed;
    the bed is written as it is then (status ``timeout`` if still moving) for :func:`relax_bed`.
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
                            "s simulated at most", terminal=sim.tell,
                            terminal_label=f"prepare_bed {model.name} seed {seed} (lattice fall)",
                            terminal_end="fall_max_s")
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
        particles, status = _write_bed(sim, bed_path, len(rows), speed, at_rest)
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
              log_path: str | Path | None = None, restarts: bool = True,
              bed_hash: str = "") -> BedState:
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
            sim.commands(read_restart_commands(model, str(checkpoint.restart_file))
                         + interaction_commands(model))
            sim.setup_from_restart(checkpoint.forces(), disc=model.dimension == 2)
            sim.steps_run = saved["steps_run"]
        start_atoms, chunks, records = saved["start_atoms"], saved["chunks"], saved["records"]
        for record in records:  # a killed job's chunk records went with its outputs
            _write_record(chunk_dir, record)
        progress = Progress(sim.note, "relax", r.max_chunks * r.chunk_s, "s simulated at most",
                            done=chunks * r.chunk_s, steps=sim.steps_run, terminal=sim.tell,
                            terminal_label=f"relax {model.name} seed {seed}",
                            terminal_end="max_chunks")
        if checkpoint is not None:
            progress.resumed()
        restart_every = model.steps(model.restart.interval_s) if store else 0
        last_restart = chunks * chunk_steps
        at_rest = False
        speed = rest_speed = float("nan")
        while chunks < r.max_chunks:
            sim.run(chunk_steps)
            chunks += 1
            particles = sim.particles()
            speed = rms_speed_m_s(particles)
            rest_speed = rms_speed_m_s(particles, r.rest_leave_out_fastest_fraction)
            # what another rest criterion would read here, and the bed it would have stopped on
            stats = bed_statistics(particles, model)
            record = {"chunk": chunks, "time_s": sim.time_s, "rms_speed_m_s": speed,
                      "rest_speed_m_s": rest_speed,
                      "rms_speed_without_fastest_m_s": rms_speeds_leaving_out(particles),
                      "packing_fraction": stats["packing_fraction"],
                      "surface_height_m": stats["surface_height_m"],
                      "airborne_grains": stats["airborne_grains"],
                      "kinetic_energy_J": sim.kinetic_energy_J(), "grain_count": sim.natoms}
            records.append(record)
            _write_record(chunk_dir, record)
            progress.update(chunks * r.chunk_s, sim.steps_run)
            if not np.isfinite(speed) or sim.natoms < start_atoms:
                break
            if rest_speed < r.rest_rms_speed_m_s:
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
        particles, status = _write_bed(sim, bed_path, start_atoms, speed, at_rest)
        state = BedState(
            model=model.name, seed=seed, grain_count=sim.natoms, method=model.bed.method,
            **bed_statistics(particles, model),
            rms_speed_m_s=speed, rest_speed_m_s=rest_speed, time_s=sim.time_s,
            cpu_s=saved["engine_cpu_s"] + parallel.total(sim.engine_cpu_s), steps=sim.steps_run,
            chunks=chunks, at_rest=at_rest, status=status, bed_hash=bed_hash,
            kernel_sources_sha256=sources_digest() if model.engine.kernel == "compiled" else "",
        )
    state.write(state_path)
    if store:
        store.remove()
    return state


def _write_record(chunk_dir: Path, record: dict) -> None:
    write_text(chunk_dir / f"chunk_{record['chunk']:03d}.json", json.dumps(record) + "\n")


