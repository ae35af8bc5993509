"""What the rest rule costs, replayed on finished runs (on demand; no simulation).

Why: a release stops when every intruder has stayed within ``rest_displacement_m`` over the
trailing ``rest_hold_s`` (0.1 s), not before ``t_min_s`` (``intruders.simulate.rest``); the last
0.1 s of every run is spent proving rest.  A run's samples (1 ms apart) hold everything a
cheaper rule would have seen, so each rule is replayed on them: where it would have stopped, the
share of the run's simulated time (its CPU, near enough: a step costs about the same late in a
run) that it saves, and how far its finals (Δx, Δz of every intruder at its stop) lie from the
run's own.  The current rule is replayed too: it must stop where the run stopped.

The yardstick, set before the replay was run: a rule that moves any run's final by more than
1 mm (twice the rest displacement) is not a cheaper way to the same finals.  Runs that did not
stop at rest (``stop_reason`` other than ``rest``) are left out.

Usage: python benchmarks/rest_rule_replay.py RUNS_FOLDER [RUNS_FOLDER ...] [--out FILE]
  e.g. inputs/runs/slab_coarse_wide_E5M_s8_m0p5 inputs/runs/slab_coarse_wide_m0p5
"""

from __future__ import annotations

import argparse
from collections import defaultdict
from pathlib import Path

import numpy as np
import xarray as xr

from intruders.figures.tables import markdown_table
from intruders.simulate.rest import at_rest, trailing_motion_m

#: (name, hold s, displacement m, t_min s); the first is the models' own rule
RULES = (
    ("current: 0.1 s hold, 0.5 mm, t_min 0.2 s", 0.1, 5e-4, 0.2),
    ("0.05 s hold, 0.5 mm", 0.05, 5e-4, 0.2),
    ("0.05 s hold, 0.25 mm (the same speed, 5 mm/s)", 0.05, 2.5e-4, 0.2),
    ("0.03 s hold, 0.15 mm (5 mm/s)", 0.03, 1.5e-4, 0.2),
    ("current, no t_min", 0.1, 5e-4, 0.0),
)
#: a final moved by more than this is a final changed (set before the replay)
YARDSTICK_M = 1e-3


def stop_index(ds: xr.Dataset, hold_s: float, displacement_m: float, t_min_s: float) -> int:
    """The first sample at which the rule holds (the last sample when it never does)."""
    time = ds.time.values
    x, z, theta = (ds[name].values.T for name in ("x_m", "z_m", "theta_rad"))
    radius = ds.radius_m.values
    last = int(np.flatnonzero(np.isfinite(x[:, 0]))[-1])
    for k in range(last + 1):
        if time[k] < t_min_s - 1e-12:
            continue
        motion = trailing_motion_m(time[:k + 1], x[:k + 1], z[:k + 1], theta[:k + 1], radius,
                                   hold_s)
        if at_rest(motion, displacement_m):
            return k
    return last


def replay(folders: list[Path]) -> str:
    rows: dict[str, list[tuple[float, float]]] = defaultdict(list)
    by_scene: dict[tuple[str, str], list[tuple[float, float]]] = defaultdict(list)
    checked = mismatched = 0
    for folder in folders:
        for path in sorted(folder.glob("*/seed*.nc")):
            ds = xr.open_dataset(path)
            if ds.attrs.get("stop_reason") != "rest":
                continue
            end = int(np.flatnonzero(np.isfinite(ds.x_m.values[0]))[-1])
            checked += 1
            for name, hold, displacement, t_min in RULES:
                k = stop_index(ds, hold, displacement, t_min)
                if name.startswith("current") and abs(k - end) > 1:
                    mismatched += 1
                moved = max(float(np.abs(ds[v].values[:, k] - ds[v].values[:, end]).max())
                            for v in ("x_m", "z_m"))
                saved = 1.0 - ds.time.values[k] / ds.time.values[end]
                rows[name].append((saved, moved))
                by_scene[(name, path.parent.name)].append((saved, moved))
    lines = ["# The rest rule replayed on finished runs (`benchmarks/rest_rule_replay.py`)\n",
             f"Runs: {checked} that stopped at rest, in {', '.join(f'`{f}`' for f in folders)}. "
             f"The current rule, replayed, stops within one sample of where the run stopped in "
             f"{checked - mismatched} of {checked}.  A final moved by more than "
             f"{YARDSTICK_M * 1e3:g} mm (set before the replay) is a final changed.\n"]
    overall = []
    for name, *_ in RULES:
        saved, moved = (np.array(v) for v in zip(*rows[name], strict=True))
        overall.append((name, f"{100 * saved.mean():.1f} % ({100 * saved.min():.1f}-"
                              f"{100 * saved.max():.1f})",
                        f"{1e3 * np.median(moved):.2f} mm; {1e3 * moved.max():.2f} mm",
                        f"{int((moved > YARDSTICK_M).sum())} of {moved.size}"))
    lines += markdown_table(["rule", "simulated time saved (mean; min-max)",
                             "final moved (median; max)", "runs whose final moved > 1 mm"],
                            overall, short_rule=True)
    scenes = sorted({s for _, s in by_scene})
    per_scene = []
    for name, *_ in RULES:
        cells = [name]
        for scene in scenes:
            values = np.array(by_scene[(name, scene)])
            cells.append(f"{100 * values[:, 0].mean():.0f} %; {1e3 * values[:, 1].max():.1f} mm"
                         if values.size else "")
        per_scene.append(cells)
    lines += ["", "Per scene (mean time saved; largest final moved):", ""]
    lines += markdown_table(["rule", *scenes], per_scene, short_rule=True)
    return "\n".join(lines) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folders", type=Path, nargs="+")
    parser.add_argument("--out", type=Path)
    args = parser.parse_args()
    text = replay(args.folders)
    if args.out:
        args.out.write_text(text)
    print(text)


if __name__ == "__main__":
    main()
