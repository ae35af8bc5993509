"""The paper's nine claims, measured on a model's dataset, with seed spread and a verdict.

Each claim returns a :class:`Claim` with the measured value (mean ± std over seeds), the paper's
value and a verdict: ``agrees``, ``disagrees`` or ``not measured`` (a scene it needs is missing
or every run of it failed).  Thresholds for "about" are stated in each check.
"""

from __future__ import annotations

import html
import re
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import xarray as xr

CM = 100.0


@dataclass
class Claim:
    number: int
    statement: str
    paper: str
    measured: str
    verdict: str
    figure: str


def _final(ds: xr.Dataset, scene: str, var: str, intruder: int | None = 0) -> np.ndarray:
    """Final value per seed (ok runs only) of a per-intruder variable or a CM variable."""
    sub = ds[var].sel(scene=scene).where(ds.run_status.sel(scene=scene) == "ok")
    if intruder is not None and "intruder" in sub.dims:
        sub = sub.isel(intruder=intruder)
    return sub.isel(time=-1).values


def _at(ds: xr.Dataset, scene: str, var: str, t: float, intruder: int | None = 0) -> np.ndarray:
    sub = ds[var].sel(scene=scene).where(ds.run_status.sel(scene=scene) == "ok")
    if intruder is not None and "intruder" in sub.dims:
        sub = sub.isel(intruder=intruder)
    return sub.sel(time=t, method="nearest").values


def _ms(values: np.ndarray, scale: float = CM, unit: str = "cm") -> str:
    values = np.asarray(values, float)
    return f"{np.nanmean(values) * scale:.2f} ± {np.nanstd(values) * scale:.2f} {unit}"


def _need(ds: xr.Dataset, *scenes: str) -> bool:
    return all(s in ds.scene.values and (ds.run_status.sel(scene=s) == "ok").any()
               for s in scenes)


def claim_1(ds: xr.Dataset) -> Claim:
    sweep = sorted((float(str(s).split("_x0_")[1].removesuffix("cm")), str(s))
                   for s in ds.scene.values if str(s).startswith("single_x0_"))
    base = Claim(1, "Single intruders are repelled by the wall; at x0 = 0 the final Δx is about "
                 "5 cm; the effect decays with x0.", "Δx ≈ 5 cm at x0 = 0, decaying", "",
                 "not measured", "x0_sweep.png")
    if not sweep or not _need(ds, sweep[0][1]) or sweep[0][0] != 0.0:
        return base
    finals = [np.nanmean(_final(ds, s, "dx_m")) for _, s in sweep]
    at_wall = _final(ds, sweep[0][1], "dx_m")
    decays = all(a >= b - 0.005 for a, b in zip(finals, finals[1:], strict=False))
    about = 0.025 <= np.nanmean(at_wall) <= 0.075  # within 50 % of 5 cm
    base.measured = (f"Δx(x0=0) = {_ms(at_wall)}; final Δx by x0 (cm): "
                     + ", ".join(f"{x0:g}: {f * CM:.2f}" for (x0, _), f in zip(sweep, finals,
                                                                              strict=True)))
    base.verdict = "agrees" if about and decays else "disagrees"
    return base


def claim_2(ds: xr.Dataset) -> Claim:
    c = Claim(2, "CMTwin's net Δx is about 6 times that of Single at x0 = 4 cm.", "ratio ≈ 6",
              "", "not measured", "fig4_dx.png")
    if not _need(ds, "twins", "single_x0_4cm"):
        return c
    cm = _final(ds, "twins", "cm_dx_m", None)
    single = _final(ds, "single_x0_4cm", "dx_m")
    ratio = np.nanmean(cm) / np.nanmean(single) if np.nanmean(single) > 0 else np.inf
    c.measured = f"CMTwin {_ms(cm)}, Single(4 cm) {_ms(single)}, ratio {ratio:.1f}"
    c.verdict = "agrees" if 3.0 <= ratio <= 12.0 else "disagrees"
    return c


def claim_3(ds: xr.Dataset) -> Claim:
    c = Claim(3, "NearTwin is almost frozen (little Δz) between ~0.04 s and ~0.10 s while FarTwin "
              "moves.", "NearTwin Δz change ≪ FarTwin's over 0.04–0.10 s", "", "not measured",
              "fig5_dz.png")
    if not _need(ds, "twins"):
        return c
    near = _at(ds, "twins", "dz_m", 0.10, 0) - _at(ds, "twins", "dz_m", 0.04, 0)
    far = _at(ds, "twins", "dz_m", 0.10, 1) - _at(ds, "twins", "dz_m", 0.04, 1)
    c.measured = f"Δz(0.10) − Δz(0.04): NearTwin {_ms(near)}, FarTwin {_ms(far)}"
    c.verdict = "agrees" if abs(np.nanmean(near)) < 0.5 * abs(np.nanmean(far)) else "disagrees"
    return c


def claim_4(ds: xr.Dataset) -> Claim:
    c = Claim(4, "After ~0.2 s the twins basically stop sinking; CMTwin penetrates less than "
              "Single (x0 = 4 cm).", "CM Δz change after 0.2 s small; |Δz_CM| < |Δz_Single|",
              "", "not measured", "fig5_dz.png")
    if not _need(ds, "twins", "single_x0_4cm"):
        return c
    late = _final(ds, "twins", "cm_dz_m", None) - _at(ds, "twins", "cm_dz_m", 0.2, None)
    total = _final(ds, "twins", "cm_dz_m", None)
    single = _final(ds, "single_x0_4cm", "dz_m")
    c.measured = (f"CMTwin Δz after 0.2 s {_ms(late)} of {_ms(total)} in all; Single(4 cm) "
                  f"final Δz {_ms(single)}")
    stops = abs(np.nanmean(late)) < 0.2 * abs(np.nanmean(total))
    less = abs(np.nanmean(total)) < abs(np.nanmean(single))
    c.verdict = "agrees" if stops and less else "disagrees"
    return c


def claim_5(ds: xr.Dataset) -> Claim:
    c = Claim(5, "RTwin's centre is repelled about as much as CMTwin but penetrates less.",
              "Δx_RTwin ≈ Δx_CMTwin; |Δz_RTwin| < |Δz_CMTwin|", "", "not measured",
              "fig3_trajectories.png")
    if not _need(ds, "twins", "rigid_twin"):
        return c
    rx, cx = _final(ds, "rigid_twin", "cm_dx_m", None), _final(ds, "twins", "cm_dx_m", None)
    rz, cz = _final(ds, "rigid_twin", "cm_dz_m", None), _final(ds, "twins", "cm_dz_m", None)
    c.measured = f"Δx: RTwin {_ms(rx)}, CMTwin {_ms(cx)}; Δz: RTwin {_ms(rz)}, CMTwin {_ms(cz)}"
    similar = abs(np.nanmean(rx) - np.nanmean(cx)) <= 0.3 * abs(np.nanmean(cx))
    less = abs(np.nanmean(rz)) < abs(np.nanmean(cz))
    c.verdict = "agrees" if similar and less else "disagrees"
    return c


def claim_6(ds: xr.Dataset) -> Claim:
    c = Claim(6, "Horizontal quartet: repulsion and penetration increase from the nearest to the "
              "farthest intruder.", "Δx and |Δz| increase along the row", "", "not measured",
              "snapshots_quartet_horizontal.png")
    if not _need(ds, "quartet_horizontal"):
        return c
    n = int((ds.intruder_label.sel(scene="quartet_horizontal") != "").sum())
    dx = [np.nanmean(_final(ds, "quartet_horizontal", "dx_m", k)) for k in range(n)]
    dz = [np.nanmean(_final(ds, "quartet_horizontal", "dz_m", k)) for k in range(n)]
    c.measured = ("final Δx (cm): " + ", ".join(f"{v * CM:.2f}" for v in dx)
                  + "; final Δz (cm): " + ", ".join(f"{v * CM:.2f}" for v in dz))
    up = all(b >= a for a, b in zip(dx, dx[1:], strict=False))
    deeper = all(abs(b) >= abs(a) for a, b in zip(dz, dz[1:], strict=False))
    c.verdict = "agrees" if up and deeper else "disagrees"
    return c


def claim_7(ds: xr.Dataset) -> Claim:
    c = Claim(7, "Single at x0 = 11.25 cm barely moves sideways and sinks ~15 cm.",
              "|Δx| small, Δz ≈ −15 cm", "", "not measured", "x0_sweep.png")
    scene = "single_x0_11.25cm"
    if not _need(ds, scene):
        return c
    dx, dz = _final(ds, scene, "dx_m"), _final(ds, scene, "dz_m")
    c.measured = f"Δx {_ms(dx)}, Δz {_ms(dz)}"
    ok = abs(np.nanmean(dx)) < 0.01 and 0.10 <= -np.nanmean(dz) <= 0.20
    c.verdict = "agrees" if ok else "disagrees"
    return c


def claim_8(ds: xr.Dataset) -> Claim:
    c = Claim(8, "Vertical quartet bends away from the wall: much larger net Δx and Δz than the "
              "horizontal one.", "CM |Δx|, |Δz| vertical ≫ horizontal", "", "not measured",
              "snapshots_quartet_vertical.png")
    if not _need(ds, "quartet_vertical", "quartet_horizontal"):
        return c
    vx, hx = _final(ds, "quartet_vertical", "cm_dx_m", None), _final(
        ds, "quartet_horizontal", "cm_dx_m", None)
    vz, hz = _final(ds, "quartet_vertical", "cm_dz_m", None), _final(
        ds, "quartet_horizontal", "cm_dz_m", None)
    c.measured = f"CM Δx: vertical {_ms(vx)}, horizontal {_ms(hx)}; CM Δz: vertical {_ms(vz)}, " \
                 f"horizontal {_ms(hz)}"
    larger = np.nanmean(vx) > 1.5 * np.nanmean(hx) and abs(np.nanmean(vz)) > 1.5 * abs(
        np.nanmean(hz))
    c.verdict = "agrees" if larger else "disagrees"
    return c


def claim_9(ds: xr.Dataset) -> Claim:
    c = Claim(9, "Both twins rotate clockwise, FarTwin more than NearTwin, both more than Single "
              "at x0 = 0.", "Δθ_Far > Δθ_Near > Δθ_Single(0) > 0", "", "not measured",
              "fig8_dtheta.png")
    if not _need(ds, "twins", "single_x0_0cm"):
        return c
    near, far = _final(ds, "twins", "dtheta_rad", 0), _final(ds, "twins", "dtheta_rad", 1)
    single = _final(ds, "single_x0_0cm", "dtheta_rad")
    c.measured = (f"NearTwin {_ms(near, 1, 'rad')}, FarTwin {_ms(far, 1, 'rad')}, Single(0) "
                  f"{_ms(single, 1, 'rad')}")
    n, f, s = (np.nanmean(v) for v in (near, far, single))
    c.verdict = "agrees" if n > 0 and f > n and n > s else "disagrees"
    return c


CLAIMS: tuple[Callable[[xr.Dataset], Claim], ...] = (
    claim_1, claim_2, claim_3, claim_4, claim_5, claim_6, claim_7, claim_8, claim_9)


def evaluate(ds: xr.Dataset) -> list[Claim]:
    return [check(ds) for check in CLAIMS]


def report_markdown(ds: xr.Dataset, claims: list[Claim], wall_note: str = "") -> str:
    """``results/report.md``: one row per claim, with provenance of the dataset."""
    lines = [
        f"# Claims of Espinosa et al. (2022), model `{ds.attrs.get('model', '')}`",
        "",
        f"Seeds: {ds.sizes['seed']}; LAMMPS {ds.attrs.get('lammps_version', '')}; "
        f"revision {ds.attrs.get('git_revision', '')}. Values are final (last sample) means "
        "± seed-to-seed std over runs that ended `ok`.",
        "",
        "| # | claim | paper | measured | verdict | figure |",
        "| --- | --- | --- | --- | --- | --- |",
    ]
    for c in claims:
        cells = [str(c.number), c.statement, c.paper, c.measured, f"**{c.verdict}**", c.figure]
        lines.append("| " + " | ".join(cell.replace("|", "\\|") for cell in cells) + " |")
    failed = [(str(s), int(k)) for s in ds.scene.values for k in ds.seed.values
              if str(ds.run_status.sel(scene=s, seed=k).values) not in ("ok", "nan", "")]
    lines += ["", f"Runs not ok: {failed if failed else 'none'}."]
    if wall_note:
        lines += ["", wall_note]
    return "\n".join(lines) + "\n"


def fidelity_note(model: str, calibration: xr.Dataset | None,
                  ladder: xr.Dataset | None) -> str:
    """How far to trust the model: the calibrated reference's verdicts against the paper's
    numbers (studies/calibration) and this model's error against that reference (the ladder)."""
    from intruders.calibration import TARGETS, verdicts  # noqa: PLC0415

    lines = ["## Fidelity", ""]
    if calibration is not None:
        chosen = str(calibration.attrs.get("chosen", ""))
        if chosen in calibration.candidate.values:
            judged = verdicts(calibration, chosen)
            met = [t.description for t in TARGETS if judged[t.name]]
            missed = [t.description for t in TARGETS if judged[t.name] is False]
            lines.append(f"Calibrated reference `{chosen}` (studies/calibration/calibration.md): "
                         f"{len(met)} of {len(TARGETS)} of the paper's numbers within their "
                         f"tolerance; missed: {'; '.join(missed) if missed else 'none'}.")
    if ladder is not None and model in ladder.model.values:
        row = ladder.sel(model=model)
        lines.append(f"Against the ladder's reference `{ladder.attrs.get('reference', '')}`: "
                     f"worst nRMSE of Δx, Δz {float(row.error):.3f} at "
                     f"{float(row.speedup):.1f}x less CPU ({float(row.cpu_s_per_run):.0f} CPU s "
                     "per run; studies/ladder/speed_accuracy.md).")
    elif ladder is not None:
        lines.append(f"`{model}` is not on the ladder: its error against the reference is not "
                     "measured.")
    return "\n".join(lines) if len(lines) > 2 else ""


def report_html(markdown: str) -> str:
    """The claims report as a standalone HTML page, for Snakemake's HTML report (which shows
    HTML inline but markdown only as a download).  Handles exactly what
    :func:`report_markdown` writes: a heading, paragraphs, one table, bold and code spans."""

    def inline(text: str) -> str:
        text = html.escape(text.replace("\\|", "|"))
        text = re.sub(r"\*\*(.+?)\*\*", r"<b>\1</b>", text)
        return re.sub(r"`(.+?)`", r"<code>\1</code>", text)

    body, rows = [], []
    for line in markdown.splitlines() + [""]:
        if line.startswith("|"):
            cells = [c.strip() for c in re.split(r"(?<!\\)\|", line)[1:-1]]
            if not all(set(c) <= {"-", " "} for c in cells):
                rows.append(cells)
            continue
        if rows:
            head = "".join(f"<th>{inline(c)}</th>" for c in rows[0])
            rest = "".join("<tr>" + "".join(f"<td>{inline(c)}</td>" for c in r) + "</tr>"
                           for r in rows[1:])
            body.append(f"<table><tr>{head}</tr>{rest}</table>")
            rows = []
        if line.startswith("# "):
            body.append(f"<h1>{inline(line[2:])}</h1>")
        elif line.startswith("## "):
            body.append(f"<h2>{inline(line[3:])}</h2>")
        elif line.strip():
            body.append(f"<p>{inline(line)}</p>")
    style = ("body{font-family:sans-serif;font-size:14px} table{border-collapse:collapse} "
             "td,th{border:1px solid #bbb;padding:4px;vertical-align:top}")
    return (f"<!DOCTYPE html><html><head><meta charset='utf-8'><style>{style}</style></head>"
            f"<body>{''.join(body)}</body></html>\n")
