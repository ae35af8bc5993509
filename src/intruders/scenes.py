"""Scene geometry: where the intruders start, relative to the wall and the free surface.

Conventions (README): x is the horizontal distance from the near (left) wall at x = 0; the
vertical coordinate points up.  ``x0_m`` of an intruder is the gap between the wall and its
nearest surface (x0 = 0 touches the wall).  ``height_m`` is the gap between its lowest point and
the free surface.  Scene kinds:

* ``single``: one intruder; ``x0_m`` may be a list, which expands into one scene per value.
* ``row``: ``count`` touching intruders side by side at the surface, the first at ``x0_m``.
* ``column``: ``count`` touching intruders stacked at ``x0_m``, the lowest at ``height_m``.
* ``custom``: an explicit list of ``intruders`` with ``x0_m`` and ``height_m`` each.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

SCENE_KINDS = ("single", "row", "column", "custom")

#: scenes whose particles the default study draws (figure_snapshots, from its first seed's run)
SNAPSHOT_SCENES = ("twins", "quartet_horizontal", "quartet_vertical")

#: The paper's intruder: radius 3.75 cm, length 5.2 cm, mass 0.255 kg.
PAPER_INTRUDER = {"radius_m": 0.0375, "length_m": 0.052, "mass_kg": 0.255}

#: Intruders closer than this (m) count as touching, not overlapping (float round-off).
TOUCH_TOLERANCE_M = 1e-9


@dataclass(frozen=True)
class Intruder:
    """One intruder's initial placement (SI)."""

    label: str
    x0_m: float
    height_m: float
    radius_m: float
    length_m: float
    mass_kg: float

    @property
    def center_x_m(self) -> float:
        return self.x0_m + self.radius_m

    def center_z_m(self, surface_m: float) -> float:
        """Centre height given the free-surface height."""
        return surface_m + self.height_m + self.radius_m


@dataclass(frozen=True)
class Scene:
    """A named arrangement of intruders; ``rigid`` glues them into one body."""

    name: str
    kind: str
    intruders: tuple[Intruder, ...]
    rigid: bool = False

    @property
    def labels(self) -> list[str]:
        return [i.label for i in self.intruders]


def _format_cm(value_m: float) -> str:
    """0.04 -> '4cm', 0.1125 -> '11.25cm' (for scene names)."""
    text = f"{value_m * 100:.4f}".rstrip("0").rstrip(".")
    return f"{text}cm"


def _intruder_props(spec: dict[str, Any]) -> dict[str, float]:
    props = dict(PAPER_INTRUDER)
    props.update(spec.get("intruder", {}))
    factor = float(spec.get("density_factor", 1.0))
    props["mass_kg"] = float(props["mass_kg"]) * factor
    return props


def expand_scenes(name: str, spec: dict[str, Any]) -> list[Scene]:
    """Turn one config entry into scenes (a ``single`` with an x0 list gives several)."""
    kind = spec.get("kind")
    if kind not in SCENE_KINDS:
        raise ValueError(f"scenes.{name}.kind: unknown scene kind {kind!r} (known: {SCENE_KINDS})")
    props = _intruder_props(spec)
    height = float(spec.get("height_m", 0.0))
    rigid = bool(spec.get("rigid", False))
    radius = float(props["radius_m"])
    labels = spec.get("labels")

    def make(label: str, x0: float, h: float) -> Intruder:
        return Intruder(label, float(x0), float(h), radius, float(props["length_m"]),
                        float(props["mass_kg"]))

    if kind == "single":
        x0_values = spec.get("x0_m", 0.0)
        label = (labels or ["Single"])[0]
        if isinstance(x0_values, list):
            return [
                Scene(f"{name}_x0_{_format_cm(x0)}", kind, (make(label, x0, height),), rigid)
                for x0 in x0_values
            ]
        return [Scene(name, kind, (make(label, x0_values, height),), rigid)]
    if kind in ("row", "column"):
        count = int(spec.get("count", 2))
        x0 = float(spec.get("x0_m", 0.0))
        labels = labels or [f"I{i + 1}" for i in range(count)]
        if len(labels) != count:
            raise ValueError(f"scenes.{name}.labels: {labels!r} has not {count} entries")
        step = 2.0 * radius
        members = tuple(
            make(labels[i], x0 + i * step, height) if kind == "row"
            else make(labels[i], x0, height + i * step)
            for i in range(count)
        )
        return [Scene(name, kind, members, rigid)]
    entries = spec.get("intruders", [])
    members = tuple(
        make(e.get("label", f"I{i + 1}"), e.get("x0_m", 0.0), e.get("height_m", 0.0))
        for i, e in enumerate(entries)
    )
    return [Scene(name, kind, members, rigid)]


def _surface_gaps(scene: Scene) -> list[tuple[str, str, float]]:
    """Surface-to-surface gap (m, negative when overlapping) of every pair, at a common surface."""
    gaps = []
    members = scene.intruders
    for i, a in enumerate(members):
        for b in members[i + 1:]:
            distance = math.hypot(a.center_x_m - b.center_x_m, a.center_z_m(0) - b.center_z_m(0))
            gaps.append((a.label, b.label, distance - a.radius_m - b.radius_m))
    return gaps


def overlapping_pairs(scene: Scene) -> list[tuple[str, str, float]]:
    """Pairs of intruders that overlap, with their overlap depth (m)."""
    return [(a, b, -gap) for a, b, gap in _surface_gaps(scene) if -gap > TOUCH_TOLERANCE_M]
