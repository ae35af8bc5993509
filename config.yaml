# The default study: what `snakemake --cores 2` runs.  Scenarios are data: add models and scenes
# here, no code changes needed.  Units are SI; every key is checked against
# workflow/schemas/config.schema.yaml and by intruders.config before any job starts.

seeds: 3            # an integer N means seeds 1..N; or a list, e.g. [3, 7]

study:
  models: [2d]
  scenes: [single, twins, rigid_twin, quartet_horizontal, quartet_vertical, drop_1x, drop_4x]

models:
  # 2D disks in the paper's cell (47.5 cm wide).  Mass convention, contact law and other physics
  # choices: src/intruders/models.py and docs/physics.md.
  2d:
    dimension: 2
    time_step_s: 2.0e-6
    container: {width_m: 0.475, height_m: 0.60, thickness_m: 0.053}
    bed:
      fill_height_m: 0.30
      radius_min_m: 0.001
      radius_max_m: 0.00325
      density_kg_m3: 14.0
    contact: {youngs_modulus_Pa: 5.0e+7, poisson_ratio: 0.2857142857, restitution: 0.1,
              friction: 0.5, wall_friction: 0.5}
    relax: {chunk_s: 0.05, rest_rms_speed_m_s: 2.0e-3, max_chunks: 40}
    release: {t_max_s: 0.8, sample_interval_s: 1.0e-3, stop_at_rest: true,
              rest_speed_m_s: 2.0e-3, rest_hold_s: 0.05, t_min_s: 0.2}

  # The paper's cell cut to 25 cm: fewer grains, for scenes near the wall (truncation is a model
  # option; its cost and error belong on the model ladder).
  2d_narrow:
    extends: 2d
    container: {width_m: 0.25}

  # Base of the stability sweep: the paper's grains in a 25 cm wide, 20 cm deep cell.
  2d_sweep:
    extends: 2d
    container: {width_m: 0.25}
    bed: {fill_height_m: 0.20}

# Stability study (`snakemake --cores 2 stability`): the scene released at every (E, k) point,
# with the step dt = t_c / k set from the Hertz contact time t_c of the smallest grains.
stability:
  base_model: 2d_sweep
  scene: twins
  seeds: [1, 2]
  youngs_modulus_Pa: [5.0e+6, 5.0e+7, 5.0e+8]
  steps_per_contact: [40, 20, 10, 5, 3, 2]
  t_max_s: 0.2

scenes:
  single:                     # x0 sweep: one scene per value, named single_x0_<x0>cm
    kind: single
    x0_m: [0.0, 0.02, 0.04, 0.075, 0.1125]
  twins:                      # NearTwin touching the wall, FarTwin touching NearTwin
    kind: row
    count: 2
    x0_m: 0.0
    labels: [NearTwin, FarTwin]
  rigid_twin:                 # the twins glued into one rigid body (explicit mass and inertia)
    kind: row
    count: 2
    x0_m: 0.0
    rigid: true
    labels: [NearRTwin, FarRTwin]
  quartet_horizontal:         # x0 = 0, 7.5, 15, 22.5 cm at the surface
    kind: row
    count: 4
    x0_m: 0.0
    labels: [H1, H2, H3, H4]
  quartet_vertical:           # a touching column at the wall, heights 0, 7.5, 15, 22.5 cm
    kind: column
    count: 4
    x0_m: 0.0
    labels: [V1, V2, V3, V4]
  drop_1x:                    # single dropped from 11.25 cm (the vertical quartet's CM height)
    kind: single
    x0_m: 0.0
    height_m: 0.1125
    labels: [Drop1x]
  drop_4x:                    # the same with 4x the intruder density
    kind: single
    x0_m: 0.0
    height_m: 0.1125
    density_factor: 4.0
    labels: [Drop4x]
