"""Release a scene's intruders onto a relaxed bed and record their trajectories.

Steps: read the relaxed bed; find the free surface under the scene's footprint; remove grains the
intruders would overlap; create the intruders at rest; run in sampling chunks until the intruders
rest or ``release.t_max_s``; write one netCDF.  Every run ends with a classified status
(:mod:`intruders.simulate.status`) instead of a crash or silent NaNs.

Restarts (:mod:`intruders.kernel.restart`): every ``restart.interval_s`` of simulated time, at a
sample, the run saves a LAMMPS restart and its Python state (samples so far, rest detection, overlap
record, pending snapshots, what theta is read from); a rerun of a killed job resumes from
the newest.  What a resumed run reproduces, and why not bit for bit: ``docs/restarts.md``.
"""

from __future__ import annotations

import bisect
import os
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from intruders.files import check_data_file
from intruders.kernel import parallel
from intruders.kernel.lammps_input import (
    GRAIN_TYPE,
    air_drag_commands,
    clockwise_sign,
    dump_commands,
    guard_commands,
    interaction_commands,
    intruder_atom_offsets,
    intruder_observer_commands,
    read_bed_commands,
    read_restart_commands,
    rigid_bodies,
    rigid_body_commands,
    snapshot_commands,
)
from intruders.kernel.restart import Checkpoint, RestartStore, file_digest
from intruders.kernel.simulation import Simulation
from intruders.kernel.step_bounds import check_time_step, step_bounds
from intruders.models import GRAVITY_M_S2, Model, model_identity
from intruders.scenes import Scene
from intruders.simulate import far_field, rest
from intruders.simulate import status as run_status
from intruders.simulate.placement import (
    Placement,
    modelled_scene,
    place_intruders,
    scene_cell_width_m,
)
from intruders.simulate.progress import Progress
from intruders.simulate.trajectory import VARIABLES, run_dataset, write_atomic


@dataclass
class Samples:
    """Accumulates intruder samples over time."""

    time_s: list[float] = field(default_factory=list)
    values: dict[str, list[np.ndarray]] = field(
        default_factory=lambda: {name: [] for name in VARIABLES})

    def add(self, t: float, **arrays: np.ndarray) -> None:
        self.time_s.append(t)
        for name, value in arrays.items():
            self.values.setdefault(name, []).append(np.asarray(value, dtype=float))

    def as_arrays(self, n_intruders: int) -> dict[str, np.ndarray]:
        """Arrays (time, intruder), well shaped even if a run failed before its first sample."""
        return {name: np.array(v, dtype=float).reshape(len(self.time_s), n_intruders)
                for name, v in self.values.items()}

    def to_json(self) -> dict[str, Any]:
        return {"time_s": self.time_s,
                "values": {k: [a.tolist() for a in v] for k, v in self.values.items()}}

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> Samples:
        return cls(list(data["time_s"]),
                   {k: [np.array(a, dtype=float) for a in v] for k, v in data["values"].items()})


@dataclass
class ReleaseState:
    """What the Python side carries from sample to sample; saved with every restart."""

    placed: Placement
    start_atoms: int
    energy_cap_J: float
    pending_snapshots: list[float]
    steps: int = 0  # since the release
    samples: Samples = field(default_factory=Samples)
    run: run_status.RunState = field(default_factory=run_status.RunState)
    max_overlap: float = 0.0
    next_restart: int = 0  # step (since release) at or after which the next restart is due
    #: theta's running spin sum (rad/s, one term per step) is ``spin_offset`` plus the running
    #: mean times the terms it has counted since step ``spin_from`` (a resumed run's fix counts
    #: its setup step too, which ``spin_offset`` takes back out); None: the release's own fix,
    #: counting from step 0
    spin_offset: list[float] | None = None
    spin_from: int = 0
    #: 3D: each marker's angle atan2(dz, dx) about its intruder's centre (rad, LAMMPS x-z), at
    #: the release and, unwrapped, at the last sample
    marker_start_rad: list[float] | None = None
    marker_turn_rad: list[float] | None = None
    steps_run: int = 0  # by earlier processes of this run (a resumed one)
    #: simulated times (s since release) at which this run resumed from a restart: a resumed
    #: run is another realisation of its seed, not its trajectory (docs/restarts.md)
    resumed_at_s: list[float] = field(default_factory=list)
    engine_cpu_s: float = 0.0
    cpu_s: float = 0.0
    #: the far field (release.freeze_beyond_m; simulate.far_field): the intruders' centres (m)
    #: at its last definition, and the held, apart and all grains' counts at each
    freeze_centers_m: list[list[float]] | None = None
    frozen_counts: list[list[int]] = field(default_factory=list)

    def to_json(self) -> dict[str, Any]:
        data = {k: v for k, v in asdict(self).items() if k not in ("samples", "run", "placed")}
        return {**data, "samples": self.samples.to_json(), "run": asdict(self.run),
                "placed": asdict(self.placed)}

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> ReleaseState:
        return cls(**{**data, "samples": Samples.from_json(data["samples"]),
                      "run": run_status.RunState(**data["run"]),
                      "placed": Placement.from_json(data["placed"])})

    def theta(self, sign: float, mean_spin: np.ndarray, dt_s: float) -> np.ndarray:
        """Rotation since release from the running spin mean (exactly the integral per step)."""
        if self.steps == 0:
            return np.zeros(len(mean_spin))
        if self.spin_offset is None:
            return sign * mean_spin * (self.steps + 1) * dt_s
        return sign * self.spin_sum(mean_spin) * dt_s

    def marker_theta(self, sign: float, angle_rad: np.ndarray) -> np.ndarray:
        """Rotation since release from the markers' angles now (3D).

        Each angle is unwrapped against the last sample's: a clump turns far less than half a
        turn between samples (tens of rad/s at most over 1 ms).  A positive spin about LAMMPS's
        +y (``sign`` +1 in 3D) turns the x-z angle the other way, hence the minus."""
        if self.marker_turn_rad is None:
            self.marker_start_rad = angle_rad.tolist()
            self.marker_turn_rad = angle_rad.tolist()
        last = np.array(self.marker_turn_rad)
        turn = last + (angle_rad - last + np.pi) % (2 * np.pi) - np.pi
        self.marker_turn_rad = turn.tolist()
        return -sign * (turn - np.array(self.marker_start_rad))

    def spin_sum(self, mean_spin: np.ndarray) -> np.ndarray:
        """The per-step spin sum since the release, from the running mean read now."""
        if self.spin_offset is None:
            return mean_spin * (self.steps + 1)
        return np.array(self.spin_offset) + mean_spin * (self.steps - self.spin_from + 1)


def _resume(sim: Simulation, model: Model, scene: Scene, width: float,
            checkpoint: Checkpoint) -> ReleaseState:
    """Rebuild the run from a restart: LAMMPS keeps atoms, groups, contact history and (in its
    ``.rigid`` file) the bodies; computes, variables and fixes are re-created in their order."""
    state = ReleaseState.from_json(checkpoint.state)
    n = len(state.placed.centers)
    sim.commands(read_restart_commands(model, str(checkpoint.restart_file))
                 + interaction_commands(model, width) + air_drag_commands(model))
    sim.commands(intruder_observer_commands(model, n))
    bodies = rigid_bodies(model, n, scene.rigid)
    if bodies:
        sim.commands(rigid_body_commands(model, str(checkpoint.rigid_file), bodies))
    sim.commands(guard_commands(model, state.placed.radii, width))
    far_field.setup(sim, model, scene, resumed=True)
    sim.setup_from_restart(checkpoint.forces(), disc=model.dimension == 2)
    if not state.placed.marker_ids:
        # the new mean_spin has counted the restart step at setup, which the saved sum has
        state.spin_offset = (np.array(state.spin_offset)
                             - sim.fix_values("mean_spin", n)).tolist()
        state.spin_from = state.steps
    sim.steps_run = state.steps_run
    state.resumed_at_s.append(state.steps * model.time_step_s)
    return state


def release_run(model: Model, scene: Scene, seed: int, bed_path: str | Path,
                output_path: str | Path, log_path: str | Path | None = None,
                snapshot_dir: str | Path | None = None,
                extra_attrs: dict[str, Any] | None = None,
                enforce_step_bound: bool = True, restarts: bool = True) -> dict[str, Any]:
    """Run one (model, scene, seed) release and write its trajectory netCDF; return its attrs.

    The step is checked against the analytic bounds before anything starts; stability sweeps pass
    ``enforce_step_bound=False`` to run past the bound and record how the run fails.  With
    ``restarts`` (and ``model.restart.interval_s`` set) the run writes restarts beside its
    output and, if an earlier process of the same run left one, resumes from it.
    """
    bounds = check_time_step(model) if enforce_step_bound else step_bounds(model)
    scene = modelled_scene(model, scene)
    cpu_start = time.process_time()
    rel = model.release
    axis = model.vertical_axis
    width = scene_cell_width_m(model, scene)
    check_data_file(bed_path)
    movie = snapshot_dir is not None and rel.movie_interval_s
    store = None
    if restarts and model.restart.interval_s and not movie:
        store = RestartStore(output_path, model_identity(model), asdict(scene), seed,
                             enforce_step_bound, snapshot_dir is not None, file_digest(bed_path))
        store.clear_stale()
    checkpoint = store.latest() if store else None
    snapshots_to = store.staging if store else snapshot_dir
    snapshots_to = None if snapshot_dir is None else Path(snapshots_to)
    with Simulation(log_path, append=checkpoint is not None) as sim:
        if checkpoint is None:
            sim.commands(read_bed_commands(model, str(bed_path))
                         + interaction_commands(model, width) + air_drag_commands(model))
            bed_mass = float(np.sum(sim.particles().masses))
            placed = place_intruders(sim, model, scene, Path(log_path or output_path).with_suffix(
                ".rigid"), width)
            far_field.setup(sim, model, scene, resumed=False)
            if snapshots_to is not None:
                snapshots_to.mkdir(parents=True, exist_ok=True)
                if movie:
                    sim.commands(dump_commands(str(Path(snapshot_dir) / "movie.dump"),
                                               model.steps(rel.movie_interval_s)))
            total_mass = bed_mass + sum(i.mass_kg for i in scene.intruders)
            state = ReleaseState(
                placed, sim.natoms, total_mass * GRAVITY_M_S2 * model.container.height_m,
                sorted(rel.snapshot_times_s) if snapshot_dir is not None else [])
        else:
            state = _resume(sim, model, scene, width, checkpoint)
        centers, radii = state.placed.centers, state.placed.radii
        steps_per_sample = model.steps(rel.sample_interval_s)
        restart_every = model.steps(model.restart.interval_s) if store else 0
        if checkpoint is None:
            state.next_restart = restart_every
        n = len(centers)
        atom_ranges = (intruder_atom_ranges(model, state.placed.first_id, scene)
                       if model.dimension == 3 and rel.plate_forces else [])
        # the per-intruder variables of lammps_input.intruder_commands, and the clockwise sign
        names = {v: [f"{v}_{k}" for k in range(n)] for v in ("ix", "iz", "ivx", "ivz", "iw")}
        sign = clockwise_sign(model)
        unit = "s simulated at most" if rel.stop_at_rest else "s simulated"
        progress = Progress(sim.note, f"release {scene.name}", rel.t_max_s, unit,
                            done=state.steps * model.time_step_s, steps=sim.steps_run,
                            terminal=sim.tell,
                            terminal_label=f"release {model.name} {scene.name} seed {seed}")
        if checkpoint is not None:
            progress.resumed()
        sampling = checkpoint is None  # a resumed run has its last sample already
        while True:
            if sampling and _sample(sim, model, state, names, sign, width, axis,
                                    snapshots_to, cpu_start, atom_ranges):
                break
            sampling = True
            progress.update(state.steps * model.time_step_s, sim.steps_run)
            if store and state.steps and state.steps >= state.next_restart:
                state.next_restart = state.steps + restart_every
                store.save(sim, state.steps, _saved(state, sim, cpu_start))
            far_field.update(sim, model, scene, state)
            try:
                # fewer steps when the guard (lammps_input.guard_commands) saw an intruder reach
                # the bottom or leave the cell: the next sample is taken right there
                state.steps += sim.run(steps_per_sample)
            except Exception as error:  # LAMMPS stops on non-numeric coordinates and the like
                t = state.steps * model.time_step_s
                state.run.fail("unstable", f"LAMMPS stopped at t = {t:.4g} s: {error}")
                break
        engine_cpu = state.engine_cpu_s + parallel.total(sim.engine_cpu_s)
        steps = sim.steps_run
        natoms = sim.natoms
    arrays = state.samples.as_arrays(n)
    placed = state.placed
    motion = _trailing_motion(state, rel.rest_hold_s)
    attrs = {
        "scene": scene.name, "model": model.name, "seed": seed, "status": state.run.status,
        "status_detail": state.run.detail, "stop_reason": state.run.stop_reason,
        "steps": steps, "time_step_s": model.time_step_s,
        "cpu_s": state.cpu_s + parallel.total(time.process_time() - cpu_start),
        "engine_cpu_s": engine_cpu, "mpi_tasks": parallel.size(),
        "particles": natoms, "grains_removed": placed.removed,
        "cell_width_m": width, "grains_cut": placed.cut,
        "surface_height_m": placed.surface_m,
        "rigid": int(scene.rigid), "max_overlap_fraction": state.max_overlap,
        "contact_time_s": bounds.contact_time_s, "rayleigh_time_s": bounds.rayleigh_time_s,
        "step_verdict": bounds.verdict,
        # "final" means at rest: whether the intruders were, by the release's rest rule, when
        # the run ended (a run capped at t_max while moving is kept for its time series only)
        "at_rest": int(rest.at_rest(motion, rel.rest_displacement_m)),
        "trailing_motion_m": motion,
        # blank-separated; empty: the run went through in one process (its seed's own trajectory)
        "resumed_at_s": " ".join(f"{t:.6g}" for t in state.resumed_at_s),
        **far_field.run_attrs(model, state),
        **(extra_attrs or {}),
    }
    ds = run_dataset(np.array(state.samples.time_s), scene.labels, arrays,
                     x0_m=np.array([c[0] for c in centers]),
                     z0_m=np.array([c[1] for c in centers]),
                     mass_kg=np.array([i.mass_kg for i in scene.intruders]), attrs=attrs,
                     radius_m=np.array(radii))
    write_atomic(ds, output_path)
    if store and parallel.is_root():
        if snapshot_dir is not None:
            Path(snapshot_dir).mkdir(parents=True, exist_ok=True)
            for staged in sorted(store.staging.glob("*")):
                os.replace(staged, Path(snapshot_dir) / staged.name)
        store.remove()
    return attrs


def _saved(state: ReleaseState, sim: Simulation, cpu_start: float) -> dict[str, Any]:
    """The state to save with a restart, with the counters of this process folded in and the
    spin integral taken from the running mean now."""
    data = state.to_json()
    if not state.placed.marker_ids:
        total = state.spin_sum(sim.fix_values("mean_spin", len(state.placed.centers)))
        data.update(spin_offset=total.tolist(), spin_from=state.steps)
    data.update(steps_run=sim.steps_run,
                engine_cpu_s=state.engine_cpu_s + parallel.total(sim.engine_cpu_s),
                cpu_s=state.cpu_s + parallel.total(time.process_time() - cpu_start))
    return data


def _trailing_motion(state: ReleaseState, hold_s: float) -> float:
    """The intruders' largest excursion over the trailing window
    (:mod:`intruders.simulate.rest`)."""
    times = state.samples.time_s
    if not times:
        return float("nan")
    # the window's samples only (and one before it), not the whole record at every sample
    first = max(0, bisect.bisect_left(times, times[-1] - hold_s - 1e-12) - 1)
    values = {k: np.array(state.samples.values[k][first:]) for k in ("x_m", "z_m", "theta_rad")}
    return rest.trailing_motion_m(np.array(times[first:]), values["x_m"], values["z_m"],
                                  values["theta_rad"], np.array(state.placed.radii), hold_s)


def intruder_atom_ranges(model: Model, first_id: int, scene: Scene) -> list[tuple[int, int]]:
    """Each intruder's atom ids as [first, last + 1): created one intruder after the other
    (:func:`intruders.kernel.lammps_input.intruder_commands`)."""
    ranges, atom_id = [], first_id
    for member in scene.intruders:
        count = len(intruder_atom_offsets(model, member.radius_m, member.length_m)[0])
        ranges.append((atom_id, atom_id + count))
        atom_id += count
    return ranges


def _plate_sample(sim: Simulation, particles: Any,
                  atom_ranges: list[tuple[int, int]]) -> dict[str, np.ndarray]:
    """The plates' force on each intruder, its centre's y and its axis's tilt
    (``release.plate_forces``; none otherwise).  The axis is the principal direction of the
    clump's atoms whose spread differs from the other two (a cylinder spreads alike in every
    direction across its axis); the tilt is its angle from the plates' normal, y."""
    if not atom_ranges:  # none unless release.plate_forces in 3D (release_run)
        return {}
    tilt = []
    for start, stop in atom_ranges:
        atoms = particles.positions[np.searchsorted(particles.ids, np.arange(start, stop))]
        atoms = atoms - atoms.mean(axis=0)
        spread, vectors = np.linalg.eigh(atoms.T @ atoms)  # ascending
        # an axisymmetric body spreads equally across its axis: the axis is the odd one out
        along = 0 if spread[1] - spread[0] > spread[2] - spread[1] else 2
        tilt.append(float(np.arccos(min(1.0, abs(vectors[1, along])))))
    tilt = np.array(tilt)
    ids = range(len(atom_ranges))
    return {"plate_fx_N": sim.variables([f"ipx_{k}" for k in ids]),
            "plate_fz_N": sim.variables([f"ipz_{k}" for k in ids]),
            "plate_squeeze_N": sim.variables([f"ipn_{k}" for k in ids]),
            "y_m": sim.variables([f"iy_{k}" for k in ids]), "tilt_rad": tilt}


def _sample(sim: Simulation, model: Model, state: ReleaseState, names: dict[str, list[str]],
            sign: float, width: float, axis: int, snapshots_to: Path | None,
            cpu_start: float, atom_ranges: list[tuple[int, int]]) -> bool:
    """Take the sample at the current step, check the run; True when the run must stop."""
    rel = model.release
    radii = state.placed.radii
    if not state.steps:
        sim.run(0)  # sets up the fixes that act on the new intruders
    p = sim.particles()
    t = state.steps * model.time_step_s
    if sim.natoms < state.start_atoms:
        state.run.fail("lost_atoms", f"{state.start_atoms - sim.natoms} particles lost at "
                       f"t = {t:.4g} s")
        return True
    pos = np.column_stack([sim.variables(names["ix"]), sim.variables(names["iz"])])
    vel = np.column_stack([sim.variables(names["ivx"]), sim.variables(names["ivz"])])
    omega_cw = sign * sim.variables(names["iw"])
    markers = state.placed.marker_ids
    if markers:
        pairs = np.searchsorted(p.ids, markers)  # (intruder, 2): rows of p
        at = 0.5 * (p.positions[pairs[:, 0]] + p.positions[pairs[:, 1]])
        theta_cw = state.marker_theta(sign, np.arctan2(at[:, axis] - pos[:, 1],
                                                       at[:, 0] - pos[:, 0]))
    else:
        theta_cw = state.theta(sign, sim.fix_values("mean_spin", len(radii)),
                               model.time_step_s)
    pending = state.pending_snapshots
    while pending and t >= pending[0] - rel.sample_interval_s / 2:
        sim.commands(snapshot_commands(str(snapshots_to / f"t{pending.pop(0):.3f}s.dump")))
    state.samples.add(t, x_m=pos[:, 0], z_m=pos[:, 1], theta_rad=theta_cw,
                      vx_m_s=vel[:, 0], vz_m_s=vel[:, 1], omega_rad_s=omega_cw,
                      **_plate_sample(sim, p, atom_ranges))
    lowest = float(np.min(pos[:, 1] - np.array(radii)))
    if rel.bottom_gap_m is not None and lowest < rel.bottom_gap_m:
        # it reached the bottom of the cell (the paper's 4x drop does); resting there it
        # would pinch the last grains against the floor, which says nothing more
        state.run.stop_reason = "bottom"
        return True
    grains = p.types == GRAIN_TYPE
    overlap = run_status.deepest_overlap_fraction(
        p.positions[:, [0, axis]], p.radii, grains, pos, np.array(radii), width,
        positions=p.positions if model.dimension == 3 else None)
    state.max_overlap = max(state.max_overlap, overlap)
    verdict = run_status.classify_sample(
        positions=p.positions, natoms=sim.natoms, start_atoms=state.start_atoms,
        kinetic_energy_J=sim.kinetic_energy_J(), energy_cap_J=state.energy_cap_J,
        intruder_positions=pos, width_m=width,
        overlap_fraction=overlap, max_overlap_fraction=rel.max_overlap_fraction,
    )
    if verdict is not None:
        state.run.fail(*verdict)
        return True
    resting = rest.at_rest(_trailing_motion(state, rel.rest_hold_s), rel.rest_displacement_m)
    if rel.stop_at_rest and t >= rel.t_min_s and resting:
        state.run.stop_reason = "rest"
        return True
    if t >= rel.t_max_s - 1e-12:
        state.run.stop_reason = "t_max"
        if not resting:
            state.run.detail = (f"still moving at t_max = {rel.t_max_s:g} s (by more than "
                                f"{rel.rest_displacement_m:g} m over the last "
                                f"{rel.rest_hold_s:g} s: trailing_motion_m)")
        return True
    cpu = state.cpu_s + time.process_time() - cpu_start
    if rel.max_cpu_s is not None and parallel.any_rank(cpu > rel.max_cpu_s):
        state.run.fail("timeout", f"CPU budget of {rel.max_cpu_s:g} s spent at t = {t:.4g} s")
        return True
    return False
