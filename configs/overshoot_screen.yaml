# The 3D overshoot's screen (standalone; docs/calibration.md, "The overshoot"): one lever at a
# time on the whole cell's fastest rung, each on the reference's kept beds (paired per seed with
# the rung), judged against the paper's targets by the calibration's rule.
# `snakemake --cores 2 --configfile=configs/overshoot_screen.yaml calibration`
# Cost, set before the runs: 3 seeds x 4 scenes x 3 candidates = 36 releases, 9 of them kept
# (inputs/runs/slab_coarse_wide_E5M_s8), 27 to release at ~450 CPU s: ~3.4 CPU-hours.
# (The study section is required; its seed is one the screen does not release, since a study's
# first seed keeps snapshots and would release a kept run again.)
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
  scenes: [single_x0_0cm, single_x0_11.25cm, twins, single_x0_4cm]
  seeds: [1, 2, 3]
  candidates:
    - {model: slab_coarse_wide_E5M_s8}
    # the intruder as the paper's DEM built it (a lattice of 1 mm spheres filling pi/6 of it)
    - {model: slab_coarse_wide_E5M_s8_m0p5}
    # the plates' and walls' hold on the bed (the 25 cm cell's sensitivity: hypersensitive)
    - {model: slab_coarse_wide_E5M_s8_wmu0p8}
  chosen: slab_coarse_wide_E5M_s8
