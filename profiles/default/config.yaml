# The workflow profile: Snakemake applies it to every run from this directory, so `snakemake` on a
# laptop needs no flags.  One MPI rank per job (jobs launch themselves through srun only inside a
# SLURM allocation).  `--profile profiles/slurm` adds the cluster's settings on top, but a key set
# here wins over that profile's, so only keys good for both belong here.
cores: all
keep-going: true
