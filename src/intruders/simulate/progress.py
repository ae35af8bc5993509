"""Progress of a long run, reported in its own log and, for a release, on the terminal.

In the log a line is written each time the run passes another tenth of its work, and at least
every ``every_wall_s`` of wall time: how far it is (simulated time, or grains poured), steps per
second since the last line, and the wall time left at the rate so far (for a run that may stop
early, at rest, the most it can take).  A resumed run says where it resumed and counts from there.

On the terminal (``terminal``: stderr, which Snakemake shows beside its job blocks) a release says
its simulated time, its rate in simulated seconds per wall second and its ETA to ``t_max``, at
most once every ``terminal_every_s`` (the first after ``terminal_first_s``, so that a short job
stays quiet and the rate means something): a 10-minute release is no longer silent, and two
parallel jobs cannot bury Snakemake's own "N of M steps done".
"""

from __future__ import annotations

import time
from collections.abc import Callable


def format_duration(seconds: float) -> str:
    seconds = max(0, round(seconds))
    hours, rest = divmod(seconds, 3600)
    minutes, secs = divmod(rest, 60)
    return f"{hours}:{minutes:02d}:{secs:02d}"


class Throttle:
    """When a line is due: the first ``first_s`` after ``start``, then at most every ``every_s``
    (of wall time, as the caller's clock reads it)."""

    def __init__(self, start: float, every_s: float = 30.0, first_s: float = 10.0) -> None:
        self.every_s, self.next = every_s, start + first_s

    def due(self, now: float) -> bool:
        if now < self.next:
            return False
        self.next = now + self.every_s
        return True


def terminal_line(label: str, t_s: float, t_max_s: float, rate: float) -> str:
    """A release's progress for the terminal: simulated time, simulated s per wall s, ETA."""
    eta = format_duration((t_max_s - t_s) / rate) if rate > 0 else "?"
    share = 100 * t_s / t_max_s if t_max_s else 100.0
    return (f"{label}: t = {t_s:.4g} of {t_max_s:g} s simulated ({share:.0f} %), "
            f"{rate:.3g} simulated s per wall s, ETA to t_max {eta}")


class Progress:
    """Writes progress lines for work of size ``total`` (in ``unit``) through ``note``, and
    (a simulated time) through ``terminal`` at a bounded rate, labelled ``terminal_label``."""

    def __init__(self, note: Callable[[str], None], label: str, total: float, unit: str = "s",
                 done: float = 0.0, steps: int = 0, fraction: float = 0.1,
                 every_wall_s: float = 60.0, clock: Callable[[], float] = time.monotonic,
                 terminal: Callable[[str], None] | None = None, terminal_label: str = "",
                 terminal_every_s: float = 30.0, terminal_first_s: float = 10.0) -> None:
        self.note, self.label, self.total, self.unit = note, label, total, unit
        self.fraction, self.every_wall_s, self.clock = fraction, every_wall_s, clock
        self.start_done = self.last_done = done
        self.last_steps = steps
        self.start_wall = self.last_wall = clock()
        share = done / total if total else 1.0
        self.next_fraction = (int(share / fraction + 1e-9) + 1) * fraction
        self.terminal, self.terminal_label = terminal, terminal_label or label
        self.throttle = Throttle(self.start_wall, terminal_every_s, terminal_first_s)

    def resumed(self) -> None:
        self.note(f"progress {self.label}: resumed from a restart at {self.last_done:.6g} of "
                  f"{self.total:.6g} {self.unit}")

    def update(self, done: float, steps: int) -> str | None:
        """Report if another tenth is done or enough wall time has passed; return the line.

        ``steps`` counts the time steps run so far (for the rate)."""
        now = self.clock()
        if self.terminal is not None and self.throttle.due(now):
            rate = (done - self.start_done) / max(now - self.start_wall, 1e-9)
            self.terminal(terminal_line(self.terminal_label, done, self.total, rate))
        share = done / self.total if self.total else 1.0
        if share < self.next_fraction - 1e-9 and now - self.last_wall < self.every_wall_s:
            return None
        while self.next_fraction <= share + 1e-9:
            self.next_fraction += self.fraction
        rate = (steps - self.last_steps) / max(now - self.last_wall, 1e-9)
        speed = (done - self.start_done) / max(now - self.start_wall, 1e-9)
        left = format_duration((self.total - done) / speed) if speed > 0 else "?"
        line = (f"progress {self.label}: {done:.6g} of {self.total:.6g} {self.unit} "
                f"({100 * share:.0f} %), {rate:.0f} steps/s, about {left} left")
        self.last_done, self.last_steps, self.last_wall = done, steps, now
        self.note(line)
        return line
