"""The paper's numbers in one place: Espinosa et al., "Intruders cooperatively interact with a
wall into granular matter", Granular Matter 24:39 (2022).

Each :class:`Stated` number carries its value (SI), the band within which a measurement counts as
the paper's number, and where the paper states it, so that a verdict can say what it was judged
against.  The band is ±30 % of the value (:data:`RELATIVE_BAND`) unless the paper gives one;
"barely any" displacement is ±1 cm (:data:`BARELY_M`), defined here once.  Claims, calibration and
sensitivity read these; nobody keeps a copy.
"""

from __future__ import annotations

from dataclasses import dataclass

#: relative half-width of a band where the paper gives none ("about", "≈", "~")
RELATIVE_BAND = 0.30
#: what "barely any" displacement allows, m (either side of zero)
BARELY_M = 0.01

#: the experiment's container, the cell the paper's DEM reproduces ("cuboid with the same
#: experimental dimensions", main text; 47.5 cm wide, 60 cm tall, plates 5.3 cm apart, supplement)
CELL_WIDTH_M = 0.475
CELL_HEIGHT_M = 0.60
CELL_THICKNESS_M = 0.053

#: the paper's DEM contacts: Young's modulus 5 GPa (supplement, "DEM simulations"); the step it
#: needs (5.6e-7 s there) is out of reach here, so the slab runs softer and extrapolates
PAPER_YOUNGS_MODULUS_PA = 5.0e9

#: how many times the paper repeated each configuration: its experiments' curves average 10
#: measurements (main text, figure captions), its DEM's 10 simulations with different random
#: seeds for the particle generation (supplement)
REPETITIONS = 10

MAIN_TEXT = "main text"
FIGURE = "figure"
SUPPLEMENT = "supplement"
#: what a number was measured on: the paper's experiments (the real intruders, 0.255 kg each) or
#: its DEM (whose intruders' mass it does not state: a lattice body of 1 mm spheres at 1063 kg/m^3
#: would weigh pi/6 of the cylinder's, about 0.13 kg, unless the mass was set: docs/physics.md)
EXPERIMENT = "experiment"
DEM = "DEM"
#: what a number is (``Stated.origin``): the paper's own words, a number derived by combining
#: them, or one read off the predecessor paper's video (the paper states none)
STATED, DERIVED, PREDECESSOR_VIDEO = "stated", "derived", "predecessor's video"


@dataclass(frozen=True)
class Stated:
    """One number the paper states, with the band that counts as agreeing with it."""

    name: str
    description: str
    value: float
    unit: str
    #: where the paper states it: main text, figure or supplement
    source: str
    #: the sentence or figure it comes from, and any caveat on reading it
    where: str
    #: absolute half-width of the band (None: ±RELATIVE_BAND of the value)
    half_width: float | None = None
    #: measured in the experiments or in the paper's DEM (:data:`EXPERIMENT`, :data:`DEM`)
    measured_in: str = EXPERIMENT
    #: :data:`STATED`, :data:`DERIVED` or :data:`PREDECESSOR_VIDEO`
    origin: str = STATED

    @property
    def provenance(self) -> str:
        """Where the number comes from, for a table: e.g. "the paper's DEM, main text" or
        "derived from the paper's words (main text)"."""
        if self.origin == DERIVED:
            return f"derived from the paper's words ({self.source})"
        if self.origin == PREDECESSOR_VIDEO:
            return "read off the predecessor paper's video; the paper states no number"
        return f"the paper's {'DEM' if self.measured_in == DEM else 'experiment'}, {self.source}"

    @property
    def allowed(self) -> float:
        """Half-width of the band, in the number's unit."""
        if self.half_width is not None:
            return self.half_width
        return RELATIVE_BAND * abs(self.value)

    @property
    def band(self) -> tuple[float, float]:
        """(low, high) of what counts as the paper's number."""
        return self.value - self.allowed, self.value + self.allowed

    @property
    def band_text(self) -> str:
        """The band as the reports show it: "± 30 %" or "± 1 cm"."""
        if self.half_width is None:
            return f"± {RELATIVE_BAND:.0%}"
        scale, unit = shown_in(self.unit)
        return f"± {self.half_width * scale:g}{(' ' + unit) if unit else ''}"

    def text(self) -> str:
        """Value and band for a report, e.g. "+5 cm ± 30 % (main text)"."""
        scale, unit = shown_in(self.unit)
        dem = ", its DEM" if self.measured_in == DEM else ""
        return f"{self.value * scale:g}{(' ' + unit) if unit else ''} {self.band_text} " \
               f"({self.source}{dem})"


def shown_in(unit: str) -> tuple[float, str]:
    """Scale and unit a value of ``unit`` is shown in (lengths in cm, ratios bare); the reports'
    one mapping."""
    return {"m": (100.0, "cm"), "1": (1.0, "")}.get(unit, (1.0, unit))


NUMBERS: tuple[Stated, ...] = (
    Stated("single_x0_0cm_dx", "Single x0 = 0: final Δx", 0.05, "m", MAIN_TEXT,
           "'a difference of nearly 5 cm, equivalent to the final separation of a single "
           "intruder, when released at x0 = 0 cm'"),
    Stated("single_x0_0cm_dz", "Single x0 = 0: final Δz", -0.14, "m", FIGURE,
           "approximate: read off the predecessor experiment's video (Díaz et al., PRL 125, "
           "078002, 2020) and Fig. 5(b); the paper states no number",
           origin=PREDECESSOR_VIDEO),
    Stated("single_x0_11.25cm_dx", "Single x0 = 11.25 cm: final Δx (barely any: ±1 cm)", 0.0,
           "m", MAIN_TEXT, "'barely any lateral displacement' (the DEM quartet's section)",
           half_width=BARELY_M, measured_in=DEM),
    Stated("single_x0_11.25cm_dz", "Single x0 = 11.25 cm: final Δz", -0.15, "m", MAIN_TEXT,
           "'a much greater penetration depth (~15 cm)' (the DEM quartet's section)",
           measured_in=DEM),
    Stated("twin_single_dx_ratio", "CMTwin final Δx / Single(x0 = 4 cm) final Δx", 6.0, "1",
           MAIN_TEXT, "'approximately 6 times larger than that for Single' (Fig. 4(b))"),
    Stated("cmtwin_dx", "CMTwin final Δx", 0.06, "m", MAIN_TEXT,
           "derived: 6 times Single(4 cm) and 'a difference of nearly 5 cm' give 6 cm",
           origin=DERIVED),
    Stated("single_x0_4cm_dx", "Single x0 = 4 cm: final Δx", 0.01, "m", MAIN_TEXT,
           "derived: CMTwin's 6 cm over the ratio 6 gives 1 cm ('hardly feels the wall')",
           origin=DERIVED),
    Stated("rtwin_cmtwin_dx_ratio", "RTwin final Δx / CMTwin final Δx", 1.0, "1", MAIN_TEXT,
           "'the center of mass of RTwin is horizontally repelled approximately the same amount "
           "as CMTwin' (a DEM simulation)", measured_in=DEM),
    Stated("twins_settle_time", "twins stop sinking: time CMTwin reaches 90 % of its final Δz",
           0.2, "s", MAIN_TEXT, "'after which [0.2 s] the twins basically stop moving "
           "downwards' (Fig. 5(b))"),
    Stated("sink_race_0p2s", "the sink race: CMTwin Δz − Single(x0 = 4 cm) Δz at 0.2 s "
           "(little difference: ±1 cm)", 0.0, "m", MAIN_TEXT,
           "'before 0.2 s, there is little difference in the sink process between CMTwin and "
           "Single' (Fig. 5(b)); Single read as Single(4 cm), released where CMTwin's centre "
           "starts (the figure shows Single(0) too), and 'little difference' as the ±1 cm of "
           "'barely any' (set 2026-12-25, when the reference's gap was known: 4.4 cm)",
           half_width=BARELY_M),
    Stated("packing_3d_equivalent", "bed packing (2D: the 3D packing of equal weight per area)",
           0.65, "1", SUPPLEMENT, "'a packing fraction of 0.65 ± 0.01'", half_width=0.01),
)
BY_NAME: dict[str, Stated] = {n.name: n for n in NUMBERS}

#: the two sentences on the drops whose comparator the paper leaves open (main text, the vertical
#: quartet's paragraph, Fig. 7): claims 12 and 11 quote them and judge each reading
DROP_4X_SENTENCE = ("If we release a single intruder from a height of 11.25 cm (corresponding to "
                    "the initial position of the common center of mass of the vertical quartet) "
                    "with 4 times the intruder density, it manages to touch the bottom of the "
                    "cell with a much smaller lateral displacement than the system of the 4 "
                    "vertical intruders.")
DROP_1X_SENTENCE = ("The same simulation, with the experimental density, reports a significantly "
                    "smaller vertical penetration and horizontal separation from the wall.")

#: NearTwin is "almost frozen" while FarTwin moves between these times, s (main text, Fig. 5(a))
NEAR_FROZEN_S: tuple[float, float] = (0.04, 0.10)
#: the DEM snapshots of the quartets, s (captions of Figs. 6 and 7)
SNAPSHOT_TIMES_S: tuple[float, ...] = (0.0, 0.208, 0.416, 0.620)
#: the supplement's nRMSE of its DEM against the experiment (twins, normalised by each curve's
#: largest value): NearTwin Δx, FarTwin Δx, NearTwin Δz, FarTwin Δz
SUPPLEMENT_NRMSE: dict[str, float] = {"NearTwin_dx": 0.0417, "FarTwin_dx": 0.0276,
                                      "NearTwin_dz": 0.0226, "FarTwin_dz": 0.117}
#: NearTwin rotates about twice as much as Single(x0 = 0): only in a commented-out passage of
#: the source, not in the published text; shown for orientation, never judged
NEAR_TWIN_OVER_SINGLE_ROTATION = 2.0


def number(name: str) -> Stated:
    """The stated number called ``name`` (KeyError names what exists)."""
    try:
        return BY_NAME[name]
    except KeyError:
        raise KeyError(f"the paper states no {name!r}; it states {sorted(BY_NAME)}") from None

