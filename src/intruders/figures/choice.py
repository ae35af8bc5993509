"""Which of the paper's figures a model's default study draws.  Each figure chooses its scenes by
name, so it is drawn only where the study released those scenes: a new scene joins no figure
until a figure names it (here, and where it is drawn, :mod:`intruders.figures.paper_figures`)."""

from __future__ import annotations

from collections.abc import Collection

from intruders.scenes import SNAPSHOT_SCENES

#: the twins against the singles: Figs. 4 (dx), 5 (dz), 8 (dtheta) and the paths of Fig. 3
TWINS_FIGURES = ("fig4_dx.png", "fig5_dz.png", "fig8_dtheta.png", "fig3_trajectories.png")


def scene_figures(scenes: Collection[str]) -> list[str]:
    """The figures (file names) a study of ``scenes`` draws, beside its bed's (always drawn)."""
    out = list(TWINS_FIGURES) if "twins" in scenes else []
    if sum(scene.startswith("single_x0_") for scene in scenes) >= 2:
        out.append("x0_sweep.png")  # claims 1 and 7: a single's push against its x0
    return out + [f"snapshots_{scene}.png" for scene in SNAPSHOT_SCENES if scene in scenes]
