"""Progress of a long run, reported in its own log and, for a release, on the terminal.

In the log a line is written each time the run passes another tenth of its work, and at least
every ``every_wall_s`` of wall time: how far it is (simulated time, or grains poured), steps per
second since the last line, and the wall time left at the rate so far (for a run that may stop
early, at rest, the most it can take).  A resumed run says where it resumed and counts from there.

On the terminal (``terminal``: stderr, which Snakemake shows beside its job blocks) a release, a
bed's pour or lattice fall and its relaxation say how far they are (simulated time; grains for a
pour), their rate per wall second and their ETA to the most they can take (``t_max``, the last
grain, ``fall_max_s``, ``max_chunks``), at most once every ``terminal_every_s`` (the first after
``terminal_first_s``, so that a short job stays quiet and the rate means something): a 10-minute
release or a 12-minute whole-cell bed is no longer silent, and two parallel jobs cannot bury
Snakemake's own "N of M steps done".
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import NamedTuple

#: wall seconds between two terminal lines of one job, and before its first
TERMINAL_EVERY_S = 30.0
TERMINAL_FIRST_S = 10.0


class Quantity(NamedTuple):
    """How the terminal says an amount of work: before the number, the formats of the amount
    done and of the total, their unit, and the rate's unit (per wall second)."""

    prefix: str
    spec: str
    total_spec: str
    unit: str
    rate_unit: str


#: simulated time (a release, a fall, a relaxation)
SIMULATED = Quantity("t = ", ".4g", "g", "s simulated", "simulated s")
#: grains created (a pour)
GRAINS = Quantity("", ".0f", ".0f", "grains poured", "grains")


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


def terminal_line(label: str, done: float, total: float, rate: float, end: str = "t_max",
                  quantity: Quantity = SIMULATED) -> str:
    """A job's progress for the terminal: how far (of ``total``), its rate per wall s, and the
    ETA to ``end`` (the most it can take) at that rate."""
    eta = format_duration((total - done) / rate) if rate > 0 else "?"
    share = 100 * done / total if total else 100.0
    q = quantity
    return (f"{label}: {q.prefix}{done:{q.spec}} of {total:{q.total_spec}} "
            f"{q.unit} ({share:.0f} %), {rate:.3g} {q.rate_unit} per wall s, ETA to {end} {eta}")


class Progress:
    """Writes progress lines for work of size ``total`` (in ``unit``) through ``note``, and
    through ``terminal`` at a bounded rate (:func:`terminal_line`: labelled ``terminal_label``,
    the work said as ``quantity``, the ETA to ``terminal_end``).  The terminal's pace defaults
    to :data:`TERMINAL_EVERY_S` and :data:`TERMINAL_FIRST_S`, read when a job starts."""

    def __init__(self, note: Callable[[str], None], label: str, total: float, unit: str = "s",
                 done: float = 0.0, steps: int = 0, fraction: float = 0.1,
                 every_wall_s: float = 60.0, clock: Callable[[], float] = time.monotonic,
                 terminal: Callable[[str], None] | None = None, terminal_label: str = "",
                 terminal_every_s: float | None = None, terminal_first_s: float | None = None,
                 terminal_end: str = "t_max", quantity: Quantity = SIMULATED) -> None:
        self.note, self.label, self.total, self.unit = note, label, total, unit
        self.fraction, self.every_wall_s, self.clock = fraction, every_wall_s, clock
        self.start_done = self.last_done = done
        self.last_steps = steps
        self.start_wall = self.last_wall = clock()
        share = done / total if total else 1.0
        self.next_fraction = (int(share / fraction + 1e-9) + 1) * fraction
        self.terminal, self.terminal_label = terminal, terminal_label or label
        self.terminal_end, self.quantity = terminal_end, quantity
        self.throttle = Throttle(
            self.start_wall, TERMINAL_EVERY_S if terminal_every_s is None else terminal_every_s,
            TERMINAL_FIRST_S if terminal_first_s is None else terminal_first_s)

    def resumed(self) -> None:
        self.note(f"progress {self.label}: resumed from a restart at {self.last_done:.6g} of "
                  f"{self.total:.6g} {self.unit}")

    def update(self, done: float, steps: int) -> str | None:
        """Report if another tenth is done or enough wall time has passed; return the line.

        ``steps`` counts the time steps run so far (for the rate)."""
        now = self.clock()
        if self.terminal is not None and self.throttle.due(now):
            rate = (done - self.start_done) / max(now - self.start_wall, 1e-9)
            self.terminal(terminal_line(self.terminal_label, done, self.total, rate,
                                        self.terminal_end, self.quantity))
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
