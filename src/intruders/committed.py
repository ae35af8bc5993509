"""Committed datasets that stand in for runs: used only while they belong to the current model.

A committed aggregated dataset (``inputs/``) records, per (scene, seed), the ``config_hash`` of
the run that made it: the hash of the model's identity, the scene and the seed
(:func:`intruders.provenance.run_provenance`).  It may stand in for a model's runs only when every
one of its runs has the hash the current model would give that run, and it holds every run the
study asks of the model (a rung asked for more seeds than were committed is re-run, not padded
with fewer); otherwise the model has changed since (a physics key, a rest rule, a step) or the
study has grown, and its runs are planned instead.
"""

from __future__ import annotations

import functools
from collections.abc import Iterable
from dataclasses import asdict
from pathlib import Path
from typing import Any

from intruders.config import config_hash
from intruders.models import Model, model_identity


@functools.cache
def _recorded(path: str) -> tuple[tuple[str, int, str], ...]:
    """(scene, seed, config_hash) of every run of a committed dataset (read once)."""
    import xarray as xr  # noqa: PLC0415  (only where a committed dataset is named)

    with xr.open_dataset(path) as ds:
        if "run_config_hash" not in ds:
            return ()
        return tuple((str(scene), int(seed), str(ds.run_config_hash.sel(scene=scene,
                                                                          seed=seed).values))
                     for scene in ds.scene.values for seed in ds.seed.values)


def mismatch(path: str | Path, model: Model, scenes: dict[str, Any],
             runs: Iterable[tuple[str, int]] = ()) -> str | None:
    """Why the committed dataset at ``path`` cannot stand in for ``model``'s runs (None: it can).

    ``scenes`` maps scene names to :class:`intruders.scenes.Scene`; ``runs`` are the (scene, seed)
    the study asks of the model, each of which the dataset must hold.
    """
    records = _recorded(str(path))
    if not records:
        return f"{path} records no run hashes"
    held = {(scene, seed) for scene, seed, _ in records}
    missing = sorted(set(runs) - held)
    if missing:
        return (f"{path} lacks {len(missing)} of the runs the study asks of {model.name} "
                f"(first: {missing[0][0]} seed {missing[0][1]})")
    identity = model_identity(model)
    for scene, seed, recorded in records:
        if scene not in scenes:
            return f"{path}: its scene {scene} is no longer configured"
        expected = config_hash(identity, asdict(scenes[scene]), seed)
        if recorded != expected:
            return (f"{path} was made by another {model.name} (run {scene} seed {seed}: hash "
                    f"{recorded}, the current model's {expected})")
    return None
