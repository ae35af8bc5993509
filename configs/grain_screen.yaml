# The grain size's screen (standalone; docs/calibration.md, "The grain size"): the main job's rung
# with grains 0.75x the reference's (slab_fine_wide_E5M_s8_m0p5_kernel, radius 1.5-4.875 mm, 1.5x
# the paper's DEM's), on a bed of its own, against the main job's rung at its ten committed seeds
# (unpaired: a finer bed cannot be the reference's), judged against the paper's targets by the
# calibration's rule.
# `snakemake --cores 2 --configfile=configs/grain_screen.yaml calibration`, then
# `publish_calibration` (studies/calibration/grain_screen/)
# Cost, set before the runs: per seed one bed (~2.4x the reference's grains at a 0.75x step,
# relaxed at 5 MPa: ~1 000-1 500 CPU s) and the three scenes of the misses and of the push's scale
# (Single(0), Single(4 cm), twins), ~830 CPU s each (3.2x the main job's ~260): ~4 000 CPU s a
# seed, two seeds (the two beds side by side on the two cores): ~8 000 CPU s.
# The rule, fixed before the runs: the grain size is a candidate cause of the push when the two
# seeds' mean of Single(4 cm)'s dx lies beyond the base's band (its ten seeds' mean -+ their std)
# toward ~1 cm; of the clock when that of the twins' settle time or of the sink race (CMTwin -
# Single(4 cm) depth at 0.2 s) lies beyond the base's band toward the paper.  A candidate cause
# then gets the seeds that decide; a mean inside the band excludes nothing at two seeds and is
# reported as such.  The committed 1.5x coarser rung pushed Single(4 cm) 2.1x as far as its
# base: the direction is expected, its size is the question.  The screen chooses nothing (`chosen` is the base).
# (The study section is required; its seed is one the screen does not release, since a study's
# first seed keeps snapshots and would release a committed run again.)
seeds: [11]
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
  label: grain_screen  # its own folder: results/ and studies/calibration/grain_screen/
  scenes: [single_x0_0cm, single_x0_11.25cm, twins, single_x0_4cm]
  seeds: 10
  candidates:
    - {model: slab_coarse_wide_E5M_s8_m0p5_kernel}
    - {model: slab_fine_wide_E5M_s8_m0p5_kernel, seeds: [1, 2],
       scenes: [single_x0_0cm, twins, single_x0_4cm]}
  chosen: slab_coarse_wide_E5M_s8_m0p5_kernel
