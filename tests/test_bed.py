"""Bed preparation with the real engine: a pour that runs out of room says so, and a batch's new
grains start from forces set up for them."""

from __future__ import annotations

import numpy as np
import pytest

from intruders.figures.particles import read_data_file
from intruders.kernel.lammps_input import box_commands, grain_commands, interaction_commands
from intruders.kernel.simulation import Simulation
from intruders.models import GRAVITY_M_S2, Bed, Contact, Container, Model
from intruders.simulate.bed import pour_bed


def test_a_bed_that_overflows_the_container_stops_with_a_clear_error(tmp_path):
    # three times more grains than the 5 cm tall container holds
    model = Model(name="short", dimension=2, time_step_s=4e-6,
                  container=Container(width_m=0.06, height_m=0.05, thickness_m=0.053),
                  bed=Bed(fill_height_m=0.15, radius_min_m=0.003, radius_max_m=0.005,
                          batch_settle_s=0.02, batch_band_height_m=0.02),
                  contact=Contact(youngs_modulus_Pa=5e7))
    with pytest.raises(RuntimeError, match=r"bed of model short, seed 1: the poured grains reach"):
        pour_bed(model, 1, tmp_path / "bed.data", tmp_path / "bed.json")
    assert not (tmp_path / "bed.data").exists()  # nothing half-written


def test_a_grain_created_after_a_run_starts_from_its_own_forces_not_stale_memory():
    """Each pour batch is a run after ``create_atoms``, which leaves the new grain's force as
    memory held it: in a process that freed memory before (pytest after tests/test_files.py),
    stale values, which ``run N pre no`` then fed to the grain's first half-step (poured 2D
    grains at z ~ 1e-9 m, which ``read_data`` refused).  Here that memory is written on purpose;
    the run after ``create_atoms`` must set the forces up again, so the new grain, at rest and
    touching nothing, takes one step of gravity alone."""
    model = Model(name="two", dimension=2, time_step_s=4e-6,
                  container=Container(width_m=0.06, height_m=0.10, thickness_m=0.053),
                  bed=Bed(radius_min_m=0.003, radius_max_m=0.005),
                  contact=Contact(youngs_modulus_Pa=5e7))
    dt = model.time_step_s
    with Simulation() as sim:
        sim.commands(box_commands(model) + interaction_commands(model))
        sim.commands(grain_commands(model, 1, [0.015], [0.05], [0.004]))
        sim.run(10)
        sim.commands(grain_commands(model, 2, [0.045], [0.05], [0.004]))
        nlocal = int(sim.lmp.extract_global("nlocal"))
        new = np.array(sim.lmp.numpy.extract_atom("id", nelem=nlocal)) == 2
        for name in ("f", "torque"):  # what a freed block may hold
            sim.lmp.numpy.extract_atom(name, nelem=nlocal)[new] = [1e-3, 1e-3, 1e-3]
        sim.run(1)
        grains = sim.particles()
    position, velocity, spin = grains.positions[1], grains.velocities[1], grains.omegas[1]
    assert position[2] == 0.0 and velocity[0] == 0.0 and velocity[2] == 0.0  # the plane, no kick
    assert np.all(spin == 0.0)
    assert velocity[1] == pytest.approx(-GRAVITY_M_S2 * dt, rel=1e-12)
    assert position[1] == pytest.approx(0.05 - GRAVITY_M_S2 * dt**2 / 2, rel=1e-12)
    assert grains.velocities[0, 1] == pytest.approx(-GRAVITY_M_S2 * 11 * dt, rel=1e-12)


def test_a_bed_says_its_pour_and_relaxation_on_the_terminal_each_line_once(
        tmp_path, capfd, monkeypatch):
    """The real stages, with the terminal's pace set to speak at every update (a job's first
    line is otherwise 10 s in): a 2D pour counts grains, a 3D lattice fall and its relaxation
    simulated time, each line on stderr once (not echoed by LAMMPS) and none in the LAMMPS log.
    The poured 2D grains lie on the plane: run in this process after other tests, a batch's grains
    once left it by ~1e-9 m (the test above)."""
    from intruders.models import Relax, Restart  # noqa: PLC0415
    from intruders.simulate import progress  # noqa: PLC0415
    from intruders.simulate.bed import lattice_bed, relax_bed  # noqa: PLC0415

    monkeypatch.setattr(progress, "TERMINAL_FIRST_S", 0.0)
    monkeypatch.setattr(progress, "TERMINAL_EVERY_S", 0.0)
    short = dict(relax=Relax(chunk_s=0.01, rest_rms_speed_m_s=1e-9, max_chunks=2),
                 restart=Restart(interval_s=None), contact=Contact(youngs_modulus_Pa=5e7))
    poured = Model(name="small", dimension=2, time_step_s=4e-6,
                   container=Container(width_m=0.06, height_m=0.10, thickness_m=0.053),
                   bed=Bed(fill_height_m=0.03, radius_min_m=0.003, radius_max_m=0.005,
                           batch_settle_s=0.02, batch_band_height_m=0.02), **short)
    fallen = Model(name="small3", dimension=3, time_step_s=4e-6,
                   container=Container(width_m=0.04, height_m=0.10, thickness_m=0.02),
                   bed=Bed(fill_height_m=0.02, radius_min_m=0.003, radius_max_m=0.005,
                           method="lattice", fall_max_s=0.02), **short)
    pour_bed(poured, 1, tmp_path / "poured.data", tmp_path / "poured.json", tmp_path / "pour.log")
    assert np.all(read_data_file(tmp_path / "poured.data")["z"] == 0.0)
    lattice_bed(fallen, 2, tmp_path / "fall.data", tmp_path / "fall.json", tmp_path / "fall.log")
    relax_bed(fallen, 2, tmp_path / "fall.data", tmp_path / "relaxed.data",
              tmp_path / "relaxed.json", tmp_path / "chunks", tmp_path / "relax.log")
    lines = capfd.readouterr().err.splitlines()

    def said(start: str) -> list[str]:
        return [line[len(start):] for line in lines if line.startswith(start)]

    pour = said("prepare_bed small seed 1 (pour): ")
    grains = poured.target_grain_count()
    assert pour and all(" grains poured (" in line and "ETA to the last grain" in line
                        for line in pour)
    assert pour[-1].startswith(f"{grains} of {grains} grains poured (100 %)")
    fall = said("prepare_bed small3 seed 2 (lattice fall): ")
    relax = said("relax small3 seed 2: ")
    for lines_of, end in ((fall, "fall_max_s"), (relax, "max_chunks")):
        assert [line.split(" (")[0] for line in lines_of] == [
            "t = 0.01 of 0.02 s simulated", "t = 0.02 of 0.02 s simulated"]
        assert all(f"ETA to {end}" in line for line in lines_of)
    ours = [line for line in lines if line.startswith(("prepare_bed ", "relax "))]
    assert len(ours) == len(pour) + 4 and len(set(ours)) == len(ours)  # each line once
    logs = "".join((tmp_path / f"{stage}.log").read_text() for stage in ("pour", "fall", "relax"))
    assert "ETA to" not in logs and "# progress pour" in logs and "# progress relax" in logs
