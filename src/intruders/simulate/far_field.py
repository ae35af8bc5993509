"""The far field held still during a release (``release.freeze_beyond_m``).

Grains far from every intruder hardly move, yet cost as much as any: their contacts are listed and
evaluated and they are integrated every step.  Here those farther than ``freeze_beyond_m`` (m)
from every intruder's surface are *held*: out of the time integration, at rest.  Those a margin
farther still (:data:`MARGIN_FRACTION` of it) are also *apart*: contacts between two of them leave
the neighbour list, so neither the list nor the pair style touches them.  Held grains keep their
contacts with moving ones: they push on them as a rough static boundary.  The commands are
:func:`intruders.kernel.lammps_input.freeze_commands`'s.

When it is redefined.  At a sample, when any intruder's centre has moved by the margin since the
last definition (and at the release's first chunk): a redefinition costs a few group commands and
no neighbour build of its own, so its rate is bounded by the intruders' travel (a whole-cell
release, ~20 cm of sink at a 12 cm reach: about 13 redefinitions) and it stops once they rest.

Why no build is forced.  The release runs chunks with ``run N pre no``: no setup, so nothing
rebuilds the neighbour list between chunks, and ``neigh_modify check no`` for one step would build
without storing the positions the next distance check compares against.  So a changed exclusion
takes effect at the list's next ordinary build, and the sets keep every grain whose contacts may
still be missing held:

- a grain apart at the last definition stays held at this one (apart grains are a subset of held
  ones), so a grain that moves again has had all its contacts in the list for at least one build,
  and the forces of its first step are complete;
- a build does happen between two definitions: an intruder atom moves by at least the margin
  (its body's centre did), which :func:`check_margin` keeps above the skin, and LAMMPS rebuilds
  once any atom has moved half the skin since the last build.

Physics of a held grain.  Its velocity and spin are set to zero when it is held (a far grain
moves at micrometres per second; the energy taken is that of its jitter).  Contacts between two
apart grains lose their tangential history (the Mindlin spring's displacement, m) when they leave
the list: they re-enter it, at a later build, as fresh contacts with zero tangential force, while
both grains are still held (so the normal force, from the overlap alone, is the same as before).
Once moving they first slip by at most mu F_n / k_t = mu (2 - nu) / (3 (1 - nu)) delta_n before
friction holds again (Hertz-Mindlin, equal grains): 0.4 delta_n at mu = 0.5, nu = 0.29, for an
overlap delta_n of micrometres under these beds.  Rolling resistance, where a model has it, loses
its history alike.  The walls' contacts keep theirs (the wall fix acts on every grain).
"""

from __future__ import annotations

import math
from typing import Any, Protocol

import numpy as np

from intruders.kernel.lammps_input import (
    freeze_commands,
    freeze_setup_commands,
    rigid_bodies,
)
from intruders.kernel.simulation import Simulation
from intruders.models import Model
from intruders.scenes import Scene


class ReleaseState(Protocol):
    """What the far field reads and keeps of the release's state (``simulate.release``, which
    imports this module: a protocol, not an import, keeps the two free of a circle)."""

    samples: Any
    placed: Any
    freeze_centers_m: list[list[float]] | None
    frozen_counts: list[list[int]]


#: the margin (of ``freeze_beyond_m``) between held and apart grains, and the intruders' travel
#: that redefines the sets: 1/8 keeps the held-but-listed band thin (at 12 cm: 1.5 cm, three of
#: the whole cell's largest grains) while the travel between definitions is far above the skin
MARGIN_FRACTION = 0.125
#: how many skins the margin must span (:func:`check_margin`): the travel that redefines the sets
#: then moves an intruder atom by more than the half skin that triggers a build, with room
SKINS_PER_MARGIN = 2.0


def margin_m(model: Model) -> float:
    """The margin (m) between held and apart grains (0 without the knob)."""
    reach = model.release.freeze_beyond_m
    return 0.0 if reach is None else MARGIN_FRACTION * reach


def check_margin(model: Model) -> str | None:
    """Why the model's reach is too short for the rule above (None when it is not)."""
    skin = model.engine.neighbor_skin_m
    if model.release.freeze_beyond_m is not None and margin_m(model) < SKINS_PER_MARGIN * skin:
        least = SKINS_PER_MARGIN * skin / MARGIN_FRACTION
        return (f"must be at least {least:g} m: its margin ({MARGIN_FRACTION:g} of it) must span "
                f"{SKINS_PER_MARGIN:g} neighbour skins (engine.neighbor_skin_m = {skin:g} m), "
                "so that the neighbour list is rebuilt between two redefinitions of the far field")
    return None


def integrated_group(model: Model, scene: Scene) -> str:
    """The group the free integrator moves without the knob (``free`` beside rigid bodies)."""
    return "free" if rigid_bodies(model, len(scene.intruders), scene.rigid) else "all"


def setup(sim: Simulation, model: Model, scene: Scene, resumed: bool) -> None:
    """Exclusion and integrator on the far field's groups, before the first setup."""
    sim.commands(freeze_setup_commands(model, integrated_group(model, scene), resumed))


def due(model: Model, last_centers_m: list[list[float]] | None, centers_m: np.ndarray) -> bool:
    """Whether the far field must be redefined around the intruders at ``centers_m`` (m)."""
    if model.release.freeze_beyond_m is None:
        return False
    if last_centers_m is None:
        return True
    moved = np.hypot(*(centers_m - np.array(last_centers_m)).T)
    return bool(np.max(moved) >= margin_m(model))


def redefine(sim: Simulation, model: Model, scene: Scene, centers_m: np.ndarray,
             radii_m: list[float]) -> tuple[int, int, int]:
    """Redefine the held and apart grains around ``centers_m``; return their counts and the
    grains'."""
    centers = [(float(x), float(z)) for x, z in centers_m]
    sim.commands(freeze_commands(model, centers, radii_m, integrated_group(model, scene),
                                 margin_m(model)))
    counts = sim.variables(["n_frozen", "n_apart", "n_grains"])
    return tuple(int(round(c)) for c in counts)  # type: ignore[return-value]


def update(sim: Simulation, model: Model, scene: Scene, state: ReleaseState) -> None:
    """Before a chunk: redefine the far field around the last sample's intruders where due,
    keeping in the release state what a resumed run needs to redefine it alike (the centres
    of the last definition; the groups themselves are in the restart)."""
    values = state.samples.values
    centers = np.column_stack([values["x_m"][-1], values["z_m"][-1]])
    if due(model, state.freeze_centers_m, centers):
        state.frozen_counts.append(list(redefine(sim, model, scene, centers,
                                                 state.placed.radii)))
        state.freeze_centers_m = centers.tolist()


def run_attrs(model: Model, state: ReleaseState) -> dict[str, Any]:
    """What a run file says of its far field (nothing without the knob: files unchanged)."""
    if model.release.freeze_beyond_m is None:
        return {}
    return {"far_field_redefinitions": len(state.frozen_counts),
            "far_field_held_fraction": held_fraction(state.frozen_counts)}


def held_fraction(counts: list[list[int]]) -> float:
    """The mean fraction of the grains held over the redefinitions (NaN without any)."""
    if not counts:
        return math.nan
    return float(np.mean([held / max(grains, 1) for held, _, grains in counts]))
