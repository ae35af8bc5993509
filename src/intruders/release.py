"""Release a scene's intruders onto a relaxed bed and record their trajectories.

Steps: read the relaxed bed; find the free surface under the scene's footprint; remove grains the
intruders would overlap; create the intruders at rest; run in sampling chunks until the intruders
rest or ``release.t_max_s``; write one netCDF.  Every run ends with a classified status
(:mod:`intruders.status`) instead of a crash or silent NaNs.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from intruders import status as run_status
from intruders.bed import surface_height_m
from intruders.lammps_input import (
    GRAIN_TYPE,
    clockwise_sign,
    delete_commands,
    dump_commands,
    interaction_commands,
    intruder_commands,
    read_bed_commands,
    rigid_bodies,
    rigid_body_commands,
    rigid_body_infile,
    snapshot_commands,
)
from intruders.models import GRAVITY_M_S2, Model
from intruders.scenes import Scene
from intruders.simulation import Simulation
from intruders.stability import check_time_step, step_bounds
from intruders.trajectory import VARIABLES, run_dataset, write_atomic


def overlapping_grains(positions: np.ndarray, radii: np.ndarray,
                       centers: list[tuple[float, float]],
                       intruder_radii: list[float]) -> np.ndarray:
    """Indices of grains (rows of ``positions``: x, vertical) overlapping any intruder disk."""
    doomed = np.zeros(len(radii), dtype=bool)
    for (cx, cz), radius in zip(centers, intruder_radii, strict=True):
        distance = np.hypot(positions[:, 0] - cx, positions[:, 1] - cz)
        doomed |= distance < radius + radii
    return np.nonzero(doomed)[0]


def grains_beyond(x: np.ndarray, radii: np.ndarray, width_m: float) -> np.ndarray:
    """Indices of grains that reach past a wall at ``width_m`` (removed when the cell is cut)."""
    return np.nonzero(x + radii > width_m)[0]


def scene_cell_width_m(model: Model, scene: Scene) -> float:
    """Width of the cell the scene is released in (the container, or its cut: ``cut_beyond_m``)."""
    far_edge = max(i.x0_m + 2 * i.radius_m for i in scene.intruders)
    return model.release.cell_width_m(model.container.width_m, far_edge)


@dataclass
class Samples:
    """Accumulates intruder samples over time."""

    time_s: list[float] = field(default_factory=list)
    values: dict[str, list[np.ndarray]] = field(
        default_factory=lambda: {name: [] for name in VARIABLES})

    def add(self, t: float, **arrays: np.ndarray) -> None:
        self.time_s.append(t)
        for name, value in arrays.items():
            self.values[name].append(np.asarray(value, dtype=float))

    def as_arrays(self, n_intruders: int) -> dict[str, np.ndarray]:
        """Arrays (time, intruder), well shaped even if a run failed before its first sample."""
        return {name: np.array(v, dtype=float).reshape(len(self.time_s), n_intruders)
                for name, v in self.values.items()}


@dataclass
class Placement:
    """Where a scene's intruders start on a given bed, and what was removed to put them there."""

    surface_m: float
    centers: list[tuple[float, float]]
    radii: list[float]
    removed: int
    first_id: int
    cut: int = 0


def place_intruders(sim: Simulation, model: Model, scene: Scene, rigid_file: Path,
                    width_m: float) -> Placement:
    """Find the free surface under the scene, remove overlapped grains (and those beyond the
    right wall of a cell cut to ``width_m``), create the intruders."""
    axis = model.vertical_axis
    particles = sim.particles()
    span = (min(i.x0_m for i in scene.intruders),
            max(i.x0_m + 2 * i.radius_m for i in scene.intruders))
    surface = surface_height_m(particles, model, span)
    centers = [(i.center_x_m, i.center_z_m(surface)) for i in scene.intruders]
    radii = [i.radius_m for i in scene.intruders]
    masses = [i.mass_kg for i in scene.intruders]
    doomed = overlapping_grains(particles.positions[:, [0, axis]], particles.radii, centers, radii)
    # only a cut cell loses grains: in the whole container, grains pressed into the right wall
    # reach past it by their contact overlap and must stay
    cut = (grains_beyond(particles.positions[:, 0], particles.radii, width_m)
           if width_m < model.container.width_m else np.array([], dtype=int))
    cut = np.setdiff1d(cut, doomed)
    sim.commands(delete_commands([int(particles.ids[k]) for k in np.concatenate([doomed, cut])]))
    # create_atoms numbers new atoms from the largest id left after the deletion
    first_id = int(sim.particles().ids.max()) + 1
    lengths = [i.length_m for i in scene.intruders]
    sim.commands(intruder_commands(model, first_id, centers, radii, masses, lengths))
    bodies = rigid_bodies(model, len(centers), scene.rigid)
    if bodies:
        rigid_file.write_text(rigid_body_infile(model, bodies, centers, radii, masses, lengths))
        sim.commands(rigid_body_commands(model, str(rigid_file), bodies))
    return Placement(surface, centers, radii, len(doomed), first_id, len(cut))


def release_run(model: Model, scene: Scene, seed: int, bed_path: str | Path,
                output_path: str | Path, log_path: str | Path | None = None,
                snapshot_dir: str | Path | None = None,
                extra_attrs: dict[str, Any] | None = None,
                enforce_step_bound: bool = True) -> dict[str, Any]:
    """Run one (model, scene, seed) release and write its trajectory netCDF; return its attrs.

    The step is checked against the analytic bounds before anything starts; stability sweeps pass
    ``enforce_step_bound=False`` to run past the bound and record how the run fails.
    """
    bounds = check_time_step(model) if enforce_step_bound else step_bounds(model)
    cpu_start = time.process_time()
    rel = model.release
    axis = model.vertical_axis
    width = scene_cell_width_m(model, scene)
    with Simulation(log_path) as sim:
        sim.commands(read_bed_commands(model, str(bed_path)) + interaction_commands(model, width))
        bed_mass = float(np.sum(sim.particles().masses))
        placed = place_intruders(sim, model, scene, Path(log_path or output_path).with_suffix(
            ".rigid"), width)
        centers, radii = placed.centers, placed.radii
        pending_snapshots = sorted(rel.snapshot_times_s) if snapshot_dir is not None else []
        if snapshot_dir is not None:
            Path(snapshot_dir).mkdir(parents=True, exist_ok=True)
            if rel.movie_interval_s:
                sim.commands(dump_commands(str(Path(snapshot_dir) / "movie.dump"),
                                           model.steps(rel.movie_interval_s)))
        start_atoms = sim.natoms
        total_mass = bed_mass + sum(i.mass_kg for i in scene.intruders)
        energy_cap = total_mass * GRAVITY_M_S2 * model.container.height_m
        steps_per_sample = model.steps(rel.sample_interval_s)
        samples = Samples()
        state = run_status.RunState()
        rest_since: float | None = None
        max_overlap = 0.0
        steps_since_release = 0
        n = len(centers)
        # the per-intruder variables of lammps_input.intruder_commands, and the clockwise sign
        names = {v: [f"{v}_{k}" for k in range(n)] for v in ("ix", "iz", "ivx", "ivz", "iw")}
        sign = clockwise_sign(model)
        while True:
            if not steps_since_release:
                sim.run(0)  # sets up the fixes that act on the new intruders
            p = sim.particles()
            t = steps_since_release * model.time_step_s
            if sim.natoms < start_atoms:
                state.fail("lost_atoms", f"{start_atoms - sim.natoms} particles lost at "
                           f"t = {t:.4g} s")
                break
            pos = np.column_stack([sim.variables(names["ix"]), sim.variables(names["iz"])])
            vel = np.column_stack([sim.variables(names["ivx"]), sim.variables(names["ivz"])])
            omega_cw = sign * sim.variables(names["iw"])
            mean_spin = sim.fix_values("mean_spin", n)
            theta_cw = sign * mean_spin * (steps_since_release + 1) * model.time_step_s
            if steps_since_release == 0:
                theta_cw = np.zeros(n)
            while pending_snapshots and t >= pending_snapshots[0] - rel.sample_interval_s / 2:
                sim.commands(snapshot_commands(
                    str(Path(snapshot_dir) / f"t{pending_snapshots.pop(0):.3f}s.dump")))
            samples.add(t, x_m=pos[:, 0], z_m=pos[:, 1], theta_rad=theta_cw,
                        vx_m_s=vel[:, 0], vz_m_s=vel[:, 1], omega_rad_s=omega_cw)
            lowest = float(np.min(pos[:, 1] - np.array(radii)))
            if rel.bottom_gap_m is not None and lowest < rel.bottom_gap_m:
                # it reached the bottom of the cell (the paper's 4x drop does); resting there it
                # would pinch the last grains against the floor, which says nothing more
                state.stop_reason = "bottom"
                break
            grains = p.types == GRAIN_TYPE
            overlap = run_status.deepest_overlap_fraction(
                p.positions[:, [0, axis]], p.radii, grains, pos, np.array(radii), width,
                positions=p.positions if model.dimension == 3 else None)
            max_overlap = max(max_overlap, overlap)
            verdict = run_status.classify_sample(
                positions=p.positions, natoms=sim.natoms, start_atoms=start_atoms,
                kinetic_energy_J=sim.kinetic_energy_J(), energy_cap_J=energy_cap,
                intruder_positions=pos, width_m=width,
                overlap_fraction=overlap, max_overlap_fraction=rel.max_overlap_fraction,
            )
            if verdict is not None:
                state.fail(*verdict)
                break
            speed = np.max(np.hypot(vel[:, 0], vel[:, 1]) + np.abs(omega_cw) * np.array(radii))
            if rel.stop_at_rest and t >= rel.t_min_s and speed < rel.rest_speed_m_s:
                rest_since = t if rest_since is None else rest_since
                if t - rest_since >= rel.rest_hold_s:
                    state.stop_reason = "rest"
                    break
            else:
                rest_since = None
            if t >= rel.t_max_s - 1e-12:
                state.stop_reason = "t_max"
                break
            if rel.max_cpu_s is not None and time.process_time() - cpu_start > rel.max_cpu_s:
                state.fail("timeout", f"CPU budget of {rel.max_cpu_s:g} s spent at t = {t:.4g} s")
                break
            try:
                sim.run(steps_per_sample)
            except Exception as error:  # LAMMPS stops on non-numeric coordinates and the like
                state.fail("unstable", f"LAMMPS stopped at t = {t:.4g} s: {error}")
                break
            steps_since_release += steps_per_sample
        engine_cpu = sim.engine_cpu_s
        steps = sim.steps_run
        natoms = sim.natoms
    arrays = samples.as_arrays(len(centers))
    attrs = {
        "scene": scene.name, "model": model.name, "seed": seed, "status": state.status,
        "status_detail": state.detail, "stop_reason": state.stop_reason,
        "steps": steps, "time_step_s": model.time_step_s,
        "cpu_s": time.process_time() - cpu_start, "engine_cpu_s": engine_cpu,
        "particles": natoms, "grains_removed": placed.removed,
        "cell_width_m": width, "grains_cut": placed.cut,
        "surface_height_m": placed.surface_m,
        "rigid": int(scene.rigid), "max_overlap_fraction": max_overlap,
        "contact_time_s": bounds.contact_time_s, "rayleigh_time_s": bounds.rayleigh_time_s,
        "step_verdict": bounds.verdict, **(extra_attrs or {}),
    }
    ds = run_dataset(np.array(samples.time_s), scene.labels, arrays,
                     x0_m=np.array([c[0] for c in centers]),
                     z0_m=np.array([c[1] for c in centers]),
                     mass_kg=np.array([i.mass_kg for i in scene.intruders]), attrs=attrs,
                     radius_m=np.array(radii))
    write_atomic(ds, output_path)
    return attrs
