"""Snakemake script: prepare (pour, or place and drop) the bed of (model, seed)."""

from intruders.config import resolve_config
from intruders.kernel.parallel import relaunch_under_mpi
from intruders.simulate.bed import prepare_bed

relaunch_under_mpi(snakemake)  # (tasks > 1: on every MPI rank, then exit)

study = resolve_config(snakemake.config, check_engine=False)
wc = snakemake.wildcards
prepare_bed(study.models[wc.model], int(wc.seed), snakemake.output.bed,
            snakemake.output.state, log_path=snakemake.log[0])
