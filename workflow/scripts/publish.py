"""Snakemake script: copy study products into studies/ with provenance attributes."""

import shutil
from pathlib import Path

import xarray as xr

from intruders.provenance import git_revision
from intruders.trajectory import write_atomic

inp, params = snakemake.input, snakemake.params  # noqa: F821
provenance = {"produced_by": "intruders workflow (snakemake publish)",
              "publish_config_hash": params.config_hash,
              "publish_git_revision": git_revision(snakemake.scriptdir + "/../..")}  # noqa: F821


def publish_netcdf(source: str, target: Path) -> None:
    ds = xr.load_dataset(source)
    ds.attrs.update(provenance)
    write_atomic(ds, target)


ladder_dir, stability_dir = Path("studies/ladder"), Path("studies/stability")
publish_netcdf(inp.reference, ladder_dir / f"{params.reference_name}_dataset.nc")
publish_netcdf(inp.table, ladder_dir / "speed_accuracy.nc")
for path in inp.ladder_files:
    shutil.copy(path, ladder_dir / Path(path).name)
for path in inp.stability:
    publish_netcdf(path, stability_dir / Path(path).name)
for path in inp.stability_files:
    shutil.copy(path, stability_dir / Path(path).name)
