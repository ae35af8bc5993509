"""Claims on synthetic datasets: the verdict follows the numbers."""

from __future__ import annotations

import re

import numpy as np
import xarray as xr

from intruders.analysis.claims import claim_1, claim_10, evaluate, last_frame_claims
from intruders.analysis.group_claims import claim_6, claim_8, claim_11, claim_12
from intruders.studies.report import report_markdown


def scenes_dataset(finals: dict[str, dict[str, list]], width_m: dict[str, float]) -> xr.Dataset:
    """Runs that move linearly to final (dx, dz, dtheta) per seed and intruder; ``finals`` maps
    a scene to {"dx": [[per intruder] per seed], ...}; each scene ran in its cell width."""
    scenes = list(finals)
    n_seed = len(next(iter(finals.values()))["dx"])
    n_int = max(len(v["dx"][0]) for v in finals.values())
    time = np.array([0.0, 0.25, 0.5])
    data = {q: np.full((len(scenes), n_seed, n_int, time.size), np.nan)
            for q in ("dx_m", "dz_m", "dtheta_rad")}
    labels = np.full((len(scenes), n_int), "", dtype=object)
    for i, scene in enumerate(scenes):
        for q, var in (("dx", "dx_m"), ("dz", "dz_m"), ("dtheta", "dtheta_rad")):
            values = np.asarray(finals[scene].get(q, np.zeros_like(finals[scene]["dx"])), float)
            data[var][i, :, :values.shape[1]] = values[..., None] * time / time[-1]
        labels[i, :len(finals[scene]["dx"][0])] = "I"
    dims = ("scene", "seed", "intruder", "time")
    ds = xr.Dataset(
        {var: (dims, values) for var, values in data.items()}
        | {"run_status": (("scene", "seed"), np.full((len(scenes), n_seed), "ok")),
           # they reach their finals at rest ("final" means at rest: see the capped test below)
           "run_stop_reason": (("scene", "seed"), np.full((len(scenes), n_seed), "rest")),
           "run_cell_width_m": (("scene", "seed"),
                                np.repeat([[width_m[s]] for s in scenes], n_seed, axis=1)),
           "intruder_label": (("scene", "intruder"), labels.astype(str))},
        coords={"scene": scenes, "seed": np.arange(1, n_seed + 1), "intruder": np.arange(n_int),
                "time": time})
    ds["cm_dx_m"] = ds.dx_m.mean("intruder")
    ds["cm_dz_m"] = ds.dz_m.mean("intruder")
    return ds


#: three seeds' bed offsets, shared by every scene of a seed
BED = np.array([-0.004, 0.001, 0.003])


def quartets(dx_h: list[float], dz_h: list[float], cm_v: tuple[float, float],
             widths: tuple[float, float] = (0.475, 0.475)) -> xr.Dataset:
    """Final displacements of a horizontal quartet (per intruder) and a vertical one (CM), with
    a bed offset per seed common to both."""
    return scenes_dataset(
        {"quartet_horizontal": {"dx": [[v + b for v in dx_h] for b in BED],
                                "dz": [[v + b for v in dz_h] for b in BED]},
         "quartet_vertical": {"dx": [[cm_v[0] + b] * 4 for b in BED],
                              "dz": [[cm_v[1] + b] * 4 for b in BED]}},
        {"quartet_horizontal": widths[0], "quartet_vertical": widths[1]})


def test_claim_6_agrees_only_when_both_grow_along_the_row():
    growing = quartets([0.01, 0.02, 0.03, 0.04], [-0.05, -0.06, -0.07, -0.08], (0.1, -0.2))
    assert claim_6(growing).verdict == "agrees"  # the bed offsets cancel in the paired steps
    shrinking = quartets([0.04, 0.03, 0.02, 0.01], [-0.05, -0.06, -0.07, -0.08], (0.1, -0.2))
    assert claim_6(shrinking).verdict == "disagrees"
    flat = quartets([0.01, 0.02, 0.03, 0.04], [-0.05, -0.06, -0.07, -0.08], (0.1, -0.2))
    flat["dx_m"].loc[{"scene": "quartet_horizontal", "intruder": 1}] += \
        xr.DataArray([0.0, -0.012, 0.012], dims="seed") * flat.time / 0.5  # a step 0 ± 1 cm
    assert claim_6(flat).verdict == "inconclusive"


def test_claim_8_compares_the_columns_centre_with_the_rows():
    bends = quartets([0.01, 0.02, 0.03, 0.04], [-0.05, -0.06, -0.07, -0.08], (0.1, -0.2))
    assert claim_8(bends).verdict == "agrees"
    weak = quartets([0.01, 0.02, 0.03, 0.04], [-0.05, -0.06, -0.07, -0.08], (0.02, -0.07))
    assert claim_8(weak).verdict == "disagrees"  # CM Δx 2.0 cm against the row's 2.5 cm
    apart = quartets([0.01, 0.02, 0.03, 0.04], [-0.05, -0.06, -0.07, -0.08], (0.1, -0.2),
                     widths=(0.475, 0.25))
    assert claim_8(apart).verdict == "not comparable"
    del bends["run_cell_width_m"]  # a dataset that does not say its cells
    assert claim_8(bends).verdict == "not comparable"


def test_missing_scenes_are_not_measured():
    verdicts = [c.verdict for c in evaluate(quartets([0.0] * 4, [0.0] * 4, (0.0, 0.0)))]
    assert len(verdicts) == 12
    assert all(verdicts[k - 1] == "not measured" for k in (1, 2, 3, 4, 5, 7, 9, 10, 11, 12))


def sweep(dx_by_x0: dict[str, float], wall_spread: float = 0.0) -> xr.Dataset:
    finals = {f"single_x0_{x0}cm": {"dx": [[dx + b + (wall_spread * k if x0 == "0" else 0)]
                                           for k, b in enumerate(BED)],
                                    "dz": [[-0.14]] * 3}
              for x0, dx in dx_by_x0.items()}
    return scenes_dataset(finals, dict.fromkeys(finals, 0.475))


def test_claim_1_judges_the_wall_and_the_decay_by_intervals():
    assert claim_1(sweep({"0": 0.05, "2": 0.04, "4": 0.02, "11.25": 0.0})).verdict == "agrees"
    # a rise from x0 = 0 to 2 cm beyond the seeds' scatter fails the decay
    rises = claim_1(sweep({"0": 0.05, "2": 0.055, "4": 0.02}))
    assert rises.verdict == "disagrees" and "decays: disagrees" in rises.measured
    # 2 cm at the wall: wholly outside 5 cm ± 30 %
    assert claim_1(sweep({"0": 0.02, "4": 0.01})).verdict == "disagrees"
    # seeds spread over ±2 cm at the wall: the interval reaches beyond the band, undecided
    assert claim_1(sweep({"0": 0.05, "4": 0.01}, wall_spread=0.02)).verdict == "inconclusive"


def twins(near_dz: float, far_dz: float) -> dict[str, list]:
    return {"dx": [[0.03 + b, 0.07 + b] for b in BED],
            "dz": [[near_dz + b, far_dz + b] for b in BED]}


def test_claim_10_neartwin_ends_deeper():
    deeper = scenes_dataset({"twins": twins(-0.12, -0.10)}, {"twins": 0.325})
    assert claim_10(deeper).verdict == "agrees"
    shallower = scenes_dataset({"twins": twins(-0.06, -0.08)}, {"twins": 0.325})
    assert claim_10(shallower).verdict == "disagrees"


def test_claim_11_the_drop_moves_less_than_the_column():
    column = {"dx": [[0.08 + b] * 4 for b in BED], "dz": [[-0.25 + b] * 4 for b in BED]}
    less = {"dx": [[0.03 + b] for b in BED], "dz": [[-0.15 + b] for b in BED]}
    more = {"dx": [[0.10 + b] for b in BED], "dz": [[-0.15 + b] for b in BED]}
    widths = {"quartet_vertical": 0.25, "drop_1x": 0.25}
    assert claim_11(scenes_dataset({"quartet_vertical": column, "drop_1x": less},
                                   widths)).verdict == "agrees"
    assert claim_11(scenes_dataset({"quartet_vertical": column, "drop_1x": more},
                                   widths)).verdict == "disagrees"
    widths["drop_1x"] = 0.4
    assert claim_11(scenes_dataset({"quartet_vertical": column, "drop_1x": less},
                                   widths)).verdict == "not comparable"


def test_claim_12_the_dense_drop_reaches_the_floor_moving_less_than_the_column():
    column = {"dx": [[0.08 + b] * 4 for b in BED], "dz": [[-0.25 + b] * 4 for b in BED]}
    drop = {"dx": [[0.03 + b] for b in BED], "dz": [[-0.30 + b] for b in BED]}
    widths = {"quartet_vertical": 0.475, "drop_4x": 0.475}

    def scene(stops: list[str], drop_dx: float = 0.03) -> xr.Dataset:
        ds = scenes_dataset({"quartet_vertical": column,
                             "drop_4x": {**drop, "dx": [[drop_dx + b] for b in BED]}}, widths)
        ds["run_stop_reason"] = ds.run_stop_reason.astype("<U16")
        ds["run_stop_reason"].loc[{"scene": "drop_4x"}] = stops
        return ds

    assert claim_12(scene(["bottom"] * 3)).verdict == "agrees"
    assert "3 of 3 runs" in claim_12(scene(["bottom"] * 3)).measured
    # resting short of the floor in every seed: the paper's "touches the bottom" fails
    assert claim_12(scene(["rest"] * 3)).verdict == "disagrees"
    assert claim_12(scene(["bottom", "rest", "bottom"])).verdict == "inconclusive"
    # at the floor, but farther from the wall than the column's centre
    assert claim_12(scene(["bottom"] * 3, drop_dx=0.12)).verdict == "disagrees"
    # read at a frame before the runs reached the floor: not yet
    early = scene(["bottom"] * 3)
    early["run_end_time_s"] = (("scene", "seed"), np.full((2, 3), 0.5))
    early.attrs["claims_frame_s"] = 0.25
    assert claim_12(early.sel(time=slice(None, 0.25))).verdict == "disagrees"


def test_one_seed_decides_nothing():
    one = scenes_dataset({"twins": {"dx": [[0.03, 0.07]], "dz": [[-0.12, -0.10]]}},
                         {"twins": 0.325})
    assert claim_10(one).verdict == "inconclusive" and "1 seed: no interval" in \
        claim_10(one).measured


def test_fidelity_note_cites_the_calibration_and_the_ladder():
    from intruders.studies.calibration.analysis import TARGETS
    from intruders.studies.report import fidelity_note

    names = [t.name for t in TARGETS]
    values = np.array([[[t.value, t.value] for t in TARGETS],
                       [[t.value * 3 + 1, t.value * 3 + 1] for t in TARGETS]])
    calibration = xr.Dataset({"value": (("candidate", "target", "seed"), values),
                              "mean": (("candidate", "target"), values.mean(axis=2))},
                             coords={"candidate": ["good", "bad"], "target": names},
                             attrs={"chosen": "good"})
    ladder = xr.Dataset({"error": ("model", [0.0, 0.12]), "speedup": ("model", [1.0, 3.0]),
                         "cpu_s_per_run": ("model", [600.0, 200.0])},
                        coords={"model": ["good", "cheap"]}, attrs={"reference": "good"})
    note = fidelity_note("cheap", calibration, ladder)
    assert f"{len(TARGETS)} of {len(TARGETS)}" in note and "disagree: none" in note
    assert "worst nRMSE of Δx, Δz 0.120 at 3.0x" in note
    calibration.attrs["chosen"] = "bad"
    bad = fidelity_note("other", calibration, ladder)
    assert f"0 of {len(TARGETS)}" in bad and "disagree: Single x0 = 0: final Δx;" in bad
    assert "not on the ladder" in fidelity_note("other", calibration, ladder)
    assert fidelity_note("other", None, None) == ""
    # a rung at another intruder mass: its error is against the reference's numerics at it
    ladder["baseline"] = ("model", ["good", "good_heavy"])
    ladder["error_low"] = ("model", [np.nan, 0.05])
    ladder["error_high"] = ("model", [np.nan, 0.25])
    calibration.attrs["chosen"] = "good"
    note = fidelity_note("cheap", calibration, ladder)
    assert "Against `good_heavy`, the ladder's reference's numerics at its intruder" in note
    assert "0.120 [0.050, 0.250] at 3.0x" in note


def test_a_run_capped_while_moving_has_no_final_value():
    growing = quartets([0.01, 0.02, 0.03, 0.04], [-0.05, -0.06, -0.07, -0.08], (0.1, -0.2))
    assert claim_6(growing).verdict == "agrees"
    growing["run_stop_reason"][:] = "t_max"
    growing["run_at_rest"] = xr.zeros_like(growing.run_cell_width_m)  # still moving at t_max
    assert claim_6(growing).verdict == "not measured"


def test_at_the_last_frame_every_ok_run_counts_with_its_value_then():
    growing = quartets([0.01, 0.02, 0.03, 0.04], [-0.05, -0.06, -0.07, -0.08], (0.1, -0.2))
    growing["run_stop_reason"][:] = "t_max"
    growing["run_at_rest"] = xr.zeros_like(growing.run_cell_width_m)  # still moving at t_max
    assert claim_6(growing).verdict == "not measured"
    # at 0.25 s the runs are half way: the row still grows, by half the steps
    [frame] = [c for c in evaluate(growing, 0.25) if c.number == 6]
    assert frame.verdict == "agrees" and frame.frame_s == 0.25
    assert "final" not in frame.measured
    # intruder 1 ends at 2 cm (the bed offsets average 0): half of it at 0.25 s
    assert "Δx (cm): 0.50 ± 0.18 cm [0.20, 0.80], 1.00 ± 0.18 cm" in frame.measured
    failed = growing.copy(deep=True)
    failed["run_status"][:] = "overlap failure"
    assert [c for c in evaluate(failed, 0.25) if c.number == 6][0].verdict == "not measured"
    assert last_frame_claims(growing) is None  # its runs end at 0.5 s, before the paper's 0.62
    markdown = report_markdown(growing, evaluate(growing), "", evaluate(growing, 0.25))
    assert "## At the paper's last frame (t = 0.25 s)" in markdown
    assert "quartet_horizontal 0/3" in markdown  # no final value: all capped while moving


def test_an_open_comparator_is_judged_under_each_reading_and_the_text_picks_the_verdict():
    """Claim 11 against the column's centre (the reading the text supports) and against the 4x
    drop; here the drop is shallower than the 4x drop but deeper than the column, so the two
    readings part and the verdict is the column's, whichever agrees."""
    column = {"dx": [[0.08 + b] * 4 for b in BED], "dz": [[-0.20 + b] * 4 for b in BED]}
    drop_1x = {"dx": [[0.03 + b] for b in BED], "dz": [[-0.25 + b] for b in BED]}
    drop_4x = {"dx": [[0.06 + b] for b in BED], "dz": [[-0.40 + b] for b in BED]}
    ds = scenes_dataset({"quartet_vertical": column, "drop_1x": drop_1x, "drop_4x": drop_4x},
                        dict.fromkeys(("quartet_vertical", "drop_1x", "drop_4x"), 0.475))
    c = claim_11(ds)
    judged = {r.comparator: (r.verdict, r.used) for r in c.readings}
    assert judged == {"the column's centre": ("disagrees", True),
                      "the 4x drop": ("agrees", False)}
    assert c.verdict == "disagrees" and "significantly smaller" in c.quote
    report = report_markdown(ds, [c], figures=False)
    assert "## Where the paper leaves the comparator open" in report
    assert "against the 4x drop: **agrees**;" in report


def test_claim_12_reads_the_column_as_its_centre_and_judges_its_lowest_intruder_too():
    # the lowest intruder (started lowest) is pushed far; the others barely: the centre 0.065
    per_intruder = [0.14, 0.05, 0.04, 0.03]
    column = {"dx": [[v + b for v in per_intruder] for b in BED],
              "dz": [[-0.25 + b] * 4 for b in BED]}
    drop = {"dx": [[0.09 + b] for b in BED], "dz": [[-0.45 + b] for b in BED]}
    ds = scenes_dataset({"quartet_vertical": column, "drop_4x": drop},
                        {"quartet_vertical": 0.475, "drop_4x": 0.475})
    ds["run_stop_reason"] = ds.run_stop_reason.astype("<U16")
    ds["run_stop_reason"].loc[{"scene": "drop_4x"}] = ["bottom"] * 3
    ds["z0_m"] = (("scene", "seed", "intruder"),
                  np.tile([[0.37, 0.445, 0.52, 0.595]], (2, 3, 1)))
    c = claim_12(ds)
    judged = {r.comparator: (r.verdict, r.used) for r in c.readings}
    assert judged == {"the column's centre": ("disagrees", True),
                      "the column's lowest intruder": ("agrees", False)}
    assert c.verdict == "disagrees"
    # started in the other order, the lowest is the last: the reading follows z0, not the index
    ds["z0_m"] = ds.z0_m[..., ::-1].values * xr.ones_like(ds.z0_m)
    (lowest,) = [r for r in claim_12(ds).readings if not r.used]
    assert "the column's lowest intruder 3.00" in lowest.measured


def test_the_html_report_holds_every_cell_of_the_markdown_and_lists_the_readings():
    """Python-Markdown renders the report: each table cell arrives as the markdown wrote it (an
    escaped pipe a pipe, bold and code as tags), and an open comparator's readings as a list."""
    from html.parser import HTMLParser

    from intruders.studies.report import report_html

    column = {"dx": [[0.08 + b] * 4 for b in BED], "dz": [[-0.20 + b] * 4 for b in BED]}
    drop = {"dx": [[0.03 + b] for b in BED], "dz": [[-0.25 + b] for b in BED]}
    ds = scenes_dataset({"quartet_vertical": column, "drop_1x": drop, "drop_4x": drop},
                        dict.fromkeys(("quartet_vertical", "drop_1x", "drop_4x"), 0.475))
    markdown = report_markdown(ds, evaluate(ds), "", evaluate(ds, 0.25))
    written = [cell.strip().replace("\\|", "|").replace("**", "").replace("`", "")
               for line in markdown.splitlines() if line.startswith("| ")
               and not line.startswith("| ---")
               for cell in re.split(r"(?<!\\)\|", line)[1:-1]]

    class Cells(HTMLParser):
        def __init__(self) -> None:
            super().__init__()
            self.cells: list[str] = []
            self.tags: list[str] = []
            self.open: str | None = None

        def handle_starttag(self, tag: str, attrs: list) -> None:
            self.tags.append(tag)
            self.open = "" if tag in ("td", "th") else self.open

        def handle_endtag(self, tag: str) -> None:
            if tag in ("td", "th"):
                self.cells.append(self.open.strip())
                self.open = None

        def handle_data(self, data: str) -> None:
            if self.open is not None:
                self.open += data

    page = Cells()
    page.feed(report_html(markdown))
    assert page.cells == written and "|" in "".join(written)
    readings = [line for line in markdown.splitlines() if line.startswith("- against")]
    assert readings and page.tags.count("li") == len(readings)
    assert page.tags.count("table") == 2
    assert "<strong>disagrees</strong>" in report_html(markdown)
