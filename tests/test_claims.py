"""Claims on synthetic datasets: the verdict follows the numbers."""

from __future__ import annotations

import numpy as np
import xarray as xr

from intruders.claims import claim_6, claim_8, evaluate


def quartets(dx_h: list[float], dz_h: list[float], cm_v: tuple[float, float]) -> xr.Dataset:
    """Final displacements of a horizontal quartet (per intruder) and a vertical one (CM)."""
    scenes = ["quartet_horizontal", "quartet_vertical"]
    time = np.array([0.0, 0.5])
    dx = np.zeros((2, 2, 4, 2))
    dz = np.zeros((2, 2, 4, 2))
    dx[0, :, :, 1], dz[0, :, :, 1] = dx_h, dz_h
    dx[1, :, :, 1], dz[1, :, :, 1] = cm_v
    dims = ("scene", "seed", "intruder", "time")
    ds = xr.Dataset(
        {"dx_m": (dims, dx), "dz_m": (dims, dz),
         "run_status": (("scene", "seed"), np.full((2, 2), "ok")),
         "intruder_label": (("scene", "intruder"), np.array([["H1", "H2", "H3", "H4"],
                                                               ["V1", "V2", "V3", "V4"]]))},
        coords={"scene": scenes, "seed": [1, 2], "intruder": np.arange(4), "time": time})
    ds["cm_dx_m"] = ds.dx_m.mean("intruder")
    ds["cm_dz_m"] = ds.dz_m.mean("intruder")
    return ds


def test_claim_6_agrees_only_when_both_grow_along_the_row():
    growing = quartets([0.01, 0.02, 0.03, 0.04], [-0.05, -0.06, -0.07, -0.08], (0.1, -0.2))
    assert claim_6(growing).verdict == "agrees"
    shrinking = quartets([0.04, 0.03, 0.02, 0.01], [-0.05, -0.06, -0.07, -0.08], (0.1, -0.2))
    assert claim_6(shrinking).verdict == "disagrees"


def test_claim_8_compares_the_columns_centre_with_the_rows():
    bends = quartets([0.01, 0.02, 0.03, 0.04], [-0.05, -0.06, -0.07, -0.08], (0.1, -0.2))
    assert claim_8(bends).verdict == "agrees"
    weak = quartets([0.01, 0.02, 0.03, 0.04], [-0.05, -0.06, -0.07, -0.08], (0.02, -0.07))
    assert claim_8(weak).verdict == "disagrees"


def test_missing_scenes_are_not_measured():
    verdicts = [c.verdict for c in evaluate(quartets([0.0] * 4, [0.0] * 4, (0.0, 0.0)))]
    assert verdicts[0] == verdicts[1] == verdicts[8] == "not measured"


def test_fidelity_note_cites_the_calibration_and_the_ladder():
    from intruders.calibration import TARGETS
    from intruders.claims import fidelity_note

    names = [t.name for t in TARGETS]
    values = np.array([[[t.paper, t.paper] for t in TARGETS],
                       [[t.paper * 3 + 1, t.paper * 3 + 1] for t in TARGETS]])
    calibration = xr.Dataset({"mean": (("candidate", "target"), values.mean(axis=2))},
                             coords={"candidate": ["good", "bad"], "target": names},
                             attrs={"chosen": "good"})
    ladder = xr.Dataset({"error": ("model", [0.0, 0.12]), "speedup": ("model", [1.0, 3.0]),
                         "cpu_s_per_run": ("model", [600.0, 200.0])},
                        coords={"model": ["good", "cheap"]}, attrs={"reference": "good"})
    note = fidelity_note("cheap", calibration, ladder)
    assert f"{len(TARGETS)} of {len(TARGETS)}" in note and "missed: none" in note
    assert "worst nRMSE of Δx, Δz 0.120 at 3.0x" in note
    calibration.attrs["chosen"] = "bad"
    assert f"0 of {len(TARGETS)}" in fidelity_note("other", calibration, ladder)
    assert "not on the ladder" in fidelity_note("other", calibration, ladder)
    assert fidelity_note("other", None, None) == ""
