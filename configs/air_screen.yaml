# The interstitial air's screen (standalone; docs/calibration.md, "The air"): still air's drag
# on every grain (release.air_drag_Pa_s at Ergun's viscous coefficient for porosity 0.4, an upper
# bound on the air's effect) on the main job's rung, paired per seed with it on the reference's
# beds, judged against the paper's targets by the calibration's rule.
# `snakemake --cores 2 --configfile=configs/air_screen.yaml calibration`, then
# `publish_calibration` (studies/calibration/air_screen/)
# Cost, set before the runs: the air on the two scenes of the misses (twins: the clock;
# Single(4 cm): the wall's reach) x 3 seeds = 6 releases at ~270 CPU s (~1 600 CPU s); the base's
# 12 runs (4 scenes x seeds 1-3) are the main job's, committed.
# The rule, fixed before the runs: the air is a candidate cause of the clock when, paired with
# the base, it changes the twins' settle time or the sink race (CMTwin - Single(4 cm) depth at
# 0.2 s) toward the paper; of the push when it changes Single(4 cm)'s dx toward ~1 cm (the band:
# +- the base's seed std); and with it no target the base meets turns to disagree.  The screen
# chooses nothing (`chosen` is the base).
# (The study section is required; its seed is one the screen does not release, since a study's
# first seed keeps snapshots and would release a committed run again.)
seeds: [6]
study:
  models: [slab_coarse_wide_E5M_s8_m0p5_kernel]
  scenes: [twins]
model_files: [models/2d.yaml, models/ladder_2dn.yaml, models/slab.yaml]
scenes:
  single:
    {kind: single, x0_m: [0.0, 0.04, 0.1125]}
  twins:
    {kind: row, count: 2, x0_m: 0.0, labels: [NearTwin, FarTwin]}
calibration:
  label: air_screen  # its own folder: results/ and studies/calibration/air_screen/
  scenes: [single_x0_0cm, single_x0_11.25cm, twins, single_x0_4cm]
  seeds: [1, 2, 3]
  candidates:
    - {model: slab_coarse_wide_E5M_s8_m0p5_kernel}
    - {model: slab_coarse_wide_E5M_s8_m0p5_kernel_air, scenes: [twins, single_x0_4cm],
       paired_with: slab_coarse_wide_E5M_s8_m0p5_kernel}
  chosen: slab_coarse_wide_E5M_s8_m0p5_kernel
