"""Where a scene's intruders start on a relaxed bed: the free surface under the scene, the
grains they would overlap (removed), the cell's cut, and the intruders created at rest with the
mass the model gives them (the release's first step: :mod:`intruders.simulate.release`)."""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from intruders.kernel import parallel
from intruders.kernel.lammps_input import (
    delete_commands,
    guard_commands,
    intruder_commands,
    marker_atom_ids,
    rigid_bodies,
    rigid_body_commands,
    rigid_body_infile,
)
from intruders.kernel.simulation import Simulation
from intruders.models import Model
from intruders.scenes import Scene
from intruders.simulate.bed_state import surface_height_m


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
class Placement:
    """Where a scene's intruders start on a given bed, and what was removed to put them there."""

    surface_m: float
    centers: list[tuple[float, float]]
    radii: list[float]
    removed: int
    first_id: int
    cut: int = 0
    #: per intruder, the two clump atoms whose midpoint's angle about the centre of mass is its
    #: rotation (3D; :func:`intruders.kernel.lammps_input.marker_atom_ids`)
    marker_ids: list[list[int]] = field(default_factory=list)

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> Placement:
        return cls(**{**data, "centers": [tuple(c) for c in data["centers"]]})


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
        if parallel.is_root():  # LAMMPS reads it on rank 0
            rigid_file.write_text(rigid_body_infile(model, bodies, centers, radii, masses,
                                                    lengths))
        sim.commands(rigid_body_commands(model, str(rigid_file), bodies))
    sim.commands(guard_commands(model, radii, width_m))
    return Placement(surface, centers, radii, len(doomed), first_id, len(cut),
                     marker_atom_ids(model, first_id, radii, lengths))


def modelled_scene(model: Model, scene: Scene) -> Scene:
    """The scene with each intruder's mass as the model makes it (``Model.intruder_mass_kg``):
    what is placed, weighed and recorded in the run's ``mass_kg``."""
    return replace(scene, intruders=tuple(
        replace(i, mass_kg=model.intruder_mass_kg(i.mass_kg)) for i in scene.intruders))
