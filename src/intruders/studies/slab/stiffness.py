"""The slab's stiffness, extrapolated to the paper's E (5 GPa, out of reach of the step here).

A rung that differs from the rung it is compared with only in Young's modulus, on the same
beds, gives each seed's final at two E.  Assume a final deviates from its rigid-contact limit in
proportion to the contacts' overlap.  The overlap scales as E^(-2/3) at a fixed force (Hertz: a
bed under its own weight) and as E^(-2/5) at a fixed impact speed (a collision).  Then, per seed,

    q(E_target) = q_base + f (q_rung - q_base),  f = (E_t^-k - E_b^-k) / (E_r^-k - E_b^-k),

a linear combination of the two paired finals, so its seed interval is the ordinary one.  Both
exponents are shown: their spread is part of what the extrapolation does not know.  It is a
first-order estimate, not a measurement; the measured pair is the slab study's paired table.
"""

from __future__ import annotations

from dataclasses import asdict
from typing import Any

import numpy as np
import xarray as xr

from intruders.figures.tables import markdown_table
from intruders.models import Model
from intruders.paper import PAPER_YOUNGS_MODULUS_PA
from intruders.statistics import seed_estimate
from intruders.studies.slab.comparison import PAIRED_QUANTITIES, paired_finals
from intruders.studies.slab.quantities import shown

#: the overlap's exponents in E: at a fixed force (static Hertz), at a fixed impact speed
EXPONENTS = {"fixed force, E^(-2/3)": 2.0 / 3.0, "fixed impact speed, E^(-2/5)": 2.0 / 5.0}


def differs_only_in_stiffness(a: Model, b: Model) -> bool:
    """Whether two models are one model but for E (and the step E sets at the same steps per
    contact, and which beds they name: the caller checks that they share them)."""
    def core(model: Model) -> dict[str, Any]:
        d = asdict(model)
        for key in ("name", "bed_from", "time_step_s"):
            d.pop(key)
        d["contact"].pop("youngs_modulus_Pa")
        return d

    return (a.contact.youngs_modulus_Pa != b.contact.youngs_modulus_Pa) and core(a) == core(b)


def extrapolation_factor(e_base_pa: float, e_rung_pa: float, e_target_pa: float,
                         exponent: float) -> float:
    """f of the module docstring: how far past the rung's E the target lies, in overlaps."""
    base, rung, target = (e ** -exponent for e in (e_base_pa, e_rung_pa, e_target_pa))
    return (target - base) / (rung - base)


def stiffness_markdown(ds: xr.Dataset) -> list[str]:
    """The extrapolation table of every rung the dataset marks ``{rung}_stiffness_of`` (the
    rung on the same beds that differs from it only in E), empty when there is none."""
    rows: list[list[object]] = []
    for rung in (str(m) for m in ds.model.values):
        base = ds.attrs.get(f"{rung}_stiffness_of")
        if not base:
            continue
        e_base, e_rung = (float(ds.attrs[f"{m}_youngs_modulus_Pa"]) for m in (base, rung))
        for name in PAIRED_QUANTITIES:
            q_rung, q_base = paired_finals(ds, rung, base, name)
            both = np.isfinite(q_base)
            if both.sum() < 2:
                continue
            q_base, q_rung = q_base[both], q_rung[both]
            cells = [shown(name, seed_estimate(q_base)), shown(name, seed_estimate(q_rung))]
            for exponent in EXPONENTS.values():
                f = extrapolation_factor(e_base, e_rung, PAPER_YOUNGS_MODULUS_PA, exponent)
                cells.append(shown(name, seed_estimate(q_base + f * (q_rung - q_base))))
            rows.append([rung, base, name.replace("_", " "), int(both.sum()), *cells])
    if not rows:
        return []
    return ["", f"## The stiffness, extrapolated to the paper's E "
            f"({PAPER_YOUNGS_MODULUS_PA / 1e9:g} GPa)", "",
            "Per seed, q(E) = q_base + f (q_rung − q_base) from the two paired finals, "
            "assuming a final departs from its rigid-contact limit as the contacts' "
            "overlap (`intruders.studies.slab.stiffness`): an estimate, not a "
            "measurement.  Mean ± seed std [90 % t interval].", "",
            *markdown_table(["rung", "against", "quantity", "seeds", "at the base E",
                             "at the rung's E",
                             *(f"extrapolated ({name})" for name in EXPONENTS)], rows)]
