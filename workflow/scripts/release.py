"""Snakemake script: release the intruders of {scene} on the relaxed bed of (model, seed)."""

import json

from intruders.config import resolve_config
from intruders.kernel.parallel import relaunch_under_mpi
from intruders.simulate.release import release_run
from intruders.store.provenance import run_provenance

relaunch_under_mpi(snakemake)  # (tasks > 1: on every MPI rank, then exit)

study = resolve_config(snakemake.config, check_engine=False)
wc = snakemake.wildcards
model, scene, seed = study.models[wc.model], study.scenes[wc.scene], int(wc.seed)
bed = json.loads(open(snakemake.input.bed_state).read())
attrs = run_provenance(model, scene, seed, snakemake.scriptdir + "/../..")
attrs.update(bed_status=bed["status"], bed_grain_count=bed["grain_count"],
             bed_packing_fraction=bed["packing_fraction"])
out = snakemake.output
release_run(model, scene, seed, snakemake.input.bed, out.run, log_path=snakemake.log[0],
            snapshot_dir=out.snapshots, extra_attrs=attrs)
