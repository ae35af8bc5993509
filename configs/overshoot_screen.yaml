# The 3D overshoot's screen (standalone; docs/calibration.md, "The overshoot"): one lever at a
# time on the whole cell's fastest rung, each on the reference's committed beds (paired per seed with
# the rung), judged against the paper's targets by the calibration's rule.
# `snakemake --cores 2 --configfile=configs/overshoot_screen.yaml calibration`, then
# `publish_calibration` (studies/calibration/overshoot_screen/)
# Cost, set before the runs: 4 scenes x (3 seeds x 3 candidates + the reference's 2) = 44
# runs, 17 of them committed (inputs/runs/: the reference's 8, the rung's 9), 27 to release at
# ~450 CPU s: ~3.4 CPU-hours.
# (The study section is required; its seed is one the screen does not release, since a study's
# first seed keeps snapshots and would release a committed run again.)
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
  label: overshoot_screen  # its own folder: results/ and studies/calibration/overshoot_screen/
  scenes: [single_x0_0cm, single_x0_11.25cm, twins, single_x0_4cm]
  seeds: [1, 2, 3]
  candidates:
    # the reference at its own numerics, at the seeds whose four runs are kept (inputs/runs:
    # nothing to release; its seed 2 lives only in the ladder's dataset)
    - {model: slab_coarse_wide, seeds: [1, 3]}
    - {model: slab_coarse_wide_E5M_s8, paired_with: slab_coarse_wide}
    # the intruder as the paper's DEM built it (a lattice of 1 mm spheres filling pi/6 of it)
    - {model: slab_coarse_wide_E5M_s8_m0p5, paired_with: slab_coarse_wide_E5M_s8}
    # the plates' and walls' hold on the bed (the 25 cm cell's sensitivity: hypersensitive)
    - {model: slab_coarse_wide_E5M_s8_wmu0p8, paired_with: slab_coarse_wide_E5M_s8}
  chosen: slab_coarse_wide_E5M_s8
