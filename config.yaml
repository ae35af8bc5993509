# The default study: what `snakemake --cores 2` runs.  Scenarios are data: add models and scenes
# here, no code changes needed.  Units are SI; every key is checked against
# workflow/schemas/config.schema.yaml and by intruders.config before any job starts.

seeds: 3            # an integer N means seeds 1..N; or a list, e.g. [3, 7]

study:
  models: [2d_stiff]  # the ladder's pick at its default tolerance (tests/test_ladder.py checks it)
  scenes: [single, twins, rigid_twin, quartet_horizontal, quartet_vertical, drop_1x, drop_4x]

models:
  # 2D disks poured in the paper's cell (47.5 cm wide), filled to 25 cm, released in a cell cut
  # 17.5 cm beyond the scene's farthest intruder: the former default (studies/default/2d), half
  # the cost of the whole cell, but the cut holds intruders up (the ladder: nRMSE 0.37).
  # Mass convention, contact law and other physics choices: src/intruders/models.py and
  # docs/physics.md.  The step, 4 us, is 12 steps per Hertz contact of the smallest grains: past
  # the a-priori soft bound (20, recorded as `warn`), inside the stable region the stability
  # sweep measured (all runs ok at 10), and the ladder's rung 2dn_step12 measures its error.
  2d:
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
    # at rest (after 0.2 s): every intruder within 0.5 mm of where it is, centre and rim, over
    # the last 0.1 s (the defaults; intruders.rest).  0.625 s covers the paper's last snapshot (0.620 s).  The cell is cut 17.5 cm beyond the
    # scene's farthest intruder (the 25 cm ladder cell for a single at the wall): only the
    # horizontal quartet needs the whole 47.5 cm.  An intruder whose lowest point comes within one
    # largest grain diameter (6.5 mm) of the floor has reached the bottom (the 4x drop does, as
    # in the paper): the run stops there, ok.
    release: {t_max_s: 0.625, sample_interval_s: 1.0e-3, stop_at_rest: true, t_min_s: 0.2,
              cut_beyond_m: 0.175, bottom_gap_m: 0.0065}

  # The default: the calibrated physics (grain friction 0.8, rolling resistance 2.0: see
  # `calibration`) at the cheap numerics of `2d` (E = 50 MPa, 12 steps per contact), released in
  # the paper's whole 47.5 cm cell on 2d's beds.  The ladder picks it against the calibrated reference
  # (studies/ladder/speed_accuracy.md).  The cut cell of `2d` errs by 0.37 (the far wall 17.5 cm
  # beyond the intruder holds it up: it sank 11 cm instead of 18 at x0 = 0).
  2d_full:
    extends: 2d
    bed_from: 2d
    contact: {friction: 0.8, rolling_friction: 2.0}
    release: {cut_beyond_m: null}

  # The calibrated physics with 10x stiffer contacts (E = 0.5 GPa, as the calibrated reference),
  # on the same beds, still 12 steps per contact (1.6 us).  At the calibrated friction the
  # stiffness matters: at 50 MPa (2d_full) the single at x0 = 0 sank 10.7 cm, at 0.5 GPa 16.0
  # (the ladder: 2d_full errs by 0.34).  The 4x-dense drop needs it anyway: its weight squeezed
  # grains beyond 25 % of their radius at E = 50 MPa in every seed.
  2d_stiff:
    extends: 2d_full
    bed_from: 2d
    contact: {youngs_modulus_Pa: 5.0e+8}
    steps_per_contact: 12

  # The reference of the ladder: the default's beds and physics, the most faithful 2D numerics
  # affordable here: 10x stiffer contacts (E = 0.5 GPa, nearer the paper's 5 GPa), 20 steps per
  # Hertz contact of the smallest grains (0.97 us) and the paper's whole 47.5 cm cell (no cut:
  # the far wall's distance changed how deep the twins sank in the 25 cm cell), for 0.5 s.
  2d_ref:
    extends: 2d
    bed_from: 2d
    contact: {youngs_modulus_Pa: 5.0e+8}
    steps_per_contact: 20
    release: {t_max_s: 0.5, cut_beyond_m: null}

  # Calibration candidates (the fidelity issue; `snakemake --cores 2 calibration`,
  # docs/calibration.md): the reference's numerics (2d_ref) with the contact parameters the
  # paper does not pin down changed.  2d_ref itself overshoots the depth (-22.4 cm at x0 = 0
  # against the paper's -14).  Same beds (poured with 2d's contacts): only the release sees the
  # new values.  First the rolling resistance, the 2D stand-in for the plates and the grains'
  # shapes, which the paper gives no value for (in the cut cell 1.0 -> 2.0 sank the single at
  # x0 = 0 a third less).
  2d_ref_roll2:
    extends: 2d_ref
    bed_from: 2d
    contact: {rolling_friction: 2.0}
  # THE CALIBRATED REFERENCE (calibration.chosen, ladder.reference), knob by knob (SI):
  #  - grains: radii uniform 1-3.25 mm, 14 kg/m^3 (the paper's DEM; the experiment's beads),
  #    poured into the paper's 47.5 x 60 cm cell to 25 cm (2d's beds, seeds 1-2);
  #  - 2D mass convention: a disk weighs its slice of the 5.3 cm cell at the paper's 3D packing
  #    0.65 over an assumed 2D packing 0.84 (the beds reach 0.78: the bed weighs 7 % light;
  #    the sensitivity study's bed.packing_fraction_2d point measures what that does);
  #  - E = 0.5 GPa (the paper's 5 GPa needs a 10x finer step than affordable here; 0.5 GPa sinks
  #    the single 4.6 cm deeper than 50 MPa, so stiffness is part of the reference's fidelity),
  #    Poisson 2/7, restitution 0.1 (the paper's);
  #  - 20 steps per Hertz contact of the smallest grains (0.97 us): the stability study's safe
  #    side (runs fail at 5 and drift 2-6 % at 10);
  #  - whole 47.5 cm cell at release (the cut cell held intruders up by ~40 %);
  #  - grain-grain and grain-intruder friction 0.8 (the paper's DEM: 0.5): with 0.5 the single at
  #    x0 = 0 sank 20.5-23.5 cm against the paper's 14; the sensitivity study ranks friction the
  #    strongest knob, and expanded-polystyrene friction is not measured by the paper;
  #  - rolling resistance 2.0 (stiffness 1e4 N/m): the 2D stand-in for the plates and grain
  #    shapes; 1.0 -> 2.0 alone sank the single only 9 % less (20.5 against 22.4 cm): rolling
  #    saturates once grains stop rolling, and the bed then yields by sliding;
  #  - wall friction 0.5 (the paper's mu), intruder-wall included;
  #  - 0.5 s of release (the motion ends by 0.4-0.5 s in the paper).
  2d_ref_roll2_mu0p8:
    extends: 2d_ref_roll2
    bed_from: 2d
    contact: {friction: 0.8}

  # The default with grains twice as large (radius 2-6.5 mm: 4x fewer) in the whole cell, at the
  # default's 12 steps per contact of its smallest grains (6.1 us): one knob from the default,
  # the ladder's cheapest whole-cell rung.  Its beds are poured like every 2d bed, with 2d's
  # contacts (2d_coarse_beds); only the release sees the calibrated ones.
  2d_coarse_beds:
    extends: 2d
    bed: {radius_min_m: 0.002, radius_max_m: 0.0065}
    steps_per_contact: 12
  2d_coarse_grains:
    extends: 2d_full
    bed_from: 2d_coarse_beds
    bed: {radius_min_m: 0.002, radius_max_m: 0.0065}
    steps_per_contact: 12

  # --- The model ladder (`snakemake --cores 2 ladder`): one knob changed per rung. ---
  # The rungs share a 25 cm wide cell filled to 25 cm (the ladder scenes sit within 15 cm of the
  # wall) and 0.5 s of release, so that the whole ladder fits this machine; 2dn is the default
  # physics in that cell.  (A rung without the stop-at-rest rule is not on it: in these beds
  # resting intruders jitter above the rest threshold, so the rule rarely fires.)
  2dn:
    extends: 2d
    time_step_s: 2.0e-6
    container: {width_m: 0.25}
    release: {t_max_s: 0.5, cut_beyond_m: null, bottom_gap_m: null}
  # The default's step (4 us, 12 steps per contact) in the ladder's cell: half the steps of 2dn.
  2dn_step12:
    extends: 2dn
    bed_from: 2dn
    time_step_s: 4.0e-6
  # Reference: the most faithful 2D model affordable here: 10x stiffer contacts (E = 0.5 GPa,
  # closer to the paper's 5 GPa) and 20 steps per Hertz contact of the smallest grains.
  2dn_ref:
    extends: 2dn
    bed_from: 2dn
    contact: {youngs_modulus_Pa: 5.0e+8}
    steps_per_contact: 20
  # 10x softer contacts, same 20 steps per contact: a 2.5x larger step.
  2dn_soft:
    extends: 2dn
    bed_from: 2dn
    contact: {youngs_modulus_Pa: 5.0e+6}
    steps_per_contact: 20
  # The default contacts with 8 steps per contact (beyond the soft bound, inside the hard).
  2dn_coarse_step:
    extends: 2dn
    bed_from: 2dn
    steps_per_contact: 8
  # The cell cut further, to 18 cm: the container truncated to where the force chains reach.
  2dn_truncated:
    extends: 2dn
    container: {width_m: 0.18}
  # Grains twice as large (radius 2-6.5 mm): four times fewer.
  2dn_coarse_grains:
    extends: 2dn
    bed: {radius_min_m: 0.002, radius_max_m: 0.0065}
    steps_per_contact: 20
  # Slab: quasi-2D, 3D spheres between the front and back plates 5.3 cm apart, in the ladder's
  # cell, no rolling resistance (the plates and the third dimension stop free rolling, as in the
  # paper); intruders are rigid clumps of 1.5 mm spheres (below the 2 mm smallest grain).
  # fill_height_m sets the grain count: the paper's per width (its 1e5 grains fill 31 cm of the
  # 47.5 cm cell at 0.65), about 52 000 here; the bed's height is what its packing makes of them
  # (measured: docs/benchmarks.md).  The bed is a lattice fall (intruders.bed.lattice_bed): all
  # grains on a loose lattice (packing ~0.27, up to ~0.8 m: hence the 0.9 m container), one fall
  # at E = 5 MPa without friction, then the relaxation at the model's 50 MPa and friction in 20 ms
  # chunks.  The frictionless fall packs slab_coarse to 0.62 (0.56 with friction 0.5 in the fall:
  # the paper has 0.65) and jolts the bed less at the switch (rms 1.1 cm/s against 7).
  slab:
    dimension: 3
    steps_per_contact: 12
    container: {width_m: 0.25, height_m: 0.90, thickness_m: 0.053}
    bed: {fill_height_m: 0.31, radius_min_m: 0.001, radius_max_m: 0.00325,
          density_kg_m3: 14.0, method: lattice, lattice_gap_m: 1.0e-4,
          fall_youngs_modulus_Pa: 5.0e+6, fall_friction: 0.0, fall_max_s: 1.5}
    contact: {youngs_modulus_Pa: 5.0e+7, poisson_ratio: 0.2857142857, restitution: 0.1,
              friction: 0.5, wall_friction: 0.5}
    relax: {chunk_s: 0.02, rest_rms_speed_m_s: 2.0e-3, max_chunks: 40}
    # until rest (intruders.rest), capped at 1 s; the bottom: one largest grain diameter
    release: {t_max_s: 1.0, sample_interval_s: 1.0e-3, stop_at_rest: true, t_min_s: 0.2,
              bottom_gap_m: 0.0065}
    shell: {lattice_spacing_m: 0.0015}
  # The slab with grains twice as large (radius 2-6.5 mm, ~8x fewer: 6 486) and 3 mm clump
  # spheres: the cheapest 3D rung (estimated 430 CPU s per release; a poured bed took over 15 CPU
  # min and blew up, a lattice bed: docs/benchmarks.md).
  slab_coarse:
    extends: slab
    bed: {radius_min_m: 0.002, radius_max_m: 0.0065}
    release: {bottom_gap_m: 0.013}
    shell: {lattice_spacing_m: 0.003}
  # The paper's model as written: 3D spheres in the 47.5 x 5.3 cm cell, ~1e5 grains (they fill
  # 31 cm), E = 5 GPa, dt = 5.6e-7 s.  That step is beyond our hard bound (3.5 steps per Hertz
  # contact of the smallest grains), so the model opts out of the refusal and records it.  For a
  # cluster: `snakemake --profile profiles/slurm --config 'study={models: [paper]}'`.  Its
  # intruders are rigid shells of 1 mm spheres (~20 000 per cylinder).
  paper:
    dimension: 3
    time_step_s: 5.6e-7
    enforce_step_bound: false
    container: {width_m: 0.475, height_m: 0.60, thickness_m: 0.053}
    bed: {fill_height_m: 0.31, radius_min_m: 0.001, radius_max_m: 0.00325,
          density_kg_m3: 14.0, batch_band_height_m: 0.05}
    contact: {youngs_modulus_Pa: 5.0e+9, poisson_ratio: 0.2857142857, restitution: 0.1,
              friction: 0.5, wall_friction: 0.5}
    release: {t_max_s: 0.625, sample_interval_s: 1.0e-3, stop_at_rest: false}
    shell: {lattice_spacing_m: 0.001}

# Stability study (`snakemake --cores 2 stability`): the scene released at every (E, k) point,
# with the step dt = t_c / k set from the Hertz contact time t_c of the smallest grains.
stability:
  base_model: 2dn
  scene: twins
  seeds: [1, 2]
  youngs_modulus_Pa: [5.0e+6, 5.0e+7, 5.0e+8]
  steps_per_contact: [20, 10, 5, 3, 2]
  t_max_s: 0.15

# Sensitivity study (`snakemake --cores 2 sensitivity`): one knob at a time around `2d` (the
# former default, in its cut cell; the cell itself is a knob), final Δx, Δz, Δθ at x0 = 0 and
# 11.25 cm against the paper's numbers.  Each point keeps the
# base's 12 steps per contact and its beds (the size-distribution point pours its own).  The
# stiffness is not a knob here: the ladder's pair 2d_ref / 2d__cut_beyond_m_0p5 measures it in
# the whole cell, and the stability study at three stiffnesses (this machine's time went there).
sensitivity:
  base_model: 2d
  scenes: [single_x0_0cm, single_x0_11.25cm]
  seeds: [1, 2]
  knobs:                                      # a list, so that another config replaces it
    - {key: contact.rolling_friction, values: [0.5, 2.0]}   # base 1.0: 2D stand-in for plates
    - {key: contact.friction, values: [0.3, 0.8]}           # grain-grain (and -intruder), 0.5
    - {key: contact.intruder_friction, values: [1.0]}       # grain-intruder only (unknown)
    - {key: contact.wall_friction, values: [0.2]}           # grain- and intruder-wall, base 0.5
    - {key: contact.restitution, values: [0.5]}             # base 0.1 (the paper's)
    - {key: bed.radius_mode_m, values: [0.0029]}            # the experiment's peaked sizes
    # the 2D mass convention's packing (base 0.84): 0.78 is what the beds reach, so that the bed
    # weighs what a 3D bed at 0.65 weighs (at 0.84 it weighs as one at 0.605)
    - {key: bed.packing_fraction_2d, values: [0.78]}
    - {key: release.cut_beyond_m, values: [0.5]}            # base 0.175; 0.5: the whole cell

# Calibration (`snakemake --cores 2 calibration`): candidate references against the paper's
# numbers (intruders.calibration.TARGETS: single x0 = 0 and 11.25 cm final Δx and Δz, CMTwin's Δx
# over Single(4 cm)'s, when the twins stop sinking, the bed packing; the rotation's order).  A
# candidate may name fewer scenes (what it has run; its missing targets count as not met);
# `chosen` is the calibrated reference (tests/test_calibration.py checks that the committed
# table picks the same).
calibration:
  scenes: [single_x0_0cm, single_x0_11.25cm, twins, single_x0_4cm]
  seeds: [1, 2]
  candidates:
    - {model: 2d_ref, scenes: [single_x0_0cm, twins, single_x0_4cm]}   # the ladder's runs
    - {model: 2d_ref_roll2, scenes: [single_x0_0cm, single_x0_11.25cm]}  # enough to drop it
    - {model: 2d_ref_roll2_mu0p8}
  chosen: 2d_ref_roll2_mu0p8

# The slab study (`snakemake --cores 2 slab`): 3D slab rungs on the singles and the twins, beside
# the committed 2D reference (its runs are not repeated) and the paper's numbers.
slab_study:
  scenes: [single_x0_0cm, single_x0_4cm, single_x0_11.25cm, twins]
  models: {slab_coarse: 6}
  reference_2d: {model: 2d_ref_roll2_mu0p8,
                 dataset: studies/ladder/2d_ref_roll2_mu0p8_dataset.nc}

ladder:
  # The reference: the calibrated one (`calibration.chosen`: the reference numerics of 2d_ref
  # with grain friction 0.8 and rolling resistance 2.0).  The rungs on the calibrated physics are 2d_full (the default)
  # and 2d_coarse_grains; the others keep rolling resistance 1.0, so their error holds that
  # physics change too (2d_ref, the former reference, measures it alone: the same numerics).
  # Committed datasets stand in for runs that are costly or of a former configuration.
  reference: 2d_ref_roll2_mu0p8
  # slab_coarse is not on it yet: pouring one of its beds (5 231 grains) took more than 15 CPU
  # min here and its six releases would take ~45 CPU min more (add it with a longer session)
  models: [2d_stiff, 2d_full, 2d_coarse_grains, 2d_ref, 2d, 2dn_ref, 2dn, 2dn_step12, 2dn_soft,
           2dn_coarse_step, 2dn_truncated, 2dn_coarse_grains]
  scenes: [twins, single_x0_0cm, single_x0_4cm]
  seeds: [1, 2]
  # At least the noise floor: with two seeds, errors below it cannot be told from seed scatter.
  # The calibrated reference is noisier than the former one (per-scene floor up to 0.156 in dx,
  # 0.139 in dz, against 0.085 / 0.044), so 0.15 (the former value) sits below its own floor and
  # no cheaper rung met it (2d_stiff: 0.177, all of it in dx, itself at the floor); 0.2 is the
  # floor rounded up.
  default_tolerance: 0.2
  # committed copies of ladder datasets (provenance in their attributes)
  reference_dataset: studies/ladder/2d_ref_roll2_mu0p8_dataset.nc
  committed_datasets: {2dn_ref: studies/ladder/2dn_ref_dataset.nc,
                       2d_ref: studies/ladder/2d_ref_dataset.nc}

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
    model: 2d_stiff             # model no more than a scene needs: this one needs stiff contacts
