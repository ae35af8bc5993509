"""The sections of a model (contacts, container, bed, relax, release, shell, engine, restart).

Each section is a frozen dataclass whose fields are the config keys, SI units in their names and a
``#:`` comment each (the configuration reference reads them).  The physics conventions they feed
are in :mod:`intruders.models`, which assembles them into a :class:`~intruders.models.Model`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from intruders import paper

NORMAL_MODELS = ("hertz/material", "dmt", "jkr")

#: ``pair granular`` damping forms offered: Tsuji's with the engine's coefficient (``tsuji``) or
#: with the coefficient that gives the restitution exactly for Hertz contacts
DAMPING_MODELS = ("tsuji", "coeff_restitution")

#: LAMMPS pair styles offered: ``granular`` (any law above) or ``hertz/history``
#: (``gran/hertz/history``, the same springs, Pair 1.65x as fast;
#: :mod:`intruders.kernel.contact_law`)
PAIR_STYLES = ("granular", "hertz/history")
#: what evaluates ``pair granular``'s law: LAMMPS itself, or the compiled kernel
#: (:mod:`intruders.kernel.native`: the same forces to round-off, faster)
KERNELS = ("lammps", "compiled")

BED_METHODS = ("pour", "lattice")

#: the most of a bed's grains a rest criterion may leave out (``relax.rest_leave_out_fastest_
#: fraction``): a few flyers, never a surface layer still on the move (1 % of a 2D bed's ~1 000
#: grains is 10, of the full slab's 52 000 is 520: more than the 20 that carried 98 % of the
#: kinetic energy in the relaxation measured, docs/physics.md)
MAX_REST_LEAVE_OUT_FRACTION = 0.01

#: the most relaxation chunks a model may allow (``relax.max_chunks``): the beds here came to rest
#: in 6-21 chunks, and a chunk of the full slab costs ~150 CPU s (3 029 CPU s over 21 chunks,
#: inputs/beds/slab), so 1 000 chunks are ~40 CPU h: past what one job here can finish, and the
#: job sizing prices a relaxation at all of its chunks (intruders.schedule.cluster)
MAX_RELAX_CHUNKS = 1000
#: the most pouring batches a model may allow (``bed.max_batches``): a batch fills
#: ``batch_area_fraction`` of a ``batch_band_height_m`` band (several cm of bed at the defaults),
#: so 10 000 batches would pour a bed hundreds of metres deep, far past any cell
MAX_POUR_BATCHES = 10_000
#: the largest seed (every stage takes it: a bed's numpy generator, LAMMPS's ``fix langevin`` of
#: a lattice fall with ``bed.fall_damping_time_s``, which refuses seeds above 900 000 000, and the
#: run file's netCDF attribute)
MAX_SEED = 900_000_000
#: the most seeds a count may name (``seeds: N`` means 1..N): each is a bed and a release per
#: scene, and the main job's 3 seeds cost ~2 CPU h; 1 000 seeds are ~700 CPU h, past any study here
MAX_SEED_COUNT = 1000


@dataclass(frozen=True)
class Contact:
    """Grain contact law parameters (SI)."""

    #: Young's modulus of grains, intruders and walls (Hertz, ``hertz/material``)
    youngs_modulus_Pa: float = 5.0e7
    #: Poisson ratio (the paper's 2/7)
    poisson_ratio: float = 2.0 / 7.0
    #: normal restitution coefficient (tsuji damping; the paper's 0.1)
    restitution: float = 0.1
    #: Coulomb friction of grain-grain (and, unless intruder_friction, grain-intruder) contacts
    friction: float = 0.5
    #: friction of grain-wall and intruder-wall contacts
    wall_friction: float = 0.5
    #: LAMMPS granular normal model: hertz/material, dmt or jkr
    normal_model: str = "hertz/material"
    #: rolling resistance (``rolling sds``): stiffness (N/m), damping (N s/m), coefficient; a
    #: coefficient of 0 disables it.  In 2D it stands for what keeps real grains from rolling
    #: freely: their confinement between the cell's plates and their non-spherical shapes.
    rolling_stiffness_N_m: float = 0.0
    rolling_damping_N_s_m: float = 0.0
    rolling_friction: float = 0.0
    #: friction coefficient of grain-intruder (and intruder-intruder) contacts; None: ``friction``.
    #: The paper's supplement names it as unknown and likely to govern rotation.
    intruder_friction: float | None = None
    #: normal damping of ``pair granular``: ``tsuji`` (head-on restitution 0.235 for
    #: ``restitution`` 0.1 in LAMMPS 22 Jul 2025, measured) or ``coeff_restitution`` (exactly
    #: ``restitution``)
    damping: str = "tsuji"
    #: LAMMPS pair style: ``granular`` or ``hertz/history`` (``gran/hertz/history``: the same
    #: Hertz and Mindlin springs, damping proportional to the contact radius, so restitution
    #: grows slowly with impact speed; no rolling resistance nor intruder friction; needs
    #: ``damping: coeff_restitution``, i.e. ``restitution`` is the true one)
    pair_style: str = "granular"
    #: impact speed (m/s) at which ``hertz/history`` has restitution ``restitution``; null: the
    #: speed of a mean grain after falling one mean diameter
    damping_match_speed_m_s: float | None = None


@dataclass(frozen=True)
class Container:
    """The cell: width (x), height (vertical) and thickness (y in 3D; the mass slice in 2D)."""

    #: cell width: from the near wall (x = 0) to the far wall
    width_m: float = paper.CELL_WIDTH_M
    #: cell height (the box is open above, shrink-wrapped)
    height_m: float = paper.CELL_HEIGHT_M
    #: gap between the front and back plates (3D); in 2D the slice a disk's mass stands for
    thickness_m: float = paper.CELL_THICKNESS_M


@dataclass(frozen=True)
class Bed:
    """Grain bed preparation: batch pouring (``pour``) or a lattice fall (``lattice``).

    ``fill_height_m`` sets the grain count: the grains that fill the container to that height at
    ``packing_fraction_2d/3d`` (the paper's 1e5 grains fill 31 cm of its cell at 0.65).  The bed's
    real height follows from the packing the preparation reaches, and is measured.

    ``lattice`` (:func:`intruders.simulate.bed.lattice_bed`): all grains at once, in their drawn
    order, on a horizontal lattice of columns (pitch just above the largest grain diameter), each
    grain jittered inside its column's cell and stacked on the grains below it in the column with a
    clearance of ``lattice_gap_m``; then one fall under gravity with soft contacts (Young's
    modulus ``fall_youngs_modulus_Pa``, friction ``fall_friction``, optional viscous damping of
    time ``fall_damping_time_s``) at a step as many times the soft Hertz contact time as the
    model's own step is of its contact time, in chunks of ``relax.chunk_s`` until the rms grain
    speed is below ``fall_rest_rms_speed_m_s`` (or ``fall_max_s``).  The relaxation then runs at
    the model's own contacts.
    """

    #: sets the grain count: the grains that fill the container to this height at the packing
    #: fraction below
    fill_height_m: float = 0.30
    #: smallest grain radius
    radius_min_m: float = 0.001
    #: largest grain radius
    radius_max_m: float = 0.00325
    #: grain density (the paper's expanded polystyrene: 14)
    density_kg_m3: float = 14.0
    #: the paper's packing: sets the grain count in 3D, and the 2D mass convention
    packing_fraction_3d: float = 0.65
    #: the disk packing the 2D mass convention assumes (a disk weighs its slice of a 3D bed at
    #: packing_fraction_3d)
    packing_fraction_2d: float = 0.84
    #: None: radii uniform in [radius_min, radius_max] (the paper's DEM).  A value: triangular
    #: distribution peaked there, for the experiment's beads (diameters 2-6.5 mm peaking at 5.8 mm).
    radius_mode_m: float | None = None
    #: pour: height of the band each batch is inserted in
    batch_band_height_m: float = 0.12
    #: pour: the fraction of the band a batch fills
    batch_area_fraction: float = 0.6
    #: pour: the band starts this far above the current top of the bed
    batch_gap_m: float = 0.005
    #: pour: how long each batch falls and settles
    batch_settle_s: float = 0.1
    #: pour: stop with an error after this many batches
    max_batches: int = 200
    #: ``pour`` (batch pouring, the 2D models') or ``lattice`` (lattice placement and one fall)
    method: str = "pour"
    #: lattice: clearance (m) between neighbouring grains of the lattice and from the walls
    lattice_gap_m: float = 1.0e-4
    #: lattice: Young's modulus (Pa) of grain and wall contacts during the fall; softer contacts
    #: allow a longer step (the Hertz contact time goes as E^-2/5)
    fall_youngs_modulus_Pa: float = 5.0e5
    #: lattice: friction of grain-grain and grain-wall contacts during the fall; None: the model's
    fall_friction: float | None = None
    #: lattice: time (s) of a viscous damping of every grain's velocity during the fall (force
    #: -m v / tau, ``fix viscous`` would be mass-blind); None: none
    fall_damping_time_s: float | None = None
    #: lattice: the fall ends once the rms grain speed is below this (m/s).  Switching to the
    #: model's stiffer contacts releases the soft overlaps' energy (measured: the rms speed of a
    #: slab_coarse bed rose to 7 cm/s), and the relaxation brings the bed to rest anyway, so
    #: resting finer at soft contacts buys nothing
    fall_rest_rms_speed_m_s: float = 0.02
    #: lattice: simulated time (s) after which the fall ends even if the grains still move
    fall_max_s: float = 1.5

    def radius_moment(self, k: int) -> float:
        """Mean of r**k (m**k) over the grain radius distribution (uniform or triangular).

        Both densities are linear in r on each piece, so the moment is exact piecewise:
        the integral of r**k (c0 + c1 r) over [lo, hi].
        """
        a, b = self.radius_min_m, self.radius_max_m
        if self.radius_mode_m is None:
            if k == 1:
                return (a + b) / 2  # exactly the expression the beds were poured with
            if b == a:
                return a**k
            return (b ** (k + 1) - a ** (k + 1)) / ((k + 1) * (b - a))
        m = self.radius_mode_m
        height = 2.0 / (b - a)  # the density at the mode
        total = 0.0
        for lo, hi, zero in ((a, m, a), (m, b, b)):  # the density is 0 at ``zero``
            if hi > lo:
                c1 = height / (m - zero)
                c0 = -c1 * zero
                total += (c0 * (hi ** (k + 1) - lo ** (k + 1)) / (k + 1)
                          + c1 * (hi ** (k + 2) - lo ** (k + 2)) / (k + 2))
        return total

    def draw_radii(self, rng: np.random.Generator, count: int) -> np.ndarray:
        """Grain radii (m) in the order they are poured."""
        if self.radius_mode_m is None:
            return rng.uniform(self.radius_min_m, self.radius_max_m, count)
        return rng.triangular(self.radius_min_m, self.radius_mode_m, self.radius_max_m, count)


@dataclass(frozen=True)
class Relax:
    """Relaxation in chunks until the bed is at rest (rms grain speed below a threshold)."""

    #: simulated time between two rest checks (the checkpoint's chunks)
    chunk_s: float = 0.05
    #: the bed is at rest when its mass-weighted rms grain speed is below this
    rest_rms_speed_m_s: float = 2.0e-3
    #: the rest criterion's rms leaves out this fraction of the grains, fastest first (the few
    #: thrown into the air that would hold a 3D relaxation back; docs/physics.md); 0: every grain
    rest_leave_out_fastest_fraction: float = 0.0
    #: give up (status timeout) after this many chunks
    max_chunks: int = 40


@dataclass(frozen=True)
class Release:
    """Release of the intruders: sampling and stop rule."""

    #: the cap: a run ends here if it has not come to rest
    t_max_s: float = 0.8
    #: time between two samples of the intruders (the trajectory's resolution)
    sample_interval_s: float = 1.0e-3
    #: stop once the intruders are at rest (after ``t_min_s``): every intruder's centre and rim
    #: stayed within ``rest_displacement_m`` of where they are now over the trailing
    #: ``rest_hold_s`` (:mod:`intruders.simulate.rest`).  0.5 mm over 0.1 s is a mean drift below 5
    #: mm/s, half the smallest grain radius of the paper's beds; resting intruders jitter by far
    #: less. A run capped at ``t_max_s`` records whether it was at rest then (``at_rest``).
    stop_at_rest: bool = True
    rest_displacement_m: float = 5.0e-4
    rest_hold_s: float = 0.1
    t_min_s: float = 0.2
    #: a grain overlapping an intruder or a wall by more than this fraction of its radius fails the
    #: run (status overlap)
    max_overlap_fraction: float = 0.25
    #: particle dumps at these times (Figs. 2, 6, 7); those beyond the run's end are not taken
    snapshot_times_s: tuple[float, ...] = (0.0, 0.208, 0.416, 0.620)
    #: a dump of all particles this often (a movie; restarts are then off); null: none
    movie_interval_s: float | None = None
    #: a run that spends more CPU stops with status timeout; null: no limit
    max_cpu_s: float | None = None
    #: cut the cell at release this far (m) beyond the far edge of the scene's farthest intruder:
    #: grains beyond are removed and the right wall moves there.  The bed is poured in the full
    #: container; the cut models only the region the scene's force chains reach.  None: no cut.
    cut_beyond_m: float | None = None
    #: stop (status ok, stop_reason "bottom") once an intruder's lowest point comes this close
    #: (m) to the floor: it has reached the bottom of the cell.  None: never.
    bottom_gap_m: float | None = None
    #: 3D: record at every sample the plates' force on each intruder (their in-plane, i.e.
    #: frictional, x and z components and their summed normal squeeze, N), its centre's y and
    #: its axis's tilt out of the y direction (rad): does the 5.2 cm cylinder wedge between plates
    #: 5.3 cm apart?  A diagnosis; the run's physics is unchanged.
    plate_forces: bool = False
    #: drag of still air on every grain during the release, F = -c d v with d the grain's
    #: diameter (c in Pa s; N = Pa s x m x m/s): a first-order probe of the interstitial air.
    #: 3 pi mu_air = 1.7e-4 for an isolated sphere (Stokes, mu_air = 1.81e-5 Pa s at 20 C);
    #: 25 pi mu_air (1 - eps) / eps^2 = 5.3e-3 in a bed of porosity eps = 0.4 (Ergun's viscous
    #: term per grain, for grains moving through air at rest).  The air is taken at rest, so a
    #: bed moving as a block is braked too: an upper bound on the air's effect.  0: no air.
    air_drag_Pa_s: float = 0.0
    #: hold still, during the release, every grain whose centre lies farther than this (m) from
    #: every intruder's surface (the distance in the cell's plane: the cylinders span the gap):
    #: it leaves the time integration at rest, and contacts between grains a margin farther
    #: (1/8 of it) leave the neighbour list, so the far field costs little.  Held grains still
    #: push on moving ones, as a rough static boundary; the set follows the intruders, redefined
    #: whenever one has moved by the margin (:mod:`intruders.simulate.far_field`).  A numerics
    #: rung, qualified on the ladder like any other.  None: every grain moves.
    freeze_beyond_m: float | None = None

    def cell_width_m(self, container_width_m: float, far_edge_m: float) -> float:
        """Width of the cell a scene whose farthest intruder edge is ``far_edge_m`` runs in."""
        if self.cut_beyond_m is None:
            return container_width_m
        return min(container_width_m, far_edge_m + self.cut_beyond_m)


@dataclass(frozen=True)
class Shell:
    """3D intruders as rigid clumps of equal spheres on a lattice over the cylinder's surface.

    Sphere diameter = ``lattice_spacing_m`` (neighbours touch), centres set in by half a spacing
    so the clump's outer surface is the cylinder's.  A spacing below the smallest grain diameter /
    (sqrt 2 - 1) keeps grains out of the shell (``largest_shell_spacing_m``; the paper: 1 mm).
    ``filled`` also fills the interior, to show that the shell alone changes nothing: the body's
    mass and inertia come from the solid cylinder (``fix rigid infile``), never from the spheres.
    ``mass_factor`` scales that cylinder's mass and inertia: the paper's DEM built an intruder as a
    simple cubic lattice of touching 1 mm spheres of 1063 kg/m^3, which fills pi/6 of the cylinder,
    so unless it was given its mass that body weighed pi/6 x 1063 / 1110 = 0.50 of the experiment's
    0.255 kg (1110 kg/m^3 is the experiment's mean density; docs/physics.md).  2D models ignore
    this section.
    """

    #: 3D intruders: sphere diameter and spacing of the clump's lattice
    lattice_spacing_m: float = 0.003
    #: 3D intruders: fill the clump's interior too (the shell alone suffices)
    filled: bool = False
    #: 3D intruders: the body's mass and inertia as a fraction of the scene's solid cylinder
    #: (0.5: the paper's DEM as built, if it summed its spheres' mass)
    mass_factor: float = 1.0


@dataclass(frozen=True)
class Engine:
    """Engine settings that change cost but not (ideally) physics."""

    #: LAMMPS neighbour skin
    neighbor_skin_m: float = 0.001
    #: accelerator style suffix (omp, opt, intel, gpu, kk) or null
    suffix: str | None = None
    #: what evaluates the contact law of ``contact.pair_style: granular``: ``lammps`` (pair
    #: granular) or ``compiled`` (the project's kernel, pair intruders/granular: the same forces
    #: and torques to round-off for hertz/material with tsuji or coeff_restitution damping and
    #: mindlin friction, no rolling; :mod:`intruders.kernel.native`)
    kernel: str = "lammps"


@dataclass(frozen=True)
class Restart:
    """Restart files, so that a killed relax or release resumes instead of starting over.

    Written every ``interval_s`` of simulated time (None: never).  They cost disk and a moment of
    wall time, never physics: a run that writes them is bit-identical to one that does not, which
    is why this section stays out of every config hash (:func:`model_identity`).
    """

    #: write a restart this often (simulated time); a killed job resumes from the newest; null:
    #: never
    interval_s: float | None = 0.05
