"""When intruders are at rest: a displacement criterion over a trailing window.

Resting intruders in these beds jitter at a few mm/s (contacts chatter), so a speed threshold
rarely fires while an intruder creeping at 1 cm/s has a small speed too.  What separates the two
is net motion: over the trailing window of ``hold_s`` seconds, every intruder's centre stays within
``displacement_m`` of where it is now, and its rim (radius times rotation) too.  The same function
serves the release (stop at rest) and the analysis (was a run capped at ``t_max`` still moving?),
so "final" means one thing everywhere.
"""

from __future__ import annotations

import numpy as np


def trailing_motion_m(time_s: np.ndarray, x_m: np.ndarray, z_m: np.ndarray,
                      theta_rad: np.ndarray, radius_m: np.ndarray, hold_s: float) -> float:
    """Largest excursion (m) of any intruder's centre or rim from its last position over the
    last ``hold_s`` seconds; NaN when the record is shorter than the window.

    Arrays are (time, intruder) (``radius_m``: per intruder); NaN samples (a failed run's
    padding) are ignored.
    """
    time_s = np.asarray(time_s, dtype=float)
    if time_s.size == 0 or time_s[-1] - time_s[0] < hold_s - 1e-12:
        return float("nan")
    window = time_s >= time_s[-1] - hold_s - 1e-12
    x, z, theta = (np.asarray(a, dtype=float)[window] for a in (x_m, z_m, theta_rad))
    centre = np.hypot(x - x[-1], z - z[-1])
    rim = np.abs(theta - theta[-1]) * np.asarray(radius_m, dtype=float)
    motion = np.maximum(centre, rim)
    if not np.isfinite(motion).any():  # a failed run's padding: nothing to judge
        return float("nan")
    return float(np.nanmax(motion))


def at_rest(motion_m: float, displacement_m: float) -> bool:
    """The rest verdict on a trailing motion (False when it could not be measured)."""
    return bool(np.isfinite(motion_m) and motion_m < displacement_m)
