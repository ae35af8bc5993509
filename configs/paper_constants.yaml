# The issue's third candidate (docs/physics.md, "What the paper's stated DEM constants describe"):
# the paper's DEM constants read in LAMMPS's SI semantics, the one reading that could be run
# (E = 0.496 MPa from Kn = 3.6e5, gamma_n = 6.8e6 through gran/hertz/history; the 5 GPa reading
# needs a step 25x finer than the reference's), on the reference's beds and intruder, paired
# with the reference.  A probe first: one seed on the four calibration scenes, since the same
# reading at the experiment's mass stopped on the overlap guard in every ladder scene within
# 0.26 s; more seeds only if it holds.  It held on seed 1 (2026-12-24: every run at rest, no
# guard), so seeds 2-3 follow, as set before (8 releases at ~110 CPU s, measured on seed 1).
# `snakemake --cores 2 --configfile=configs/paper_constants.yaml calibration`, then
# `publish_calibration` (studies/calibration/paper_constants/)
# Cost, set before the runs: 4 releases at ~150-250 CPU s (a step ~6x the reference's, Pair
# ~1.65x as fast); the reference's seed-1 runs are committed (inputs/runs).
# (The study section is required; its seed is one the study does not release.)
seeds: [6]
study:
  models: [slab_coarse_wide_E5M_s8]
  scenes: [twins]
model_files: [models/2d.yaml, models/ladder_2dn.yaml, models/slab.yaml]
scenes:
  single:
    {kind: single, x0_m: [0.0, 0.04, 0.1125]}
  twins:
    {kind: row, count: 2, x0_m: 0.0, labels: [NearTwin, FarTwin]}
calibration:
  label: paper_constants  # its own folder: results/ and studies/calibration/paper_constants/
  scenes: [single_x0_0cm, single_x0_11.25cm, twins, single_x0_4cm]
  seeds: [1, 2, 3]
  candidates:
    - {model: slab_coarse_wide_m0p5}
    - {model: slab_coarse_wide_paper_si_m0p5, paired_with: slab_coarse_wide_m0p5}
  chosen: slab_coarse_wide_m0p5
