"""Snakemake script: prepare (pour, or place and drop) the bed of (model, seed)."""

from intruders.bed import prepare_bed
from intruders.config import load_study
from intruders.kernel.parallel import relaunch_under_mpi

relaunch_under_mpi(snakemake)  # noqa: F821  (tasks > 1: on every MPI rank, then exit)

study = load_study(snakemake.config, check_engine=False)  # noqa: F821
wc = snakemake.wildcards  # noqa: F821
prepare_bed(study.models[wc.model], int(wc.seed), snakemake.output.bed,  # noqa: F821
            snakemake.output.state, log_path=snakemake.log[0])  # noqa: F821
