"""Snakemake script (checkpoint): relax the poured bed of (model, seed) until at rest."""

from intruders.bed import relax_bed
from intruders.config import load_study
from intruders.kernel.parallel import relaunch_under_mpi

relaunch_under_mpi(snakemake)  # noqa: F821  (tasks > 1: on every MPI rank, then exit)

study = load_study(snakemake.config, check_engine=False)  # noqa: F821
wc = snakemake.wildcards  # noqa: F821
out = snakemake.output  # noqa: F821
relax_bed(study.models[wc.model], int(wc.seed), snakemake.input.bed, out.bed, out.state,  # noqa: F821
          out.chunks, log_path=snakemake.log[0],  # noqa: F821
          bed_hash=snakemake.params.model_hash)  # noqa: F821
