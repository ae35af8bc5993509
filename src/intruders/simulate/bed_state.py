"""What a bed looks like: its free surface, packing fraction, radius distribution and rms grain
speed, the :class:`BedState` record written beside each bed, and the relaxation history of a
model's beds as one dataset.  Read by bed preparation (:mod:`intruders.simulate.bed`), releases (the
surface an intruder starts on) and the bed figures.
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from intruders.files import read_json, write_text
from intruders.kernel.lammps_input import GRAIN_TYPE
from intruders.kernel.simulation import Particles
from intruders.models import Model

SURFACE_BIN_M = 0.01


def grain_mask(particles: Particles) -> np.ndarray:
    return particles.types == GRAIN_TYPE


def surface_profile(x: np.ndarray, tops: np.ndarray, width_m: float,
                    bin_m: float = SURFACE_BIN_M) -> tuple[np.ndarray, np.ndarray]:
    """Free-surface height per horizontal bin: the highest grain top (centre + radius) in it."""
    edges = _bin_edges(width_m, bin_m)
    centres = 0.5 * (edges[1:] + edges[:-1])
    heights = np.full(len(centres), np.nan)
    np.fmax.at(heights, _bin_index(x, edges), tops)
    return centres, heights


def _bin_edges(width_m: float, bin_m: float = SURFACE_BIN_M) -> np.ndarray:
    return np.arange(0.0, width_m + bin_m / 2, bin_m)


def _bin_index(x: np.ndarray, edges: np.ndarray) -> np.ndarray:
    return np.clip(np.digitize(x, edges) - 1, 0, len(edges) - 2)


#: a grain on top of a surface bin whose surface is farther than this fraction of its radius from
#: the floor and from every grain under its centre rests on nothing: it was in flight when the bed
#: came to rest (a jolted grain thrown up; the relaxation then zeroes every velocity and leaves it
#: hanging).
#: It is not the free surface: on seed 2 of the full slab one such grain, 19 cm above the bed
#: beside the left wall, lifted the surface under Single(0) by 2.7 cm: the intruder would have been
#: dropped onto the bed from that height.
SUPPORT_GAP_FRACTION = 0.1


def _supported(positions: np.ndarray, radii: np.ndarray, axis: int, grains: np.ndarray,
               i: int) -> bool:
    gap = SUPPORT_GAP_FRACTION * radii[i]
    if positions[i, axis] - radii[i] <= gap:
        return True
    below = grains[(grains != i) & (positions[grains, axis] < positions[i, axis])]
    distance = np.linalg.norm(positions[below] - positions[i], axis=1)
    return bool(np.any(distance - radii[below] - radii[i] <= gap))


def surface_grains(particles: Particles, model: Model) -> tuple[np.ndarray, int]:
    """The grains the free surface is made of (a mask), and how many grains are in the air above it.

    Each surface bin's highest grain is checked for support: the floor, or a grain whose centre
    is lower, within :data:`SUPPORT_GAP_FRACTION` of its radius.  One that rests on nothing is
    left out and the bin's next highest is checked, until every bin's top grain rests on
    something.  The check is one grain deep: two grains in the air one on the other would count
    (not seen in any bed here).
    """
    is_grain = grain_mask(particles)
    grains = np.flatnonzero(is_grain)
    positions, radii, axis = particles.positions, particles.radii, model.vertical_axis
    edges = _bin_edges(model.container.width_m)
    counted = is_grain.copy()
    checked: set[int] = set()
    while True:
        index = np.flatnonzero(counted)
        bins = _bin_index(positions[index, 0], edges)
        order = np.lexsort((positions[index, axis] + radii[index], bins))
        last = np.r_[bins[order][1:] != bins[order][:-1], True]
        tops = [int(i) for i in index[order][last] if int(i) not in checked]
        airborne = [i for i in tops if not _supported(positions, radii, axis, grains, i)]
        checked.update(tops)
        if not airborne:
            return counted, int(is_grain.sum() - counted.sum())
        counted[airborne] = False


def _profile(particles: Particles, model: Model) -> tuple[np.ndarray, np.ndarray, int]:
    counted, airborne = surface_grains(particles, model)
    x = particles.positions[counted, 0]
    tops = particles.positions[counted, model.vertical_axis] + particles.radii[counted]
    return *surface_profile(x, tops, model.container.width_m), airborne


def surface_height_m(particles: Particles, model: Model,
                     x_span: tuple[float, float] | None = None) -> float:
    """Mean free-surface height over ``x_span`` (or the whole width), from the bin profile of the
    grains that rest on something (:func:`surface_grains`)."""
    centres, heights, _ = _profile(particles, model)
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
    #: what made the bed (:func:`intruders.store.provenance.bed_hash`): a committed bed stands in
    #: while it is the current model's (:mod:`intruders.store.committed`); "" for a bed made
    #: before it was recorded
    bed_hash: str = ""
    #: a bed relaxed on the compiled kernel: the digest of its sources
    #: (:func:`intruders.store.provenance.kernel_provenance`); "" on ``pair granular``
    kernel_sources_sha256: str = ""
    #: grains in the air above the surface, left out of it (:func:`surface_grains`); None: a bed
    #: whose state was written before they were counted
    airborne_grains: int | None = None
    #: the rms speed the rest criterion read (``rms_speed_m_s`` less the fastest
    #: ``relax.rest_leave_out_fastest_fraction`` of the grains); None: written before it was kept
    rest_speed_m_s: float | None = None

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

    The surface is the profile of :func:`surface_profile` (1 cm bins across the width) of the
    grains that rest on something; its mean is :func:`surface_height_m`, its spread the standard
    deviation of the bins' heights; ``airborne_grains`` counts the grains above it in the air.
    """
    grains = grain_mask(particles)
    r = particles.radii[grains]
    _, heights, airborne = _profile(particles, model)
    surface = float(np.nanmean(heights))
    stats = {"surface_height_m": surface,
             "packing_fraction": packing_fraction(particles, model, surface),
             "surface_height_std_m": float(np.nanstd(heights)),
             "surface_height_min_m": float(np.nanmin(heights)),
             "surface_height_max_m": float(np.nanmax(heights)),
             "airborne_grains": airborne}
    if r.size:
        quantiles = np.quantile(r, [0.0, 0.1, 0.5, 0.9, 1.0])
        stats.update(radius_mean_m=float(r.mean()), radius_std_m=float(r.std()))
        for name, value in zip(("min", "p10", "p50", "p90", "max"), quantiles, strict=True):
            stats[f"radius_{name}_m"] = float(value)
    return stats


#: the fractions of grains, fastest first, that a relaxation's chunk records also leave out of
#: the rms speed: what a rest criterion on the packing without its few flyers would read
#: (``relax.rest_leave_out_fastest_fraction``; docs/physics.md, rest criteria)
LEAVE_OUT_FRACTIONS = (1.0e-4, 1.0e-3, 1.0e-2)


def rms_speed_m_s(particles: Particles, leave_out_fastest_fraction: float = 0.0) -> float:
    """Mass-weighted root-mean-square grain speed, less the fastest ``ceil(fraction x grains)``
    grains.  Why leave any out: a 3D relaxation's jolt throws a few small grains into the air,
    and those few carry most of the kinetic energy (measured: 5 of 51 883 carried 82 %) while the
    packing itself is at rest."""
    grains = grain_mask(particles)
    v2 = np.sum(particles.velocities[grains] ** 2, axis=1)
    m = particles.masses[grains]
    left_out = math.ceil(leave_out_fastest_fraction * m.size)
    if left_out:
        kept = np.argsort(v2, kind="stable")[:m.size - left_out]
        v2, m = v2[kept], m[kept]
    return float(np.sqrt(np.sum(m * v2) / np.sum(m))) if m.size else 0.0


def rms_speeds_leaving_out(particles: Particles) -> dict[str, float]:
    """The rms speed less the fastest grains, per fraction of :data:`LEAVE_OUT_FRACTIONS`."""
    return {f"{fraction:.0e}": rms_speed_m_s(particles, fraction)
            for fraction in LEAVE_OUT_FRACTIONS}


def bed_history_dataset(chunk_paths: list[str], state_paths: list[str]):  # noqa: ANN201
    """Relaxation records of all beds: rms speed per chunk (dims seed, chunk) and bed states."""
    import xarray as xr  # noqa: PLC0415  (the relaxing jobs need no xarray; only this record)

    from intruders.simulate import cf  # noqa: PLC0415  (nor the CF rules)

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
    surface = "height of the bed's surface grains"
    cf.describe(ds, {
        "seed": {"long_name": "seed of the bed's preparation"},
        "chunk": {"long_name": "relaxation chunk, from 1"},
        "grain_count": {"units": "1", "long_name": "grains in the relaxed bed"},
        "surface_height_m": {"units": "m", "long_name": "height of the relaxed bed's surface"},
        "packing_fraction": {"units": "1", "long_name": "area (2D) or volume (3D) fraction "
                             "of the bed"},
        "cpu_s": {"units": "s", "long_name": "CPU seconds of the bed's preparation"},
        "surface_height_std_m": {"long_name": f"std of the {surface}"},
        "surface_height_min_m": {"long_name": f"lowest {surface}"},
        "surface_height_max_m": {"long_name": f"highest {surface}"},
        "radius_mean_m": {"long_name": "mean grain radius"},
        "radius_std_m": {"long_name": "std of the grain radii"},
        **{f"radius_p{p}_m": {"long_name": f"grain radius at the {p}th percentile"}
           for p in (10, 50, 90)},
        "chunk_count": {"long_name": "relaxation chunks the bed took"},
        "status": {"long_name": "the bed's status"}})
    return cf.as_count(ds, "grain_count")
