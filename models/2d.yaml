# 2D disks: the default family (intruders.models, docs/models.md).
# A model is data: keys and units in docs/configuration.md; a model may `extends:` another.

2d:
  description: >-
    2D disks in the paper's 47.5 cm cell filled to 25 cm, E = 50 MPa, 4 us steps, rolling
    resistance 1.0, released in a cell cut 17.5 cm beyond the scene (the base of the 2D
    family)
  dimension: 2
  time_step_s: 4.0e-6
  container: {width_m: 0.475, height_m: 0.60, thickness_m: 0.053}
  bed:
    fill_height_m: 0.25
    radius_min_m: 0.001
    radius_max_m: 0.00325
    density_kg_m3: 14.0
    batch_settle_s: 0.2
  # rolling resistance stands for the plates and grain shapes that keep 3D grains from rolling
  # freely; without it the 2D intruder sank 30 cm to the floor (see docs/physics.md)
  contact: {youngs_modulus_Pa: 5.0e+7, poisson_ratio: 0.2857142857, restitution: 0.1,
            friction: 0.5, wall_friction: 0.5, rolling_friction: 1.0,
            rolling_stiffness_N_m: 1.0e+4, rolling_damping_N_s_m: 0.0}
  relax: {chunk_s: 0.05, rest_rms_speed_m_s: 2.0e-3, max_chunks: 40}
  # at rest (after 0.2 s; intruders.simulate.rest) or at 0.625 s (the paper's last snapshot is 0.620 s);
  # the cell cut 17.5 cm beyond the scene's farthest intruder; the bottom reached within one
  # largest grain diameter (6.5 mm) of the floor (the 4x drop does, as in the paper)
  release: {t_max_s: 0.625, sample_interval_s: 1.0e-3, stop_at_rest: true, t_min_s: 0.2,
            cut_beyond_m: 0.175, bottom_gap_m: 0.0065}

2d_full:
  description: >-
    2d's beds and numerics with the calibrated contacts (friction 0.8, rolling 2.0),
    released in the whole 47.5 cm cell
  extends: 2d
  bed_from: 2d
  contact: {friction: 0.8, rolling_friction: 2.0}
  release: {cut_beyond_m: null}

2d_stiff:
  description: "2d_full with 10x stiffer contacts (E = 0.5 GPa) at 12 steps per Hertz contact (1.6 us)"
  extends: 2d_full
  bed_from: 2d
  contact: {youngs_modulus_Pa: 5.0e+8}
  steps_per_contact: 12

2d_ref:
  description: >-
    the former 2D reference: 2d's beds, E = 0.5 GPa, 20 steps per contact (0.97 us), whole
    cell, 0.5 s
  extends: 2d
  bed_from: 2d
  contact: {youngs_modulus_Pa: 5.0e+8}
  steps_per_contact: 20
  release: {t_max_s: 0.5, cut_beyond_m: null}

2d_ref_roll2:
  description: "calibration candidate: 2d_ref with rolling resistance 2.0"
  extends: 2d_ref
  bed_from: 2d
  contact: {rolling_friction: 2.0}

2d_ref_roll2_mu0p8:
  description: "the calibrated 2D reference: 2d_ref with rolling resistance 2.0 and grain friction 0.8"
  extends: 2d_ref_roll2
  bed_from: 2d
  contact: {friction: 0.8}

2d_coarse_beds:
  description: "beds for 2d_coarse_grains: 2d with grains twice as large (radius 2-6.5 mm)"
  extends: 2d
  bed: {radius_min_m: 0.002, radius_max_m: 0.0065}
  steps_per_contact: 12

2d_coarse_grains:
  description: >-
    the default physics with grains twice as large (4x fewer) in the whole cell: the
    cheapest whole-cell 2D rung
  extends: 2d_full
  bed_from: 2d_coarse_beds
  bed: {radius_min_m: 0.002, radius_max_m: 0.0065}
  steps_per_contact: 12

# the paper's depth: its 1e5 grains fill ~31 cm of the 47.5 x 5.3 cm cell; the container is 10 cm
# taller than 2d's so that the vertical quartet's top intruder (22.5 cm above the surface) fits
2d_deep:
  description: "beds for the main job: 2d's grains filled to the paper's ~31 cm, in a 70 cm tall cell"
  extends: 2d
  container: {height_m: 0.70}
  bed: {fill_height_m: 0.31}

2d_stiff_deep:
  description: >-
    the main job's model: 2d_stiff (the ladder's numerics: E = 0.5 GPa, 12 steps per
    contact, calibrated contacts, whole cell) on beds of the paper's depth (2d_deep)
  extends: 2d_stiff
  bed_from: 2d_deep
  container: {height_m: 0.70}
  bed: {fill_height_m: 0.31}

2d_full_deep:
  description: >-
    the one-hour alternative to the main job: 2d_full (E = 50 MPa, 4 us steps) on the paper's
    depth (2d_deep); the ladder measured its numerics erring beyond the tolerance
  extends: 2d_full
  bed_from: 2d_deep
  container: {height_m: 0.70}
  bed: {fill_height_m: 0.31}
