"""The compiled contact kernel equals ``pair granular`` contact by contact, and keeps its history.

A small 3D bed is poured once and saved as a data file; two engines read it, one on ``pair
granular`` and LAMMPS's walls, one on the kernel (``pair intruders/granular``, ``fix
intruders/walls``), add a rigid clump intruder (its
contacts use the body's whole mass, and its own friction through ``pair_coeff * 2``), drop it
into the bed and run in chunks of 50 steps, the kernel's engine given the other's positions and
velocities after each (so the packing's chaos cannot amplify round-off: over 250-step chunks it
grows to 1e-10).  After every chunk each atom's force and torque must agree to round-off (1e-12
of the largest, set before the data was seen: a missing term or a wrong factor is 1e-3 or more;
measured 4e-13 with the clump in the grains), and the runs cross neighbour-list rebuilds and
atom sorts, so the history is carried where atoms change slots.  A restart written mid-run and
read by a fresh engine must continue as the uninterrupted run does (the kernel's history is in
the restart file; measured: bit-identical).
"""

from __future__ import annotations

import ctypes
import json
import re

import numpy as np
import pytest

from intruders.kernel import native
from intruders.kernel.engine import lammps_version, open_lammps

#: the reference's law as the project writes it (lammps_input.contact_args), E softened
LAW = ("hertz/material 5e6 0.1 0.2857142857 tangential mindlin NULL 1.0 0.5 damping tsuji")
INTRUDER_LAW = LAW.replace("1.0 0.5 damping", "1.0 0.3 damping")
WALL_LAW = LAW.replace("1.0 0.5 damping", "1.0 0.4 damping")
ROUND_OFF = 1e-12


@pytest.fixture(scope="module")
def library():
    try:
        return native.library_path(lammps_version())
    except native.KernelUnavailableError as missing:
        pytest.fail(f"the kernel must be built by the install: {missing}")


def _walls(style: str) -> list[str]:
    """The cell's walls: LAMMPS's fix wall/gran beside pair granular, the kernel's own fix
    beside the kernel (as intruders.kernel.lammps_input writes them)."""
    if style == "granular":
        return [f"fix walls all wall/gran granular {WALL_LAW} xplane 0 0.06",
                f"fix plates all wall/gran granular {WALL_LAW} yplane 0 0.03",
                f"fix floor all wall/gran granular {WALL_LAW} zplane 0 NULL"]
    return [f"fix walls all {native.WALLS_FIX_STYLE} {WALL_LAW} xplane 0 0.06 yplane 0 0.03 "
            "zplane 0 NULL"]


def _physics(style: str, law: str = LAW) -> list[str]:
    # a thin skin: lists are rebuilt (and atoms sorted) inside the runs, not only at their setup
    return ["neighbor 0.0002 multi", "comm_modify mode multi vel yes",
            "neigh_modify delay 0 every 1 check yes", f"pair_style {style}",
            f"pair_coeff * * {law}", f"pair_coeff * 2 {INTRUDER_LAW}",
            *_walls(style),
            "fix gravity all gravity 9.81 vector 0 0 -1", "timestep 2e-6", "thermo 1000000",
            "atom_modify sort 100 0.01"]


def _preamble(library) -> list[str]:
    return [f"plugin load {library}", "units si", "dimension 3", "atom_style sphere",
            "atom_modify map array", "boundary f f fm", "newton off"]


@pytest.fixture(scope="module")
def saved_bed(library, tmp_path_factory):
    """About 380 grains of 4-7 mm dropped into a 6 x 3 cm box and settled (pair granular)."""
    path = tmp_path_factory.mktemp("kernel") / "bed.data"
    lmp = open_lammps(None)
    for command in [*_preamble(library), "region box block 0 0.06 0 0.03 0 0.2 units box",
                    "create_box 2 box",
                    "region fill block 0.004 0.056 0.004 0.026 0.01 0.15 units box",
                    "create_atoms 1 random 600 12345 fill overlap 0.007 maxtry 200",
                    "variable d atom 0.004+0.003*random(0,1,7)", "set type 1 diameter v_d",
                    "set type 1 density 14", *_physics("granular"),
                    "fix integrate all nve/sphere", "run 80000",
                    f"write_data {path} nocoeff nofix"]:
        lmp.command(command)
    lmp.close()
    return path


def _engine(library, bed, style: str, log=None):
    """The saved bed with a three-sphere rigid clump just above it, falling at 1 m/s."""
    lmp = open_lammps(log)
    for command in [*_preamble(library), f"read_data {bed}", *_physics(style),
                    *[f"create_atoms 2 single {x} 0.015 0.05 units box"
                      for x in (0.024, 0.03, 0.036)],
                    "group intruder type 2", "group grains type 1",
                    "set group intruder diameter 0.006", "set group intruder density 1000",
                    "neigh_modify exclude group intruder intruder",
                    "velocity intruder set 0 0 -1.0 units box",
                    "fix integrate grains nve/sphere", "fix body intruder rigid single"]:
        lmp.command(command)
    return lmp


def _state(lmp) -> dict[str, np.ndarray]:
    n = lmp.get_natoms()
    return {name: np.array(lmp.gather_atoms(name, 1, 3)).reshape(n, 3)
            for name in ("x", "v", "omega", "f", "torque")}


def _push(lmp, state: dict[str, np.ndarray]) -> None:
    for name in ("x", "v", "omega"):
        values = state[name].ravel()
        lmp.scatter_atoms(name, 1, 3, (ctypes.c_double * values.size)(*values))


def test_every_force_and_torque_equals_pair_granular(library, saved_bed, tmp_path):
    log = tmp_path / "kernel.log"
    granular = _engine(library, saved_bed, "granular")
    kernel = _engine(library, saved_bed, native.PAIR_STYLE, log)
    worst_force = worst_torque = 0.0
    contacts = 0
    for _ in range(120):
        for lmp in (granular, kernel):
            lmp.command("run 50")
        a, b = _state(granular), _state(kernel)
        worst_force = max(worst_force,
                          np.abs(a["f"] - b["f"]).max() / np.abs(a["f"]).max())
        worst_torque = max(worst_torque, np.abs(a["torque"] - b["torque"]).max()
                           / max(np.abs(a["torque"]).max(), 1e-300))
        contacts = max(contacts, int(np.count_nonzero(np.abs(a["torque"]).sum(axis=1))))
        _push(kernel, a)  # the same state for the next chunk: chaos cannot amplify round-off
    print(f"worst force {worst_force:.2e}, torque {worst_torque:.2e}, contacts {contacts}")
    assert worst_force < ROUND_OFF and worst_torque < ROUND_OFF, (worst_force, worst_torque)
    assert contacts > 300  # frictional contacts were there to compare
    # the intruder went into the grains: grain-clump contacts carried history
    assert _state(kernel)["x"][-3:, 2].max() < 0.04
    kernel.close()
    text = log.read_text()
    builds = sum(int(n) for n in re.findall(r"Neighbor list builds = (\d+)", text))
    print(f"builds within runs {builds}")
    assert builds >= 20  # within the runs (each setup also rebuilds and sorts)


def test_history_survives_a_restart(library, saved_bed, tmp_path):
    """The kernel's tangential history is in the restart: a fresh engine continues as the
    uninterrupted one does, where one started from a data file (no history) does not."""
    first = open_lammps(None)
    for command in [*_preamble(library), f"read_data {saved_bed}",
                    *_physics(native.PAIR_STYLE), "fix integrate all nve/sphere",
                    "velocity all set 0.02 0 0 units box", "run 3000",
                    f"write_restart {tmp_path / 'state.restart'}",
                    f"write_data {tmp_path / 'state.data'} nocoeff nofix", "run 2000"]:
        first.command(command)
    after = _state(first)

    def continued(load: list[str]) -> np.ndarray:
        lmp = open_lammps(None)
        for command in [*load, *_physics(native.PAIR_STYLE), "fix integrate all nve/sphere",
                        "run 2000"]:
            lmp.command(command)
        return np.abs(_state(lmp)["x"] - after["x"]).max()

    resumed = continued([f"plugin load {library}", "atom_modify map array", "newton off",
                         f"read_restart {tmp_path / 'state.restart'}"])
    forgotten = continued([*_preamble(library), f"read_data {tmp_path / 'state.data'}"])
    # a resumed run differs by setup's round-off only (docs/restarts.md)
    print(f"resumed {resumed:.2e} m, from a data file {forgotten:.2e} m")
    assert resumed < 1e-11, resumed
    assert forgotten > 100 * max(resumed, 1e-13), (forgotten, resumed)


def test_a_kernel_built_for_another_lammps_is_refused(library, tmp_path, monkeypatch):
    other = tmp_path / library.name
    other.write_bytes(library.read_bytes())
    record = native.kernel_record(library)
    record["lammps_version"] = 20230802
    native.record_path(other).write_text(json.dumps(record))
    monkeypatch.setattr(native, "candidate_libraries", lambda: [other])
    with pytest.raises(native.KernelUnavailableError, match="built for LAMMPS 20230802, this is "
                       f"LAMMPS {lammps_version()}"):
        native.library_path(lammps_version())


def test_stale_sources_are_refused(library, monkeypatch):
    monkeypatch.setattr(native, "sources_digest", lambda: "0" * 64)
    with pytest.raises(native.KernelUnavailableError, match="other sources"):
        native.library_path(lammps_version())


@pytest.mark.parametrize("damping", ["tsuji", "coeff_restitution"])
def test_one_contact_of_each_damping_equals_pair_granular(library, damping):
    """Two grains pressed together, sliding and rolling against each other, and one on the
    floor: both damping forms, every component, after 50 steps of history."""
    law = LAW.replace("damping tsuji", f"damping {damping}")
    forces = {}
    for style in ("granular", native.PAIR_STYLE):
        lmp = open_lammps(None)
        walls = (f"fix floor all wall/gran granular {law} zplane 0 NULL" if style == "granular"
                 else f"fix floor all {native.WALLS_FIX_STYLE} {law} zplane 0 NULL")
        for command in [*_preamble(library), "region box block -0.02 0.02 -0.02 0.02 0 0.04",
                        "create_box 1 box", "create_atoms 1 single 0 0 0.00249 units box",
                        "create_atoms 1 single 0.00497 0.0003 0.00249 units box",
                        "set atom * diameter 0.005", "set atom * density 14",
                        "neighbor 0.001 bin", "comm_modify vel yes",
                        f"pair_style {style}", f"pair_coeff * * {law}", walls,
                        "fix integrate all nve/sphere", "timestep 1e-6",
                        "velocity all set 0 0 0 units box", "set atom 2 omega 3 -2 5",
                        "group two id 2", "velocity two set -0.002 0.005 0.0 units box",
                        "fix gravity all gravity 9.81 vector 0 0 -1", "run 50"]:
            lmp.command(command)
        forces[style] = _state(lmp)
        lmp.close()
    a, b = forces["granular"], forces[native.PAIR_STYLE]
    assert np.linalg.norm(a["x"][1] - a["x"][0]) < 0.005  # still in contact (radius sum 5 mm)
    for name in ("f", "torque"):
        assert np.abs(a[name]).max() > 0
        assert np.abs(a[name] - b[name]).max() <= ROUND_OFF * np.abs(a[name]).max(), name


def test_an_unbuilt_kernel_stops_only_a_config_that_releases_on_it(root, monkeypatch):
    """Without the kernel (no compiler at install), the catalogue's kernel models stop nothing
    until a config releases one: then one error names the model and why."""
    from intruders.config import read_study_config, resolve_config
    from intruders.config.checks import ConfigError

    def missing(version):
        raise native.KernelUnavailableError("the compiled contact kernel is not built")

    monkeypatch.setattr("intruders.config.checks.library_path", missing)
    config = read_study_config(root / "config.yaml", root)
    config["study"] = {**config["study"], "models": ["slab_coarse_wide_E5M_s8_m0p5"]}
    catalogue = resolve_config(config, check_engine=False).models
    on_granular = {m for m, model in catalogue.items() if model.engine.kernel != "compiled"}
    config["ladder"] = {**config["ladder"], "models": [
        m for m in config["ladder"]["models"] if m in on_granular], "model_seeds": {
        m: n for m, n in config["ladder"]["model_seeds"].items() if m in on_granular}}
    resolve_config(config)  # the default study on pair granular: fine
    config["study"] = {**config["study"], "models": ["slab_coarse_wide_E5M_s8_m0p5_kernel"]}
    with pytest.raises(ConfigError, match="slab_coarse_wide_E5M_s8_m0p5_kernel.engine.kernel"):
        resolve_config(config)
