"""Snakemake script: release the intruders of {scene} on the relaxed bed of (model, seed)."""

import json

from intruders.config import load_study
from intruders.kernel.parallel import relaunch_under_mpi
from intruders.provenance import run_provenance
from intruders.release import release_run

relaunch_under_mpi(snakemake)  # noqa: F821  (tasks > 1: on every MPI rank, then exit)

study = load_study(snakemake.config, check_engine=False)  # noqa: F821
wc = snakemake.wildcards  # noqa: F821
model, scene, seed = study.models[wc.model], study.scenes[wc.scene], int(wc.seed)
bed = json.loads(open(snakemake.input.bed_state).read())  # noqa: F821
attrs = run_provenance(model, scene, seed, snakemake.scriptdir + "/../..")  # noqa: F821
attrs.update(bed_status=bed["status"], bed_grain_count=bed["grain_count"],
             bed_packing_fraction=bed["packing_fraction"])
out = snakemake.output  # noqa: F821
release_run(model, scene, seed, snakemake.input.bed, out.run, log_path=snakemake.log[0],  # noqa: F821
            snapshot_dir=out.snapshots, extra_attrs=attrs)
