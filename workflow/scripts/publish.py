"""Snakemake script: copy products into studies/ with provenance; list them in the output."""

from pathlib import Path

from intruders.files import copy_file, load_dataset, prune, write_text
from intruders.layout import Layout
from intruders.simulate.trajectory import write_atomic
from intruders.store.provenance import clean_revision, earlier_parts, file_sha256

inp, params = snakemake.input, snakemake.params
marker = Path(snakemake.output[0])
# a dirty checkout is refused (the record must say exactly what produced it), except for files
# that another part of this publication wrote from the same commit, unchanged since
checkout = snakemake.scriptdir + "/../.."
revision = clean_revision(checkout, published=earlier_parts(marker.parent, checkout))
provenance = {"produced_by": "intruders workflow (snakemake publish)",
              "publish_config_hash": params.config_hash, "publish_git_revision": revision}
target = Path(params.target)
# mirror: keep the layout under results_dir (the study); else flat
mirror = getattr(params, "mirror", False)
results = Layout.of(snakemake.config).root if mirror else None


def destination(source: str) -> Path:
    """Where a product goes: renamed, under its path in results/ (studies), or flat."""
    if source in params.rename:
        return target / params.rename[source]
    if results is not None:
        return target / Path(source).relative_to(results)
    return target / Path(source).name


written = []
for source in inp.netcdf:
    ds = load_dataset(source)
    ds.attrs.update(provenance)
    for name in ds.data_vars:  # committed copies are compressed (lossless)
        if ds[name].dtype.kind == "f":  # a count stays the integer it was stored as
            stored = {k: v for k, v in ds[name].encoding.items() if k in ("dtype", "_FillValue")}
            ds[name].encoding = {**stored, "zlib": True, "complevel": 5}
    write_atomic(ds, destination(source))
    written.append(destination(source))
for source in inp.files:
    path = destination(source)
    copy_file(source, path)
    written.append(path)
    pdf = Path(source).with_suffix(".pdf")
    if Path(source).suffix == ".png" and pdf.exists() and getattr(params, "pdf", True):
        copy_file(pdf, path.with_suffix(".pdf"))
        written.append(path.with_suffix(".pdf"))
if not mirror:  # a flat publication owns its folder's files: drop what it no longer makes
    prune(target, written)
write_text(marker, f"revision {revision}\n"
           + "".join(f"{file_sha256(p)}  {p}\n" for p in written))
