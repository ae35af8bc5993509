"""The claims report: the claims of :mod:`intruders.analysis.claims` as a markdown table with the
dataset's provenance (and, beside the finals at rest, the claims at the paper's last frame), how
far to trust the model (the calibration's and the ladder's word), and the same as standalone
HTML for Snakemake's report."""

from __future__ import annotations

from collections.abc import Iterable, Mapping

import markdown
import xarray as xr

from intruders.analysis.claim_parts import Claim, finals_per_scene
from intruders.figures.charts import ladder_baseline
from intruders.figures.tables import markdown_table
from intruders.statistics import AGREES, DISAGREES
from intruders.studies.calibration.analysis import TARGETS, verdicts
from intruders.studies.ladder.analysis import select_model_for_scenes


def report_markdown(ds: xr.Dataset, claims: list[Claim], wall_note: str = "",
                    at_last_frame: list[Claim] | None = None, figures: bool = True) -> str:
    """``results/report.md``: one row per claim, with provenance of the dataset; then, when
    given, the same claims read at the paper's last frame (:func:`at_frame`).  ``figures``:
    the column naming the study's figure of each claim (off where no figures sit beside it)."""
    lines = [
        f"# Claims of Espinosa et al. (2022), model `{ds.attrs.get('model', '')}`",
        "",
        f"Seeds: {ds.sizes['seed']}; LAMMPS {ds.attrs.get('lammps_version', '')}; "
        f"revision {ds.attrs.get('git_revision', '')}. Values are finals (the last sample of a run "
        "that came to rest or reached the floor; a run stopped by its cap while moving has "
        "none) as means ± seed std (ddof 1) [90 % t interval]; differences and "
        "ratios are paired per seed (the scenes share each seed's bed).  Verdict: **agrees** "
        "when the whole interval lies inside the paper's band (±30 % unless the paper gives "
        "one; 'barely any' ±1 cm) or on the stated side of 0, **disagrees** when it lies wholly "
        "outside, **inconclusive** otherwise (one seed: always); **not comparable**: the scenes "
        "ran in different cell widths.",
        "",
        *markdown_table(
            ["#", "claim", "paper", "measured", "verdict", *(["figure"] if figures else [])],
            (_escaped([str(c.number), c.statement, c.paper, c.measured or "—",
                       f"**{c.verdict}**", *([c.figure] if figures else [])]) for c in claims)),
    ]
    lines += open_comparators(claims)
    failed = [(str(s), int(k)) for s in ds.scene.values for k in ds.seed.values
              if str(ds.run_status.sel(scene=s, seed=k).values) not in ("ok", "nan", "")]
    lines += ["", f"Runs not ok: {failed if failed else 'none'}.", "",
              "Runs with a final value (at rest or at the bottom) / ok runs: "
              f"{finals_per_scene(ds)}.  A run capped while still moving has no final value."]
    if at_last_frame:
        frame = at_last_frame[0].frame_s
        lines += ["", f"## At the paper's last frame (t = {frame:g} s)", "",
                  f"The paper's figures and snapshots end at {frame:g} s.  Here every ok run "
                  f"counts with its value at {frame:g} s, at rest or still moving, by the same "
                  "interval rule: these are not final values, but they compare the model with "
                  "the paper on the paper's own time axis.", "",
                  *markdown_table(["#", f"measured at {frame:g} s", "verdict"],
                                  (_escaped([str(c.number), c.measured, f"**{c.verdict}**"])
                                   for c in at_last_frame))]
    if wall_note:
        lines += ["", wall_note]
    return "\n".join(lines) + "\n"


def _escaped(cells: list[str]) -> list[str]:
    """Cells with their pipes escaped (a claim's text may hold |Δz|)."""
    return [cell.replace("|", "\\|") for cell in cells]


def open_comparators(claims: Iterable[Claim]) -> list[str]:
    """Per claim whose sentence leaves its comparator open: the sentence, each reading with why
    the text does or does not make it the verdict's, and its verdict."""
    lines = []
    for c in claims:
        if not c.readings:
            continue
        lines += ["", f"Claim {c.number}, \"{c.quote}\"  Its readings:", ""]
        lines += [f"- against {r.comparator}: **{r.verdict}**"
                  f"{' (the verdict this claim takes)' if r.used else ''}; {r.why}."
                  for r in c.readings]
    return ["", "## Where the paper leaves the comparator open", *lines] if lines else []


def fidelity_note(model: str, calibration: xr.Dataset | None,
                  ladder: xr.Dataset | None, stand_in: str | None = None) -> str:
    """How far to trust the model: the calibrated reference's verdicts against the paper's
    numbers (studies/calibration) and this model's error against that reference (the ladder);
    ``stand_in``: the rung it equals but for the intruder's body, whose error is said instead."""
    lines = ["## Fidelity", ""]
    if calibration is not None:
        chosen = str(calibration.attrs.get("chosen", ""))
        if chosen in calibration.candidate.values:
            judged = verdicts(calibration, chosen)
            # the targets the table judged (one made before a target was added lacks it)
            held = [t for t in TARGETS if t.name in calibration.target.values]
            met = [t.description for t in held if judged[t.name] == AGREES]
            missed = [t.description for t in held if judged[t.name] == DISAGREES]
            lines.append(f"Calibrated reference `{chosen}` (studies/calibration/calibration.md): "
                         f"{len(met)} of {len(held)} of the paper's numbers agree (the seeds' "
                         f"90 % interval inside the paper's band); disagree: "
                         f"{'; '.join(missed) if missed else 'none'}; the rest inconclusive or "
                         "not measured.")
    if ladder is not None and model in ladder.model.values:
        row = ladder.sel(model=model)
        reference = str(ladder.attrs.get("reference", ""))
        base = ladder_baseline(ladder, model)
        against = (f"the ladder's reference `{reference}`" if base == reference else
                   f"`{base}`, the ladder's reference's numerics at its intruder (the reference: "
                   f"`{reference}`)")
        error = _with_interval(row) if "error_low" in row else f"{float(row.error):.3f}"
        lines.append(f"Against {against}: worst nRMSE of Δx, Δz {error} at "
                     f"{float(row.speedup):.1f}x less CPU ({float(row.cpu_s_per_run):.0f} CPU s "
                     "per run; studies/ladder/speed_accuracy.md).")
    elif ladder is not None and stand_in in ladder.model.values:
        row = ladder.sel(model=stand_in)
        lines.append(f"`{model}` is not on the ladder; it is `{stand_in}` but for the intruder's "
                     f"body, whose worst nRMSE of Δx, Δz against the ladder's reference "
                     f"`{ladder.attrs.get('reference', '')}` is {_with_interval(row)} "
                     "(studies/ladder/speed_accuracy.md): the error of its numerics, not of its "
                     "intruder.")
    elif ladder is not None:
        lines.append(f"`{model}` is not on the ladder: its error against the reference is not "
                     "measured.")
    return "\n".join(lines) if len(lines) > 2 else ""


def report_html(text: str) -> str:
    """The claims report as a standalone HTML page, for Snakemake's HTML report (which shows
    HTML inline but markdown only as a download): Python-Markdown with its tables extension."""
    body = markdown.markdown(text, extensions=["tables"], output_format="html")
    style = ("body{font-family:sans-serif;font-size:14px} table{border-collapse:collapse} "
             "td,th{border:1px solid #bbb;padding:4px;vertical-align:top}")
    return (f"<!DOCTYPE html><html><head><meta charset='utf-8'><style>{style}</style></head>"
            f"<body>{body}</body></html>\n")


def _with_interval(row: xr.Dataset) -> str:
    return (f"{float(row.error):.3f} [{float(row.error_low):.3f}, "
            f"{float(row.error_high):.3f}]")


def _named(model: object) -> str:
    return f"`{model}`, " if model else ""


def model_choice_markdown(rows: list[tuple[str, str, str]], ladder: xr.Dataset | None,
                          stand_ins: Mapping[str, str] | None = None,
                          stopped: Iterable[str] = ()) -> str:
    """``results/model_choice.md``: which model runs each scene and why, with what the ladder
    measured of that model against its reference (worst nRMSE of Δx, Δz [90 % interval], the
    tolerance's verdict, CPU s per run): the error behind each choice; for a model off the ladder
    that equals a rung but for the intruder's body (``stand_ins``), that rung's; else a plain
    "not on the ladder".  ``stopped``: rungs a committed run of one of the study's scenes shows
    stopped on a guard; the closing line then names the rung that holds every scene too."""
    stand_ins = dict(stand_ins or {})
    reference = str(ladder.attrs.get("reference", "")) if ladder is not None else ""
    table = []
    for scene, models, why in rows:
        errors, costs = [], []
        for model in (m.strip() for m in models.split(",")):
            rung = model if ladder is not None and model in ladder.model.values else \
                stand_ins.get(model)
            if ladder is None or rung not in ladder.model.values:
                errors.append(f"`{model}`: not on the ladder")
                costs.append("—")
                continue
            row = ladder.sel(model=rung)
            said = f"`{model}`" if rung == model else \
                f"`{model}` (its numerics: `{rung}`, the same but for the intruder's body)"
            base = ladder_baseline(ladder, rung)
            if rung == reference:
                errors.append(f"{said}: the reference itself")
            elif base != reference:
                errors.append(f"{said}: {_with_interval(row)} against `{base}` (the "
                              "reference's numerics at its intruder)")
            else:
                errors.append(f"{said}: {_with_interval(row)}")
            costs.append(f"{float(row.cpu_s_per_run):.0f}")
        table.append([scene, models, why, "; ".join(errors), "; ".join(costs)])
    lines = markdown_table(["scene", "model", "why", "error against the ladder's reference "
                            f"`{reference}` (worst nRMSE of Δx, Δz [90 % interval])",
                            "CPU s per run (ladder)"], table)
    tolerance = ladder.attrs.get("default_tolerance") if ladder is not None else None
    if tolerance is not None:
        lines += ["", f"The ladder's tolerance: {float(tolerance):g} (set before its data); its "
                  f"choice: {_named(ladder.attrs.get('chosen_model'))}"
                  f"{ladder.attrs.get('choice_reason', '')} (studies/ladder/)."]
        stopped = sorted(set(stopped) & {str(m) for m in ladder.model.values})
        if stopped:
            pick, why = select_model_for_scenes(ladder, float(tolerance), stopped)
            lines += ["", f"Among the rungs that hold every scene of this study (a committed run "
                      f"of one of its scenes stopped on a guard in {', '.join(stopped)}): "
                      f"`{pick}`, {why}."]
    return "\n".join(lines) + "\n"
