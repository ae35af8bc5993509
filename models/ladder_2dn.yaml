# The ladder's 25 cm cell: one knob changed per rung from 2dn (docs/models.md).
# A model is data: keys and units in docs/configuration.md; a model may `extends:` another.

2dn:
  description: "the ladder's 2D base: 2d physics in a 25 cm wide cell, 2 us steps, 0.5 s, no cut"
  extends: 2d
  time_step_s: 2.0e-6
  container: {width_m: 0.25}
  release: {t_max_s: 0.5, cut_beyond_m: null, bottom_gap_m: null}

2dn_step12:
  description: "2dn at 2d's step (4 us, 12 steps per contact)"
  extends: 2dn
  bed_from: 2dn
  time_step_s: 4.0e-6

2dn_ref:
  description: "2dn with E = 0.5 GPa and 20 steps per contact (the first ladder reference)"
  extends: 2dn
  bed_from: 2dn
  contact: {youngs_modulus_Pa: 5.0e+8}
  steps_per_contact: 20

2dn_soft:
  description: "2dn with 10x softer contacts (E = 5 MPa), 20 steps per contact"
  extends: 2dn
  bed_from: 2dn
  contact: {youngs_modulus_Pa: 5.0e+6}
  steps_per_contact: 20

2dn_coarse_step:
  description: "2dn at 8 steps per contact (beyond the soft bound, inside the hard one)"
  extends: 2dn
  bed_from: 2dn
  steps_per_contact: 8

2dn_truncated:
  description: "2dn in a cell cut to 18 cm"
  extends: 2dn
  container: {width_m: 0.18}

2dn_coarse_grains:
  description: "2dn with grains twice as large (radius 2-6.5 mm)"
  extends: 2dn
  bed: {radius_min_m: 0.002, radius_max_m: 0.0065}
  steps_per_contact: 20
