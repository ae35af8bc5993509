# The default study: what `snakemake --cores 2` runs.  SI units; every key is checked before any
# job starts; each key's unit, default and meaning: docs/configuration.md; why: docs/models.md.

seeds: 10                 # the paper's ten repetitions; N means seeds 1..N, or a list, e.g. [3, 7];
                          # `--config seeds=3`: the quick run for a changed model
study:                    # the models and scenes of the default study
  models: [slab_coarse_wide_E5M_s8_m0p5_kernel]
  scenes: [single, twins, rigid_twin, quartet_horizontal, quartet_vertical, drop_1x, drop_4x]

# the model catalogue: each file maps model names to models (a model may `extends:` another)
model_files: [models/2d.yaml, models/ladder_2dn.yaml, models/slab.yaml]
scenes:                   # what is released; add your own here, no code needed
  single:                 # x0 sweep: one scene per value, named single_x0_<x0>cm
    {kind: single, x0_m: [0.0, 0.02, 0.04, 0.075, 0.1125]}
  twins:                  # NearTwin touching the wall, FarTwin touching NearTwin
    {kind: row, count: 2, x0_m: 0.0, labels: [NearTwin, FarTwin]}
  rigid_twin:             # the twins glued into one rigid body
    {kind: row, count: 2, x0_m: 0.0, rigid: true, labels: [NearRTwin, FarRTwin]}
  quartet_horizontal:     # x0 = 0, 7.5, 15, 22.5 cm at the surface
    {kind: row, count: 4, x0_m: 0.0, labels: [H1, H2, H3, H4]}
  quartet_vertical:       # a touching column at the wall, heights 0, 7.5, 15, 22.5 cm
    {kind: column, count: 4, x0_m: 0.0, labels: [V1, V2, V3, V4]}
  drop_1x:                # dropped from 11.25 cm (the vertical quartet's centre height)
    {kind: single, x0_m: 0.0, height_m: 0.1125, labels: [Drop1x]}
  drop_4x:                # the same with 4x the intruder density, on stiff contacts
    {kind: single, x0_m: 0.0, height_m: 0.1125, density_factor: 4.0, labels: [Drop4x]}

# committed datasets of costly runs (inputs/README.md): each run stands in for its release while
# its hash is the current model's
committed_datasets:
  slab_coarse_wide: inputs/ladder/slab_coarse_wide_dataset.nc
  slab_coarse: inputs/ladder/slab_coarse_dataset.nc
  2d_stiff_deep: inputs/ladder/2d_stiff_deep_dataset.nc
  slab_coarse_step24: inputs/ladder/slab_coarse_step24_dataset.nc
  slab_coarse_E500M: inputs/ladder/slab_coarse_E500M_dataset.nc
  slab_coarse_shell6: inputs/ladder/slab_coarse_shell6_dataset.nc
  slab_coarse_wide_E5M_s8: inputs/ladder/slab_coarse_wide_E5M_s8_dataset.nc
  slab_coarser_wide_E5M_s8: inputs/ladder/slab_coarser_wide_E5M_s8_dataset.nc
  slab_coarse_wide_m0p5: inputs/ladder/slab_coarse_wide_m0p5_dataset.nc
  slab_coarse_wide_E5M_s8_m0p5: inputs/ladder/slab_coarse_wide_E5M_s8_m0p5_dataset.nc
  slab_coarse_wide_E2M_s8_m0p5: inputs/ladder/slab_coarse_wide_E2M_s8_m0p5_dataset.nc
  slab_coarse_wide_E1M_s8_m0p5: inputs/ladder/slab_coarse_wide_E1M_s8_m0p5_dataset.nc
  slab_coarse_wide_E5M_s8_m0p5_kernel: inputs/ladder/slab_coarse_wide_E5M_s8_m0p5_kernel_dataset.nc
  slab_coarse_wide_E5M_s8_m0p5_kernel_far: inputs/ladder/slab_coarse_wide_E5M_s8_m0p5_kernel_far_dataset.nc
  slab_coarse_wide_E1M_s8_m0p5_kernel: inputs/ladder/slab_coarse_wide_E1M_s8_m0p5_kernel_dataset.nc

# `snakemake --cores 2 ladder`: each rung's cost against its error from the reference (the
# calibration's chosen model); rungs on other beds are compared with it unpaired
ladder:
  reference: slab_coarse_wide_m0p5
  models: [slab_coarse, 2d_stiff_deep, slab_coarse_step24, slab_coarse_E500M,
           slab_coarse_shell6,
           # the whole cell's rungs on the reference's beds (paired; docs/models.md); the
           # experiment's mass with its fast numerics, measured against it
           slab_coarse_wide_E5M_s8_m0p5, slab_coarse_wide, slab_coarse_wide_E5M_s8,
           slab_coarser_wide_E5M_s8,  # grains 1.5x as large, its own beds (unpaired)
           slab_coarse_wide_E2M_s8_m0p5, slab_coarse_wide_E1M_s8_m0p5,  # the frontier
           slab_coarse_wide_E5M_s8_m0p5_kernel,  # the main job's rung on the compiled kernel
           slab_coarse_wide_E5M_s8_m0p5_kernel_far,  # and with the grains far away frozen
           slab_coarse_wide_E1M_s8_m0p5_kernel]  # the 1 MPa rung on the kernel
  scenes: [twins, single_x0_0cm, single_x0_4cm]
  seeds: [1, 2]           # every rung's; model_seeds: {rung: N or a list} gives one its own
  model_seeds: {slab_coarse: 6, slab_coarse_wide: 6, 2d_stiff_deep: 3, slab_coarse_step24: 3,
                slab_coarse_E500M: 3, slab_coarse_shell6: 3, slab_coarse_wide_E5M_s8: 6,
                slab_coarser_wide_E5M_s8: 3,
                # a rung is compared with the reference on the seeds both have
                slab_coarse_wide_m0p5: 10, slab_coarse_wide_E5M_s8_m0p5: 6,
                slab_coarse_wide_E2M_s8_m0p5: 6, slab_coarse_wide_E1M_s8_m0p5: 6,
                slab_coarse_wide_E5M_s8_m0p5_kernel: 10, slab_coarse_wide_E5M_s8_m0p5_kernel_far: 3,
                slab_coarse_wide_E1M_s8_m0p5_kernel: 10}
  # rungs with one numerical knob changed, paired with the rung whose beds they share
  convergence: [slab_coarse_step24, slab_coarse_E500M]
  default_tolerance: 0.2  # nRMSE a cheaper rung may err by (the two-seed noise floor, rounded)

# `snakemake --cores 2 stability`: the scene at every (E, steps per Hertz contact) point
stability:
  base_model: 2dn
  scene: twins
  seeds: [1, 2]
  youngs_modulus_Pa: [5.0e+6, 5.0e+7, 5.0e+8]
  steps_per_contact: [20, 10, 5, 3, 2]
  t_max_s: 0.15
  also:                   # the cheapest 3D rung at its own stiffness, down to the paper's 3.5
    - {base_model: slab_coarse, youngs_modulus_Pa: [5.0e+7], steps_per_contact: [12, 8, 5, 3.5, 2]}

# `snakemake --cores 2 sensitivity`: one knob at a time around base_model, on its beds (paired)
sensitivity:
  base_model: slab_coarse
  scenes: [single_x0_0cm, single_x0_11.25cm]
  seeds: [1, 2, 3]
  knobs:
    - {key: contact.friction, values: [0.8]}       # grain friction: the 2D calibration's step
    - {key: contact.wall_friction, values: [0.2]}  # the plates' and walls' hold on the bed

# `snakemake --cores 2 calibration`: candidate references against the paper's numbers (each
# candidate at its own seeds where given)
calibration:
  scenes: [single_x0_0cm, single_x0_11.25cm, twins, single_x0_4cm]
  seeds: 6
  candidates:               # those whose runs are kept (inputs/)
    - {model: slab_coarse}
    - {model: slab_coarse_wide}
    - {model: slab_coarse_wide_m0p5, seeds: 10, paired_with: slab_coarse_wide}  # half the mass
    - {model: slab_coarse_wide_mu0p8, seeds: [1, 3], paired_with: slab_coarse_wide}
  chosen: slab_coarse_wide_m0p5

# `snakemake --cores 2 slab`: 3D slab rungs beside the committed 2D reference and the paper;
# a rung on another's beds is compared with it seed by seed (`against`, default the first rung)
slab_study:
  scenes: [twins, single_x0_4cm, single_x0_0cm, single_x0_11.25cm]
  models: {slab_coarse: 6,
           # the slab's own checks: the whole cell (its own beds: unpaired), half the step, 10x E
           slab_coarse_wide: {seeds: 6, against: slab_coarse},
           # the reference: the paper's claims are checked on it
           slab_coarse_wide_m0p5: {seeds: 10, against: slab_coarse_wide},
           # grain friction 0.8 in the whole cell (paired)
           slab_coarse_wide_mu0p8: {seeds: [1, 3], against: slab_coarse_wide},
           slab_coarse_step24: {seeds: 3, scenes: [twins, single_x0_4cm, single_x0_0cm]},
           slab_coarse_E500M: {seeds: 3, scenes: [twins, single_x0_4cm, single_x0_0cm]},
           # a 4x coarser clump (the intruder's surface; a speed lever)
           slab_coarse_shell6: {seeds: 3, scenes: [twins, single_x0_4cm, single_x0_0cm]},
           # the paper's grains (radius 1-3.25 mm)
           slab: {seeds: [1, 2], scenes: [single_x0_0cm], against: slab_coarse}}
  # the 2D side: the former main job's model, from its archived study (clean, 3 seeds)
  reference_2d: {model: 2d_stiff_deep,
                 dataset: studies/archive/default_2d_stiff_deep_2026-12-16/2d_stiff_deep/dataset.nc}
