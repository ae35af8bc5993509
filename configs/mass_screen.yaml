# The 3D overshoot's screen (standalone): one knob at a time around the whole cell's fastest
# rung, on the reference's kept beds, paired per seed (docs/calibration.md, "The overshoot").
# `snakemake --cores 2 --configfile configs/mass_screen.yaml sensitivity`
# Cost, set before the runs: 3 seeds x 4 scenes x 3 points = 36 releases, 9 of them kept
# (inputs/runs/slab_coarse_wide_E5M_s8), 27 to release at ~450 CPU s: ~3.4 CPU-hours.
# (the study section is required; this file's target is the sensitivity study alone)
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
sensitivity:
  base_model: slab_coarse_wide_E5M_s8
  scenes: [single_x0_0cm, twins, single_x0_4cm, single_x0_11.25cm]
  seeds: [1, 2, 3]
  knobs:
    # the intruder as the paper's DEM built it (a lattice of 1 mm spheres filling pi/6 of it)
    - {key: shell.mass_factor, values: [0.5]}
    # the plates' and walls' hold on the bed (the 25 cm cell's sensitivity: hypersensitive)
    - {key: contact.wall_friction, values: [0.8]}
