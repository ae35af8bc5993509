# The overshoot's screen, second stage (standalone; docs/calibration.md, "The overshoot"): the
# half mass of the first stage with each lever the twins' settling may need, each paired with the
# half-mass rung on the reference's beds, judged against the paper's targets by the calibration's
# rule.  `snakemake --cores 2 --configfile=configs/overshoot_screen2.yaml calibration`, then
# `publish_calibration` (studies/calibration/overshoot_screen2/)
# Cost, set before the runs: 4 scenes x 3 seeds x 2 candidates = 24 releases at ~450 CPU s
# (~3 CPU-hours); the half-mass rung's 12 runs are the first stage's (committed).
# Added 2026-12-24 before its runs: a head-on restitution of 0.7 (the sink is a speed-limited
# drag, docs/calibration.md), on the twins only, the settle time's scene: 3 releases at ~500 CPU s;
# its other scenes only if it moves the settle time toward the paper.
# Cut 2026-12-24, said plainly: the rolling and grain-friction candidates stop at the twins and
# Single(4 cm), 3 seeds each (12 of their 24 releases; ~5 000 CPU s not spent).  The stage asks
# for the settling, which those two scenes carry; on them rolling 0.1 already turns CMTwin's Δx,
# which the base meets, to disagree (the screen's rule then rejects the lever whatever the other
# scenes say), and grain friction 0.8 lengthens the settling in all three seeds (paired).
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
  label: overshoot_screen2  # its own folder: results/ and studies/calibration/overshoot_screen2/
  scenes: [single_x0_0cm, single_x0_11.25cm, twins, single_x0_4cm]
  seeds: [1, 2, 3]
  candidates:
    - {model: slab_coarse_wide_E5M_s8_m0p5}
    # rolling resistance: the beads are not perfect spheres
    - {model: slab_coarse_wide_E5M_s8_m0p5_roll0p1, scenes: [twins, single_x0_4cm],
       paired_with: slab_coarse_wide_E5M_s8_m0p5}
    # grain friction 0.8: moved the 25 cm cell's depths into the band (studies/sensitivity)
    - {model: slab_coarse_wide_E5M_s8_m0p5_mu0p8, scenes: [twins, single_x0_4cm],
       paired_with: slab_coarse_wide_E5M_s8_m0p5}
    # collisions that rebound at 0.7 (the reference's: 0.235): the drag's speed dependence
    - {model: slab_coarse_wide_E5M_s8_m0p5_e07, scenes: [twins],
       paired_with: slab_coarse_wide_E5M_s8_m0p5}
  chosen: slab_coarse_wide_E5M_s8_m0p5
