"""Snakemake script (checkpoint): relax the poured bed of (model, seed) until at rest."""

from intruders.config import resolve_config
from intruders.kernel.parallel import relaunch_under_mpi
from intruders.simulate.bed import relax_bed

relaunch_under_mpi(snakemake)  # (tasks > 1: on every MPI rank, then exit)

study = resolve_config(snakemake.config, check_engine=False)
wc = snakemake.wildcards
out = snakemake.output
relax_bed(study.models[wc.model], int(wc.seed), snakemake.input.bed, out.bed, out.state,
          out.chunks, log_path=snakemake.log[0],
          bed_hash=snakemake.params.model_hash)
