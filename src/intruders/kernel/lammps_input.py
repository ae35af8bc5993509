"""The one place that writes LAMMPS input, for every model dimension and every stage.

Every function returns a list of LAMMPS commands; :mod:`intruders.kernel.simulation` feeds them to
the engine and keeps them in the run's log.  2D and 3D share all of it: only the box, the walls and
the vertical axis differ, decided here from ``model.dimension``.  It is longer than the project's
other modules on purpose: one module to audit for what may reach the engine (no config string
becomes a command: :mod:`intruders.safety`).

Units: LAMMPS ``units si`` (m, kg, s).  Atom type 1 is a grain, type 2 an intruder atom.
LAMMPS's 2D plane is x-y, so in 2D the vertical coordinate is y; in 3D it is z and y spans the
cell thickness between the front and back plates.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from intruders.kernel import native
from intruders.kernel.clumps import cylinder_clump
from intruders.kernel.contact_law import hertz_history
from intruders.kernel.engine import lammps_version
from intruders.models import GRAVITY_M_S2, Model
from intruders.safety import ENGINE_SUFFIXES, UnsafeTextError, lammps_path

GRAIN_TYPE = 1
INTRUDER_TYPE = 2


def _styled(model: Model, style: str) -> str:
    """Append the model's accelerator suffix (e.g. ``/omp``) to a style where asked."""
    suffix = model.engine.suffix
    if suffix and suffix not in ENGINE_SUFFIXES:
        raise UnsafeTextError(f"engine suffix {suffix!r} is none of {ENGINE_SUFFIXES}")
    return f"{style}/{suffix}" if suffix else style


def required_styles(model: Model) -> list[tuple[str, str]]:
    """Engine styles this model's input uses, as (category, style) pairs (the compiled kernel's
    pair style comes with its plugin, not with the engine: :func:`kernel_commands`)."""
    styles = [("atom", "sphere")]
    if model.engine.kernel != "compiled":
        styles.append(("pair", _styled(model, _pair_style_name(model))))
    styles += [
        *([] if _kernel_walls(model) else [("fix", "wall/gran")]),
        ("fix", "gravity"),
        ("fix", _styled(model, "nve/sphere")),
        ("fix", "ave/time"),
    ]
    if model.dimension == 2:
        styles.append(("fix", "enforce2d"))
    else:
        styles.append(("fix", "rigid"))  # every 3D intruder is a rigid clump
    return styles


def _pair_style_name(model: Model) -> str:
    if model.contact.pair_style != "granular":
        return "gran/hertz/history"
    return native.PAIR_STYLE if model.engine.kernel == "compiled" else "granular"


def kernel_commands(model: Model) -> list[str]:
    """Load the compiled kernel where the model runs on it (``engine.kernel: compiled``): first
    in every stage, before a box, a data file or a restart names its styles."""
    if model.engine.kernel != "compiled":
        return []
    return [f"plugin load {lammps_path(str(native.library_path(lammps_version())))}"]


def _rolling_args(model: Model) -> str:
    c = model.contact
    if c.rolling_friction <= 0:
        return ""
    return (f" rolling sds {c.rolling_stiffness_N_m:.8g} {c.rolling_damping_N_s_m:.8g} "
            f"{c.rolling_friction:.8g}")


def contact_args(model: Model, friction: float | None = None) -> str:
    """Arguments of the granular contact law shared by pair_coeff and fix wall/gran.

    ``hertz/material E e nu`` with ``damping tsuji`` or ``coeff_restitution`` (what each makes of e:
    :mod:`intruders.kernel.contact_law`), ``tangential mindlin NULL 1.0 mu``: Mindlin stiffness from
    E and nu, tangential damping equal to the normal one, Coulomb friction mu; optionally
    ``rolling sds`` resistance.  For ``hertz/history`` the same springs as Kn Kt gamma_n gamma_t.
    """
    c = model.contact
    mu = c.friction if friction is None else friction
    if c.pair_style == "hertz/history":
        return hertz_history(model).args(mu)
    return (
        f"{c.normal_model} {c.youngs_modulus_Pa:.8g} {c.restitution:.8g} {c.poisson_ratio:.8g} "
        f"tangential mindlin NULL 1.0 {mu:.8g} damping {c.damping}{_rolling_args(model)}"
    )


def pair_commands(model: Model) -> list[str]:
    """The pair style and its coefficients (grain-intruder friction where the model sets one)."""
    if model.contact.pair_style == "hertz/history":  # its coefficients are the style's arguments
        return [f"pair_style {_styled(model, 'gran/hertz/history')} {contact_args(model)}",
                "pair_coeff * *"]
    # the compiled kernel takes pair granular's arguments for the law it holds
    return [f"pair_style {_styled(model, _pair_style_name(model))}",
            f"pair_coeff * * {contact_args(model)}", *_intruder_pair_commands(model)]


def _kernel_walls(model: Model) -> bool:
    """Whether the kernel's own wall fix stands in for ``fix wall/gran`` (:func:`wall_commands`)."""
    return model.engine.kernel == "compiled" and not model.release.plate_forces


def wall_style(model: Model) -> str:
    """``fix wall/gran``'s force style and arguments for the model's walls."""
    style = "granular" if model.contact.pair_style == "granular" else "hertz/history"
    return f"{style} {_wall_args(model)}"


def _intruder_pair_commands(model: Model) -> list[str]:
    """Grain-intruder contacts with their own friction, when the model sets one.

    ``pair_coeff * 2`` covers grain-intruder and intruder-intruder pairs (contacts inside one
    rigid clump are excluded anyway); the walls keep ``wall_friction``.
    """
    mu = model.contact.intruder_friction
    if mu is None:
        return []
    return [f"pair_coeff * {INTRUDER_TYPE} {contact_args(model, friction=mu)}"]


def _wall_args(model: Model) -> str:
    return contact_args(model, friction=model.contact.wall_friction)


def preamble_commands(model: Model) -> list[str]:
    """Units, dimension, atom style and boundaries: what must precede a box or a data file."""
    # Open top: the vertical upper bound shrink-wraps (with the container height as minimum), so
    # grains splashed above the container are not lost; the walls and floor are fixed.
    boundary = "f fm p" if model.dimension == 2 else "f f fm"
    return [
        *kernel_commands(model),
        "units si",
        f"dimension {model.dimension}",
        "atom_style sphere",
        f"boundary {boundary}",
        "newton off",
        # MPI ranks split the width only: left to itself LAMMPS cuts the longest side, the
        # container's height, and the ranks above the bed hold no grains (2 ranks on a 3D slab
        # release: 1.0x the wall time of one; split across the width 1.7-1.9x, docs/benchmarks.md).
        # One rank: no effect.
        "processors * 1 1",
    ]


def box_bounds(model: Model) -> tuple[tuple[float, float], ...]:
    """The simulation box (m) along LAMMPS's x, y, z: the container and a margin.

    The box extends a margin beyond the walls, so a grain pressed into a wall stays in the box;
    one that crosses a wall by more than the margin is lost, which runs report as a failure."""
    c = model.container
    margin = 2.0 * model.bed.radius_max_m
    x = (-margin, c.width_m + margin)
    if model.dimension == 2:
        return x, (-margin, c.height_m), (-margin, margin)
    return x, (-margin, c.thickness_m + margin), (-margin, c.height_m)


def box_commands(model: Model) -> list[str]:
    """The preamble and the empty simulation box (the container)."""
    bounds = " ".join(f"{lo:.8g} {hi:.8g}" for lo, hi in box_bounds(model))
    return preamble_commands(model) + [f"region box block {bounds} units box",
                                       "create_box 2 box"]


def grain_data_text(model: Model, rows: np.ndarray) -> str:
    """A LAMMPS data file (``atom_style sphere``) of 3D grains at rest in the model's box.

    ``rows`` are (x, y, z, r) in m; each grain gets the bed's density (kg/m^3), hence its real
    mass.  Read with :func:`read_bed_commands`: one ``read_data`` instead of two commands per
    grain (``set atom`` scans every atom, quadratic in the grain count).
    """
    if model.dimension != 3:
        raise ValueError("grain_data_text writes 3D grains only")
    lines = ["LAMMPS data file: grains placed by intruders.simulate.bed (SI units)", "",
             f"{len(rows)} atoms", "2 atom types", ""]
    for (lo, hi), axis in zip(box_bounds(model), "xyz", strict=True):
        lines.append(f"{lo:.8g} {hi:.8g} {axis}lo {axis}hi")
    lines += ["", "Atoms # sphere", ""]
    rho = model.bed.density_kg_m3
    lines += [f"{k} {GRAIN_TYPE} {2 * r:.9g} {rho:.8g} {x:.9g} {y:.9g} {z:.9g}"
              for k, (x, y, z, r) in enumerate(rows, start=1)]
    return "\n".join(lines) + "\n"


def read_bed_commands(model: Model, data_path: str) -> list[str]:
    """Load a bed written by :func:`write_bed_commands` (a portable LAMMPS data file)."""
    return preamble_commands(model) + [f"read_data {lammps_path(data_path)}"]


def read_restart_commands(model: Model, restart_path: str) -> list[str]:
    """Load a restart written by ``write_restart``: box, atoms, groups, pair coefficients and
    per-atom contact history come from the file.  ``newton`` does not (the input script's
    setting wins, and its default is on), so it is set as every stage sets it."""
    return [*kernel_commands(model), "newton off", f"read_restart {lammps_path(restart_path)}"]


def write_bed_commands(data_path: str) -> list[str]:
    """Save the bed as a LAMMPS data file: text, portable across LAMMPS versions, and unlike a
    restart it lets later stages ``create_atoms`` (restarts carry per-atom contact history)."""
    return [f"write_data {lammps_path(data_path)} nocoeff nofix"]


def interaction_commands(model: Model, width_m: float | None = None) -> list[str]:
    """Neighbour lists, contacts, container walls, gravity, integration and time step.

    Used after ``create_box`` and after ``read_data`` alike, so every stage has the same physics.
    ``neighbor multi`` keeps the neighbour search cheap despite intruders ten times the grains.
    ``width_m`` puts the right wall nearer than the container's (a release's cut cell).
    """
    width_m = model.container.width_m if width_m is None else width_m
    down = "0 -1 0" if model.dimension == 2 else "0 0 -1"
    commands = [
        f"neighbor {model.engine.neighbor_skin_m:.8g} multi",
        "comm_modify mode multi vel yes",
        "neigh_modify delay 0 every 1 check yes",
        *pair_commands(model),
    ]
    commands += wall_commands(model, width_m)
    disc = " disc" if model.dimension == 2 else ""
    commands += [
        f"fix gravity all gravity {GRAVITY_M_S2} vector {down}",
        f"fix integrate all {_styled(model, 'nve/sphere')}{disc}",
    ]
    if model.dimension == 2:
        commands.append("fix planar all enforce2d")
    commands += [
        f"timestep {model.time_step_s:.8g}",
        "thermo 10000",
        # translational kinetic energy summed over particles (J); unlike thermo's ``ke`` it needs
        # no temperature degrees of freedom, which rigid clumps can drive below zero
        "compute kinetic all ke",
        "thermo_style custom step time atoms c_kinetic",
        "thermo_modify lost warn norm no flush yes",
    ]
    return commands


def air_drag_commands(model: Model) -> list[str]:
    """The still air's drag on every grain, -c d v (``release.air_drag_Pa_s``: its physics).

    An atom-style force on the grains' type only (intruders feel none: ~50x a grain's mass per
    its surface), evaluated every step; the drag's time m / (c d) is ~20 ms on the smallest
    grain of the whole-cell beds at c = 5.3e-3 Pa s, thousands of steps.  0: no command."""
    c = model.release.air_drag_Pa_s
    if c <= 0:
        return []
    axes = ("x", "y") if model.dimension == 2 else ("x", "y", "z")
    commands = [f"group air_dragged type {GRAIN_TYPE}"]
    commands += [f"variable air_f{a} atom -{c:.8g}*2*radius*v{a}" for a in axes]
    forces = " ".join(f"v_air_f{a}" for a in axes) + (" 0.0" if model.dimension == 2 else "")
    return [*commands, f"fix air_drag air_dragged addforce {forces}"]


def wall_commands(model: Model, width_m: float) -> list[str]:
    """The side walls (x = 0 and ``width_m``), the floor and in 3D the front and back plates.

    On the compiled kernel one fix holds every wall pair (the same forces as the ``wall/gran``
    fixes, by test); ``wall/gran`` stays where the plates' per-atom forces are recorded
    (``release.plate_forces``: its ``contacts`` array).
    """
    c = model.container
    if _kernel_walls(model):
        vertical = ("yplane 0 NULL" if model.dimension == 2
                    else f"yplane 0 {c.thickness_m:.8g} zplane 0 NULL")
        return [f"fix walls all {native.WALLS_FIX_STYLE} {_wall_args(model)} "
                f"xplane 0 {width_m:.8g} {vertical}"]
    wall = wall_style(model)
    commands = [f"fix side_walls all wall/gran {wall} xplane 0 {width_m:.8g}"]
    if model.dimension == 2:
        return [*commands, f"fix floor all wall/gran {wall} yplane 0 NULL"]
    # ``contacts``: each atom's plate force as a per-atom array (release.plate_forces)
    contacts = " contacts" if model.release.plate_forces else ""
    return [*commands, f"fix plates all wall/gran {wall} yplane 0 {c.thickness_m:.8g}{contacts}",
            f"fix floor all wall/gran {wall} zplane 0 NULL"]


def fall_damping_commands(model: Model, seed: int) -> list[str]:
    """Viscous damping of every grain during a lattice fall (``bed.fall_damping_time_s``).

    ``fix langevin`` at zero temperature: a drag -m v / tau on each grain (its random force
    vanishes at T = 0), so every grain, light or heavy, loses speed at the same rate, and a grain
    falls no faster than g tau.  ``fix viscous`` would apply -gamma v, blind to the grain's mass.
    None: no damping, no command."""
    tau = model.bed.fall_damping_time_s
    if tau is None:
        return []
    return [f"fix fall_damping all langevin 0.0 0.0 {tau:.8g} {seed}"]


def _position(model: Model, x: float, vertical: float, depth_offset: float = 0.0) -> str:
    """LAMMPS coordinates of a point (x, vertical), ``depth_offset`` off the cell's mid-plane
    (3D only)."""
    if model.dimension == 2:
        return f"{x:.9g} {vertical:.9g} 0"
    return f"{x:.9g} {model.container.thickness_m / 2 + depth_offset:.9g} {vertical:.9g}"


def grain_commands(
    model: Model,
    first_id: int,
    xs: Sequence[float],
    verticals: Sequence[float],
    radii: Sequence[float],
    depths: Sequence[float] | None = None,
) -> list[str]:
    """Create grains at rest with their radius and mass (mass convention: :mod:`models`)."""
    commands = []
    for k, (x, z, r) in enumerate(zip(xs, verticals, radii, strict=True)):
        atom_id = first_id + k
        if model.dimension == 2:
            where = _position(model, x, z)
            mass = f"density/disc {model.grain_areal_density_kg_m2:.8g}"
        else:
            y = depths[k] if depths is not None else model.container.thickness_m / 2
            where = f"{x:.9g} {y:.9g} {z:.9g}"
            mass = f"density {model.bed.density_kg_m3:.8g}"
        commands.append(f"create_atoms {GRAIN_TYPE} single {where} units box")
        commands.append(f"set atom {atom_id} diameter {2 * r:.9g} {mass}")
    return commands


def clockwise_sign(model: Model) -> float:
    """Sign turning LAMMPS's spin about the intruder axis into clockwise-positive rotation.

    Seen with the wall on the left, x right and up up: in 2D the viewer looks from +z onto
    LAMMPS's x-y plane, so clockwise is -omega_z; in 3D (x right, z up) the viewer stands at -y
    looking along +y, so clockwise is +omega_y.
    """
    return -1.0 if model.dimension == 2 else 1.0


def intruder_atom_offsets(model: Model, radius_m: float,
                          length_m: float) -> tuple[np.ndarray, float]:
    """Atom centres of one intruder relative to its centre (LAMMPS axes), and the atom radius.

    2D: one disk.  3D: the sphere clump of :mod:`intruders.kernel.clumps` (``model.shell``)."""
    if model.dimension == 2:
        return np.zeros((1, 3)), radius_m
    spacing = model.shell.lattice_spacing_m
    return cylinder_clump(radius_m, length_m, spacing, model.shell.filled), spacing / 2


def intruder_commands(
    model: Model,
    first_id: int,
    centers: Sequence[tuple[float, float]],
    radii: Sequence[float],
    masses: Sequence[float],
    lengths: Sequence[float],
) -> list[str]:
    """Create the intruders at rest, one group each, and what the sampling reads.

    In 2D an intruder is a single disk atom (inertia 1/2 m R^2, that of the cylinder about its
    axis); in 3D a clump of spheres made rigid by :func:`rigid_body_commands`.  Per intruder k the
    equal-style variables ``ix_k``, ``iz_k`` (centre of mass, m), ``ivx_k``, ``ivz_k`` (m/s) and
    ``iw_k`` (spin about its axis, rad/s, LAMMPS sign) are read at each sample.  The rotation
    angle: in 3D from a marker atom of the rigid clump (:func:`marker_atom_ids`), read at the
    samples; in 2D, where a disk is one atom with no orientation, integrated exactly by
    ``fix ave/time ... ave running`` over every step (theta = mean spin * t, with
    :func:`clockwise_sign`).
    """
    commands = []
    atom_id = first_id
    for k, ((x, z), radius, mass, length) in enumerate(
            zip(centers, radii, masses, lengths, strict=True)):
        offsets, atom_radius = intruder_atom_offsets(model, radius, length)
        first = atom_id
        for dx, dy, dz in offsets:
            where = _position(model, x + dx, z + dz, dy)
            commands.append(f"create_atoms {INTRUDER_TYPE} single {where} units box")
            atom_id += 1
        last = atom_id - 1
        # each atom carries an equal share of the mass; a body's mass and inertia are set
        # explicitly by fix rigid infile in 3D, so the share matters only for 2D disks
        commands += [
            f"set atom {first}*{last} diameter {2 * atom_radius:.9g} "
            f"mass {mass / len(offsets):.9g}",
            f"group intruder_{k} id {first}:{last}",
        ]
    commands.append(f"group intruders type {INTRUDER_TYPE}")
    return commands + intruder_observer_commands(model, len(centers))


def marker_atom_ids(model: Model, first_id: int, radii: Sequence[float],
                    lengths: Sequence[float]) -> list[list[int]]:
    """Per intruder, the ids of two clump atoms mirror images across its mid-plane (y = 0 of the
    clump), as far from its axis in the x-z plane as the clump has and as near that plane;
    none in 2D.

    A clump is rigid, so the vector from its centre of mass to the pair's midpoint turns with the
    body: its angle in the x-z plane, read at the samples, is the intruder's rotation.  The
    midpoint lies in the mid-plane, so a tilt out of the x-z plane (the cylinder is 5.2 cm long
    between plates 5.3 cm apart) moves it only to second order; one atom near a face would
    read a tilt of 0.02 rad as a turn of ~0.03 rad.  The angle replaces a per-step spin
    integral, whose ``fix ave/time 1 1 1`` made LAMMPS compute the virial on every step
    (docs/benchmarks.md has the gain)."""
    if model.dimension == 2:
        return []
    ids, atom_id = [], first_id
    for radius, length in zip(radii, lengths, strict=True):
        offsets, atom_radius = intruder_atom_offsets(model, radius, length)
        rim = np.hypot(offsets[:, 0], offsets[:, 2])
        tolerance = 1e-3 * atom_radius
        candidates = np.flatnonzero(rim > rim.max() - tolerance)
        near = candidates[np.argmin(np.abs(offsets[candidates, 1]))]
        mirror = offsets[near] * np.array([1.0, -1.0, 1.0])
        twin = int(np.argmin(np.linalg.norm(offsets - mirror, axis=1)))
        if np.linalg.norm(offsets[twin] - mirror) > tolerance:
            twin = int(near)  # no mirror image on this lattice: the atom nearest the plane alone
        ids.append([atom_id + int(near), atom_id + twin])
        atom_id += len(offsets)
    return ids


def intruder_observer_commands(model: Model, count: int) -> list[str]:
    """What the sampling reads of ``count`` intruders (see :func:`intruder_commands`).

    A resumed run re-creates these after ``read_restart`` (which keeps atoms and groups, not
    computes, variables or fixes); in 2D its running spin mean then counts from the restart
    step on, and the release adds the integral saved with the restart.
    """
    up = "y" if model.dimension == 2 else "z"
    commands = ["compute spin all property/atom omegax omegay omegaz"]
    spin_axis = 3 if model.dimension == 2 else 2
    names = []
    for k in range(count):
        group = f"intruder_{k}"
        commands += [
            f"compute spin_{k} {group} reduce ave c_spin[{spin_axis}]",
            f"variable ix_{k} equal xcm({group},x)",
            f"variable iz_{k} equal xcm({group},{up})",
            f"variable ivx_{k} equal vcm({group},x)",
            f"variable ivz_{k} equal vcm({group},{up})",
            f"variable iw_{k} equal c_spin_{k}",
        ]
        names.append(f"c_spin_{k}")
    if model.dimension == 2:
        commands.append(f"fix mean_spin all ave/time 1 1 1 {' '.join(names)} ave running")
    if model.dimension == 3 and model.release.plate_forces:
        # fix plates' per-atom contacts array: 1 in contact, 2-4 the force (N), 5-7 the point
        commands.append("variable plate_squeeze atom abs(f_plates[3])")
        for k in range(count):
            group = f"intruder_{k}"
            commands += [
                f"compute plates_{k} {group} reduce sum f_plates[2] f_plates[4] v_plate_squeeze",
                f"variable ipx_{k} equal c_plates_{k}[1]",
                f"variable ipz_{k} equal c_plates_{k}[2]",
                f"variable ipn_{k} equal c_plates_{k}[3]",
                f"variable iy_{k} equal xcm({group},y)",
            ]
    return commands


#: how often (steps) the guard looks; at the steps used here (0.3-6 us) an intruder falling at
#: 3 m/s moves under 0.4 mm between looks, far less than any bottom gap (6.5 mm by default)
GUARD_EVERY_STEPS = 20


def guard_commands(model: Model, radii: Sequence[float], width_m: float) -> list[str]:
    """Stop the run (``fix halt ... error continue``) as soon as an intruder's lowest point is
    within ``release.bottom_gap_m`` of the floor or its centre leaves the cell [0, ``width_m``].

    The same quantities the sampling checks (:mod:`intruders.simulate.release`), from the same
    variables ``ix_k``, ``iz_k``, but looked at every :data:`GUARD_EVERY_STEPS` steps instead of
    only at samples: a run cannot report ``ok`` after driving an intruder into the floor between
    two samples.  The next sample is taken where the guard stopped, and classifies the run.
    """
    gap = model.release.bottom_gap_m
    terms = []
    for k, radius in enumerate(radii):
        if gap is not None:
            terms.append(f"(v_iz_{k}-{radius:.9g} < {gap:.9g})")
        terms += [f"(v_ix_{k} < 0)", f"(v_ix_{k} > {width_m:.9g})"]
    return [f'variable guard equal "{" || ".join(terms)}"',
            f"fix guard all halt {GUARD_EVERY_STEPS} v_guard > 0.5 error continue message no"]


#: the far field's groups (``release.freeze_beyond_m``): grains held still, those of them whose
#: contacts with each other are left out of the neighbour list, and what the integrator moves
FROZEN_GROUP, APART_GROUP, MOBILE_GROUP = "frozen", "frozen_apart", "mobile"


def freeze_setup_commands(model: Model, integrated: str, resumed: bool) -> list[str]:
    """The far field's exclusion and the integrator on :data:`MOBILE_GROUP`, before the first
    setup (none where ``release.freeze_beyond_m`` is None).

    ``integrated``: the group the free integrator had (``free`` beside rigid bodies, else
    ``all``).  The groups start empty; a resumed run has them from its restart (``read_restart``
    keeps groups, not the exclusion or the fixes).  LAMMPS takes an exclusion's group bits at
    setup and tests each pair's masks at every neighbour build, so redefining the static groups
    between runs moves the exclusion along without a new setup (:func:`freeze_commands`)."""
    if model.release.freeze_beyond_m is None:
        return []
    groups = [] if resumed else [f"group {FROZEN_GROUP} empty", f"group {APART_GROUP} empty",
                                 f"group {MOBILE_GROUP} union {integrated}"]
    disc = " disc" if model.dimension == 2 else ""
    return [*groups, f"neigh_modify exclude group {APART_GROUP} {APART_GROUP}",
            "unfix integrate", f"fix integrate {MOBILE_GROUP} {_styled(model, 'nve/sphere')}{disc}",
            f"variable n_frozen equal count({FROZEN_GROUP})",
            f"variable n_apart equal count({APART_GROUP})",
            "variable n_grains equal count(all)-count(intruders)"]


def freeze_commands(model: Model, centers: Sequence[tuple[float, float]],
                    radii: Sequence[float], integrated: str, margin_m: float) -> list[str]:
    """Redefine the far field around the intruders at ``centers`` (m, in the cell's plane).

    Held (:data:`FROZEN_GROUP`): grains farther than ``release.freeze_beyond_m`` from every
    intruder's surface, and those still apart; their velocity and spin are set to zero.  Apart
    (:data:`APART_GROUP`): grains ``margin_m`` farther still, a subset of the held ones, whose
    mutual contacts leave the neighbour list at its next build (the caller's rule,
    :mod:`intruders.simulate.far_field`, guarantees a build before the next redefinition).  A
    grain that moves again was held, not apart, for at least one build, so its contacts are all
    in the list and its forces complete at its first step."""
    reach = model.release.freeze_beyond_m
    if reach is None:
        return []
    up = "y" if model.dimension == 2 else "z"

    def beyond(distance_m: float) -> str:
        # squared distances: the same test as the distance, and exact in the numbers written
        terms = [f"((x-{x:.12g})^2+({up}-{z:.12g})^2 > {(r + distance_m) ** 2:.12g})"
                 for (x, z), r in zip(centers, radii, strict=True)]
        return '"' + " && ".join([f"(type == {GRAIN_TYPE})", *terms]) + '"'

    return [
        f"variable freeze_held atom {beyond(reach)}",
        f"variable freeze_apart atom {beyond(reach + margin_m)}",
        f"group {FROZEN_GROUP} clear", f"group {FROZEN_GROUP} variable freeze_held",
        f"group {FROZEN_GROUP} union {APART_GROUP}",  # apart until the next build: still held
        f"group {APART_GROUP} clear", f"group {APART_GROUP} variable freeze_apart",
        f"group {MOBILE_GROUP} clear", f"group {MOBILE_GROUP} subtract {integrated} {FROZEN_GROUP}",
        f"set group {FROZEN_GROUP} vx 0.0 vy 0.0 vz 0.0 omega 0.0 0.0 0.0",
    ]


def rigid_bodies(model: Model, count: int, glued: bool) -> list[list[int]]:
    """Which intruders form each rigid body: all in one when ``glued`` (the rigid twin); in 3D
    each clump is its own body otherwise; 2D disks need none."""
    if glued:
        return [list(range(count))]
    return [[k] for k in range(count)] if model.dimension == 3 else []


def rigid_body_commands(model: Model, infile_path: str, bodies: Sequence[Sequence[int]]
                        ) -> list[str]:
    """Make rigid bodies of intruder groups, with the mass and inertia of ``infile_path``.

    LAMMPS would otherwise derive them from the atoms (and ignore overlaps); the file states them
    explicitly (:func:`rigid_body_infile`).  Contacts inside a body are excluded (they cancel).
    The bodies' atoms leave the free integrator, and ``enforce2d`` is re-issued so it comes after
    ``fix rigid`` as LAMMPS requires in 2D.
    """
    disc = " disc" if model.dimension == 2 else ""
    commands = []
    groups = []
    for b, members in enumerate(bodies):
        name = f"body_{b}"
        commands.append(f"group {name} union {' '.join(f'intruder_{k}' for k in members)}")
        commands.append(f"neigh_modify exclude group {name} {name}")
        groups.append(name)
    commands += [
        "group free subtract all intruders",
        "unfix integrate",
        f"fix integrate free {_styled(model, 'nve/sphere')}{disc}",
        f"fix rigid_body intruders rigid group {len(groups)} {' '.join(groups)} "
        f"infile {lammps_path(infile_path)}",
    ]
    if model.dimension == 2:
        commands += ["unfix planar", "fix planar all enforce2d"]
    return commands


def rigid_body_infile(model: Model, bodies: Sequence[Sequence[int]],
                      centers: Sequence[tuple[float, float]], radii: Sequence[float],
                      masses: Sequence[float], lengths: Sequence[float]) -> str:
    """``fix rigid infile`` text: one line per body made of solid cylinders (SI).

    Each member is a solid cylinder of its mass, radius and length whose axis is the LAMMPS axis
    normal to the cell's plane (z in 2D, y in 3D): 1/2 m R^2 about its axis, m (3 R^2 + L^2)/12
    about transverse axes, plus parallel-axis terms.  Line format: ID masstotal xcm ycm zcm ixx iyy
    izz ixy ixz iyz vxcm vycm vzcm lx ly lz ixcm iycm izcm.
    """
    lines = ["# rigid intruder bodies: mass (kg), centre (m), inertia (kg m^2)", str(len(bodies))]
    axis = 2 if model.dimension == 2 else 1
    for b, members in enumerate(bodies):
        points, ms, rs, ls = [], [], [], []
        for k in members:
            x, vertical = centers[k]
            points.append((x, vertical, 0.0) if model.dimension == 2
                          else (x, model.container.thickness_m / 2, vertical))
            ms.append(masses[k])
            rs.append(radii[k])
            ls.append(lengths[k])
        total = float(sum(ms))
        com = [sum(m * p[i] for m, p in zip(ms, points, strict=True)) / total for i in range(3)]
        inertia = [[0.0] * 3 for _ in range(3)]
        for p, r, m, length in zip(points, rs, ms, ls, strict=True):
            d = [p[i] - com[i] for i in range(3)]
            own = [m * (3 * r * r + length * length) / 12.0] * 3
            own[axis] = 0.5 * m * r * r
            for i in range(3):
                inertia[i][i] += own[i] + m * (sum(c * c for c in d) - d[i] * d[i])
                for j in range(3):
                    if i != j:
                        inertia[i][j] -= m * d[i] * d[j]
        values = [b + 1, total, *com, inertia[0][0], inertia[1][1], inertia[2][2],
                  inertia[0][1], inertia[0][2], inertia[1][2], 0, 0, 0, 0, 0, 0, 0, 0, 0]
        lines.append(" ".join(f"{v:.12g}" for v in values))
    return "\n".join(lines) + "\n"


def delete_commands(atom_ids: Sequence[int]) -> list[str]:
    """Remove the given atoms (grains an intruder would overlap)."""
    if not atom_ids:
        return []
    ids = " ".join(str(i) for i in atom_ids)
    return [f"group doomed id {ids}", "delete_atoms group doomed compress no",
            "group doomed delete"]


def run_command(steps: int, first: bool) -> str:
    """``run`` with LAMMPS's setup when ``first``, else ``pre no post no``: the chunk goes on
    from the last step's forces and neighbour list (cheaper, the same physics), which is right
    only while no atom was created or deleted since (:meth:`Simulation.run
    <intruders.kernel.simulation.Simulation.run>` decides)."""
    return f"run {steps}" if first else f"run {steps} pre no post no"


def dump_commands(path: str, every_steps: int) -> list[str]:
    """A LAMMPS text dump of all particles every few steps (OVITO opens it)."""
    return [
        f"dump movie all custom {every_steps} {lammps_path(path)} id type x y z radius vx vy vz",
        "dump_modify movie sort id",
    ]


def snapshot_commands(path: str) -> list[str]:
    """One LAMMPS text dump of all particles now (id, type, position, radius, velocity)."""
    return [f"write_dump all custom {lammps_path(path)} id type x y z radius vx vy vz "
            "modify sort id"]
