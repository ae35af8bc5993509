# The overshoot's leading candidate confirmed at the reference's numerics (standalone;
# docs/calibration.md, "The overshoot"): the half mass at E = 50 MPa and 12 steps per contact on
# the reference's beds, paired per seed with the reference; and the fast rung at the half mass
# paired with it (does the rung still reproduce the reference when the intruder is lighter?).
# `snakemake --cores 2 --configfile=configs/half_mass_reference.yaml calibration`, then
# `publish_calibration` (studies/calibration/half_mass_reference/)
# Cost, set before the runs: 4 scenes x 3 seeds of slab_coarse_wide_m0p5 = 12 releases at
# ~1 170 CPU s (~3.9 CPU-hours); the reference's seeds 1 and 3 and the half-mass rung's seeds 1-3
# are committed (inputs/runs).  Measured beside three other runs on two cores, a release took
# ~1 700 CPU s: the first stage is the two scenes that carry the overshoot's magnitudes
# (Single(0)'s and CMTwin's, the settling, the rotations: 6 releases, ~2.8 CPU-hours).  Second
# stage (2026-12-24): Single(4 cm) (the ratio) and Single(11.25 cm), seeds 1-3, 6 releases at
# ~1 300 CPU s two at a time (~2.2 CPU-hours).
# (The study section is required; its seed is one the study does not release, since a study's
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
  label: half_mass_reference  # its own folder: results/ and studies/calibration/half_mass_reference/
  scenes: [single_x0_0cm, single_x0_11.25cm, twins, single_x0_4cm]
  seeds: [1, 2, 3]
  candidates:
    # the reference at the seeds whose four runs are committed (its seed 2 lives only in the
    # ladder's dataset)
    - {model: slab_coarse_wide, seeds: [1, 3]}
    - {model: slab_coarse_wide_m0p5, paired_with: slab_coarse_wide}
    # the fast rung at the half mass (the first screen's runs): its numerics against the reference's
    - {model: slab_coarse_wide_E5M_s8_m0p5, paired_with: slab_coarse_wide_m0p5}
  chosen: slab_coarse_wide_m0p5
