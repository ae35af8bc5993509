"""The compiled kernel against pair granular, paired run by run over the main job (on demand).

Why: ``bench_lever.py`` times one release for 0.02 s; the main job's 33 runs (every scene x 3
seeds, to rest) on both engines, on the same beds, say what the kernel buys over whole runs and
whether its runs land where pair granular's do.  Its forces equal pair granular's to round-off
(``tests/test_contact_kernel.py``), so each pair of runs differs only as the packing's chaos
amplifies round-off: their finals must agree within the seeds' own scatter.

For each (scene, seed) that both folders hold: each run's CPU s per simulated second
(``cpu_s / (steps * time_step_s)``) and their ratio; over the pairs, the mean ratio with its 90 %
t interval (``intruders.statistics.paired_ratio``); per scene, each intruder's final Δx and Δz
(at its last sample) on both engines and their paired difference with its interval beside the
seed std of the baseline's finals.

Usage: python benchmarks/kernel_main_job.py KERNEL_RUNS BASELINE_RUNS [--out FILE]
  e.g. results/slab_coarse_wide_E5M_s8_m0p5_kernel/runs inputs/runs/slab_coarse_wide_E5M_s8_m0p5
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import xarray as xr

from intruders.figures.tables import markdown_table
from intruders.statistics import paired_difference, paired_ratio, seed_estimate


def _runs(folder: Path) -> dict[tuple[str, int], Path]:
    return {(path.parent.name, int(path.stem[4:])): path
            for path in sorted(folder.glob("*/seed*.nc"))}


def _rate(ds: xr.Dataset) -> float:
    """CPU s per simulated second of one run."""
    return float(ds.attrs["cpu_s"]) / (int(ds.attrs["steps"]) * float(ds.attrs["time_step_s"]))


def _finals(ds: xr.Dataset) -> dict[str, tuple[float, float]]:
    """Each intruder's final (Δx, Δz) in m, at its last finite sample."""
    out = {}
    for k, label in enumerate(ds.intruder.values):
        x, z = ds.x_m.values[k], ds.z_m.values[k]
        last = int(np.flatnonzero(np.isfinite(x))[-1])
        out[str(label)] = (float(x[last] - x[0]), float(z[last] - z[0]))
    return out


def _interval(e) -> str:
    return f"{e.mean:+.2f} [{e.low:+.2f}, {e.high:+.2f}]"


def report(kernel_dir: Path, base_dir: Path) -> str:
    kernel, base = _runs(kernel_dir), _runs(base_dir)
    shared = sorted(set(kernel) & set(base))
    lines = ["# The compiled kernel against pair granular over the main job's runs\n",
             f"`{kernel_dir}` (kernel) against `{base_dir}` (pair granular): {len(shared)} runs "
             "of the same scenes, seeds and beds (`benchmarks/kernel_main_job.py`).\n"]
    runs: list[tuple[str, ...]] = []
    rates_base, rates_kernel, finals = [], [], {}
    total = [0.0, 0.0]  # CPU s of the shared runs: pair granular's, the kernel's
    for scene, seed in shared:
        a, b = xr.open_dataset(base[(scene, seed)]), xr.open_dataset(kernel[(scene, seed)])
        rates_base.append(_rate(a))
        rates_kernel.append(_rate(b))
        total[0] += float(a.attrs["cpu_s"])
        total[1] += float(b.attrs["cpu_s"])
        sim = [int(d.attrs["steps"]) * float(d.attrs["time_step_s"]) for d in (a, b)]
        runs.append((scene, str(seed), f"{float(a.attrs['cpu_s']):.0f}",
                     f"{float(b.attrs['cpu_s']):.0f}", f"{sim[0]:.3f}, {sim[1]:.3f}",
                     f"{rates_base[-1] / rates_kernel[-1]:.2f}",
                     f"{a.attrs['status']}/{a.attrs['stop_reason']}, "
                     f"{b.attrs['status']}/{b.attrs['stop_reason']}"))
        final_a, final_b = _finals(a), _finals(b)
        for label, fa in final_a.items():
            finals.setdefault((scene, label), []).append((seed, fa, final_b[label]))
    lines += markdown_table(["scene", "seed", "pair granular CPU s", "kernel CPU s",
                             "simulated s (granular, kernel)", "CPU per simulated s, ratio",
                             "status (granular, kernel)"], runs, short_rule=True)
    ratio = paired_ratio(rates_base, rates_kernel)
    lines += ["", f"CPU per simulated second, pair granular over kernel: **{ratio.mean:.2f}** "
              f"[{ratio.low:.2f}, {ratio.high:.2f}] (mean of {ratio.n} per-run ratios, 90 % t "
              f"interval); CPU of the {len(shared)} runs: {total[0]:.0f} s against "
              f"{total[1]:.0f} s ({total[0] / total[1]:.2f}x, each run to its own rest).", "",
              "Finals (cm), per scene and intruder: the mean over the shared seeds on each "
              "engine, the paired difference kernel - granular with its 90 % t interval, and the "
              "baseline's seed std (the scatter a difference is set against).", ""]
    table = []
    for (scene, label), rows in sorted(finals.items()):
        cells = [scene, label, str(len(rows))]
        for axis in (0, 1):
            a = [100 * fa[axis] for _, fa, _ in rows]
            b = [100 * fb[axis] for _, _, fb in rows]
            cells += [f"{np.mean(a):+.2f}", f"{np.mean(b):+.2f}",
                      _interval(paired_difference(b, a)) if len(rows) > 1 else "",
                      f"{seed_estimate(a).std:.2f}" if len(rows) > 1 else ""]
        table.append(cells)
    lines += markdown_table(["scene", "intruder", "seeds", *(
        f"{axis} {what}" for axis in ("Δx", "Δz")
        for what in ("granular", "kernel", "kernel - granular", "seed std"))], table,
        short_rule=True)
    return "\n".join(lines) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("kernel", type=Path)
    parser.add_argument("baseline", type=Path)
    parser.add_argument("--out", type=Path)
    args = parser.parse_args()
    text = report(args.kernel, args.baseline)
    if args.out:
        args.out.write_text(text)
    print(text)


if __name__ == "__main__":
    main()
