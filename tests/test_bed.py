"""Bed preparation with the real engine: a pour that runs out of room says so."""

from __future__ import annotations

import pytest

from intruders.models import Bed, Contact, Container, Model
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


def test_a_bed_says_its_pour_and_relaxation_on_the_terminal_each_line_once(
        tmp_path, capfd, monkeypatch):
    """The real stages, with the terminal's pace set to speak at every update (a job's first
    line is otherwise 10 s in): a 2D pour counts grains, a 3D lattice fall and its relaxation
    simulated time, each line on stderr once (not echoed by LAMMPS) and none in the LAMMPS log.
    (The relaxation reads the 3D bed: a 2D pour's bed, read back in this process after other
    tests, was refused now and then for a grain's z of ~1e-9 m.)"""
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
