# The LAMMPS jobs (prepare_bed, relax, release) under `--sdm conda`: conda-forge
# only, no pip.  conda-forge's lammps carries the GRANULAR and RIGID packages this workflow uses
# (pair granular, fix wall/gran, fix pour, fix rigid) and its Python module; the mpich build, so
# that `srun -n N` starts N ranks that talk through the cluster's PMI.  Where the main Snakemake
# process has no engine of its own, the styles are not checked up front: a missing one stops the
# first job with LAMMPS's message.  The `intruders` package itself comes from the repository's
# src/ (the workflow puts it on PYTHONPATH).  A model on the compiled contact kernel
# (engine.kernel: compiled) needs it built once in this env: `python -m intruders.kernel.native
# build` (a C++ compiler and LAMMPS's headers in <env>/include/lammps; docs/cluster.md).
# LAMMPS is pinned to the release pyproject's lammps[mpi] pins (22 Jul 2025, any of its updates:
# runs record LAMMPS's date, and a committed run or bed made by another release is made again,
# intruders.store.engines; tests/test_tooling.py checks the two pins agree).
channels:
  - conda-forge
  - nodefaults
dependencies:
  - python=3.11
  - lammps[version='>=2025.7.22,<2025.7.23', build='*mpich*']
  - mpich
  - mpi4py
  - numpy>=1.26
  - scipy>=1.15
  - xarray>=2024.1
  - netcdf4>=1.6
  - pyyaml>=6
  - jsonschema>=4
