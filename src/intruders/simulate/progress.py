"""Progress of a long run, reported in its own log (never on the terminal, where Snakemake's own
"N of M steps done" must stay readable).

A line is written each time the run passes another tenth of its work, and at least every
``every_wall_s`` of wall time: how far it is (simulated time, or grains poured), steps per second
since the last line, and the wall time left at the rate so far (for a run that may stop early,
at rest, the most it can take).  A resumed run says where it resumed and counts from there.
"""

from __future__ import annotations

import time
from collections.abc import Callable


def format_duration(seconds: float) -> str:
    seconds = max(0, round(seconds))
    hours, rest = divmod(seconds, 3600)
    minutes, secs = divmod(rest, 60)
    return f"{hours}:{minutes:02d}:{secs:02d}"


class Progress:
    """Writes progress lines for work of size ``total`` (in ``unit``) through ``note``."""

    def __init__(self, note: Callable[[str], None], label: str, total: float, unit: str = "s",
                 done: float = 0.0, steps: int = 0, fraction: float = 0.1,
                 every_wall_s: float = 60.0, clock: Callable[[], float] = time.monotonic) -> None:
        self.note, self.label, self.total, self.unit = note, label, total, unit
        self.fraction, self.every_wall_s, self.clock = fraction, every_wall_s, clock
        self.start_done = self.last_done = done
        self.last_steps = steps
        self.start_wall = self.last_wall = clock()
        share = done / total if total else 1.0
        self.next_fraction = (int(share / fraction + 1e-9) + 1) * fraction

    def resumed(self) -> None:
        self.note(f"progress {self.label}: resumed from a restart at {self.last_done:.6g} of "
                  f"{self.total:.6g} {self.unit}")

    def update(self, done: float, steps: int) -> str | None:
        """Report if another tenth is done or enough wall time has passed; return the line.

        ``steps`` counts the time steps run so far (for the rate)."""
        now = self.clock()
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
