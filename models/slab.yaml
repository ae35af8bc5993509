# 3D: the paper's own geometry, spheres between front and back plates (docs/models.md).
# A model is data: keys and units in docs/configuration.md; a model may `extends:` another.

slab:
  description: >-
    quasi-2D slab: 3D spheres (radius 1-3.25 mm, real mass) between plates 5.3 cm apart, 25
    cm wide, filled to 31 cm, E = 50 MPa, friction 0.5, intruders as rigid clumps of 1.5 mm
    spheres
  dimension: 3
  steps_per_contact: 12
  container: {width_m: 0.25, height_m: 0.90, thickness_m: 0.053}
  bed: {fill_height_m: 0.31, radius_min_m: 0.001, radius_max_m: 0.00325,
        density_kg_m3: 14.0, method: lattice, lattice_gap_m: 1.0e-4,
        fall_youngs_modulus_Pa: 5.0e+6, fall_friction: 0.0, fall_max_s: 1.5}
  contact: {youngs_modulus_Pa: 5.0e+7, poisson_ratio: 0.2857142857, restitution: 0.1,
            friction: 0.5, wall_friction: 0.5}
  relax: {chunk_s: 0.02, rest_rms_speed_m_s: 2.0e-3, max_chunks: 40}
  # until rest (intruders.simulate.rest), capped at 1 s; the bottom: one largest grain diameter
  release: {t_max_s: 1.0, sample_interval_s: 1.0e-3, stop_at_rest: true, t_min_s: 0.2,
            bottom_gap_m: 0.0065}
  shell: {lattice_spacing_m: 0.0015}

slab_coarse:
  description: >-
    the slab with grains twice as large (radius 2-6.5 mm, 8x fewer) and 3 mm clump spheres:
    the cheapest 3D rung
  extends: slab
  bed: {radius_min_m: 0.002, radius_max_m: 0.0065}
  release: {bottom_gap_m: 0.013}
  shell: {lattice_spacing_m: 0.003}

paper:
  description: >-
    the paper's DEM as written: 3D spheres in the 47.5 x 5.3 cm cell filled to 31 cm, E = 5
    GPa, 5.6e-7 s steps, 1 mm clump spheres (for a cluster)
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

slab_coarse_e01:
  description: >-
    slab_coarse with the paper's restitution 0.1 as the true head-on one (damping
    coeff_restitution; tsuji's makes 0.235 of it), on slab_coarse's beds
  extends: slab_coarse
  bed_from: slab_coarse
  contact: {damping: coeff_restitution}

slab_coarse_e01_hh:
  description: >-
    slab_coarse_e01 through gran/hertz/history: the same springs, damping proportional to the
    contact radius (restitution 0.1 for two mean grains at 0.41 m/s, 0.62 for two small, 0.01
    on a wall), a slab release 1.34x as fast; on slab_coarse's beds
  extends: slab_coarse_e01
  bed_from: slab_coarse
  contact: {pair_style: hertz/history}

# Checks of the slab's own numerics and geometry (rungs of the slab study; docs/models.md says what
# each asks and what it measured)
slab_coarse_wide:
  description: >-
    slab_coarse in the paper's whole 47.5 cm cell (its own beds, ~12 300 grains): does the
    25 cm cell change what the scenes that fit it measure?
  extends: slab_coarse
  container: {width_m: 0.475}

slab_coarse_step24:
  description: "slab_coarse at 24 steps per Hertz contact (half the step), on slab_coarse's beds"
  extends: slab_coarse
  bed_from: slab_coarse
  steps_per_contact: 24

slab_coarse_E500M:
  description: >-
    slab_coarse with 10x stiffer contacts (E = 0.5 GPa) at its 12 steps per contact, on
    slab_coarse's beds (relaxed at 50 MPa; they re-settle in the first steps)
  extends: slab_coarse
  bed_from: slab_coarse
  contact: {youngs_modulus_Pa: 5.0e+8}

slab_coarse_shell6:
  description: >-
    slab_coarse with 6 mm clump spheres (498 per intruder against 2 105 at 3 mm; 1.5x the
    smallest grain's diameter, below the 9.7 mm a grain slips through): does a 4x cheaper,
    rougher clump change the result? On slab_coarse's beds
  extends: slab_coarse
  bed_from: slab_coarse
  shell: {lattice_spacing_m: 0.006}

# The 3D depth calibration's candidate (studies/sensitivity: grain friction 0.8 brought the 25 cm
# cell's singles into the paper's depth band, paired on its beds)
slab_coarse_wide_mu0p8:
  description: >-
    slab_coarse_wide with grain friction 0.8 (grain-grain and grain-intruder; walls and plates
    keep 0.5) at release, on slab_coarse_wide's beds: the calibrated 3D candidate
  extends: slab_coarse_wide
  bed_from: slab_coarse_wide
  contact: {friction: 0.8}

# The whole-cell ladder (studies/ladder): slab_coarse_wide's numerics made cheaper, one lever at a
# time and combined, each on the reference's own beds (paired per seed).  The levers are the step
# (steps per Hertz contact of the smallest grains: the 3D stability map held at 8 and lost atoms at
# 5) and the contacts' stiffness (the contact time scales as E^(-2/5); expanded polystyrene's own
# Young's modulus is a few MPa).  The beds were relaxed at 50 MPa: at a softer modulus they settle
# by a fraction of a millimetre in the first steps.
slab_coarse_wide_s8:
  description: "slab_coarse_wide at 8 steps per Hertz contact, on its beds"
  extends: slab_coarse_wide
  bed_from: slab_coarse_wide
  steps_per_contact: 8

slab_coarse_wide_E20M:
  description: "slab_coarse_wide at E = 20 MPa (12 steps per contact), on its beds"
  extends: slab_coarse_wide
  bed_from: slab_coarse_wide
  contact: {youngs_modulus_Pa: 2.0e+7}

slab_coarse_wide_E10M:
  description: "slab_coarse_wide at E = 10 MPa (12 steps per contact), on its beds"
  extends: slab_coarse_wide
  bed_from: slab_coarse_wide
  contact: {youngs_modulus_Pa: 1.0e+7}

slab_coarse_wide_E5M:
  description: "slab_coarse_wide at E = 5 MPa (12 steps per contact), on its beds"
  extends: slab_coarse_wide
  bed_from: slab_coarse_wide
  contact: {youngs_modulus_Pa: 5.0e+6}

slab_coarse_wide_E5M_s8:
  description: "slab_coarse_wide at E = 5 MPa and 8 steps per contact, on its beds"
  extends: slab_coarse_wide
  bed_from: slab_coarse_wide
  contact: {youngs_modulus_Pa: 5.0e+6}
  steps_per_contact: 8
# The grain-size rung (issue: the whole-cell ladder): grains 1.5x the coarse slab's, on beds of its
# own.  The step scales with the smallest grain's radius (the Hertz contact time of two equal
# grains of one density goes as R), the grain count as R^-3: about 1.5 x 3.4 = 5x cheaper per
# simulated second than slab_coarse_wide at the same E and steps per contact.  The 5.3 cm gap
# holds 2.7 of the largest grains across (the coarse slab's: 4): the cost of coarse-graining is
# what the ladder measures.
slab_coarser_wide:
  description: >-
    slab_coarse_wide with grains 1.5x as large (radius 3-9.75 mm, ~3.4x fewer) on beds of its
    own; 3 mm clump spheres as before
  extends: slab_coarse_wide
  # the loose lattice the bed falls from stacks the larger grains higher (to about 1.13 m)
  container: {height_m: 1.2}
  bed: {radius_min_m: 0.003, radius_max_m: 0.00975}
  # the bottom: one largest grain diameter
  release: {bottom_gap_m: 0.0195}

slab_coarser_wide_E5M_s8:
  description: >-
    slab_coarser_wide at E = 5 MPa and 8 steps per contact (the whole cell's fastest numerics),
    on its beds: every lever of the ladder at once
  extends: slab_coarser_wide
  bed_from: slab_coarser_wide
  contact: {youngs_modulus_Pa: 5.0e+6}
  steps_per_contact: 8
# The overshoot's screen (docs/calibration.md, "The overshoot"): one lever at a time on the whole
# cell's fastest rung, on the reference's beds (paired per seed with slab_coarse_wide_E5M_s8)
slab_coarse_wide_E5M_s8_m0p5:
  description: >-
    slab_coarse_wide_E5M_s8 with the intruder at half its mass (0.1275 kg): the paper's DEM as
    built, if its body summed its lattice spheres' mass; on the reference's beds
  extends: slab_coarse_wide_E5M_s8
  bed_from: slab_coarse_wide
  shell: {mass_factor: 0.5}
slab_coarse_wide_E5M_s8_wmu0p8:
  description: >-
    slab_coarse_wide_E5M_s8 with plate and wall friction 0.8 (grains keep 0.5) at release; on
    the reference's beds
  extends: slab_coarse_wide_E5M_s8
  bed_from: slab_coarse_wide
  contact: {wall_friction: 0.8}
# The screen's half mass at the reference's own numerics (50 MPa, 12 steps per contact): what
# confirms the lever before it can become the reference
slab_coarse_wide_m0p5:
  description: >-
    slab_coarse_wide with the intruder at half its mass (0.1275 kg, the paper's DEM as built if
    its body summed its lattice spheres' mass), on its own beds
  extends: slab_coarse_wide
  bed_from: slab_coarse_wide
  shell: {mass_factor: 0.5}
# The plates' hold on one intruder, measured (release.plate_forces): the rung's own physics
slab_coarse_wide_E5M_s8_plates:
  description: >-
    slab_coarse_wide_E5M_s8 recording the plates' force on each intruder, its centre's y and
    its axis tilt at every sample (a diagnosis; the same trajectory); on the reference's beds
  extends: slab_coarse_wide_E5M_s8
  bed_from: slab_coarse_wide
  release: {plate_forces: true}
# The screen's second stage: the half mass with each lever the settling may need (on the
# reference's beds, paired with slab_coarse_wide_E5M_s8_m0p5; configs/overshoot_screen2.yaml)
slab_coarse_wide_E5M_s8_m0p5_roll0p1:
  description: >-
    slab_coarse_wide_E5M_s8_m0p5 with rolling resistance 0.1 (sds, expanded polystyrene beads
    are not perfect spheres); on the reference's beds
  extends: slab_coarse_wide_E5M_s8_m0p5
  bed_from: slab_coarse_wide
  # the coefficient caps the torque at 0.1 x the normal force x the radius; the spring only has
  # to reach that cap, and 100 N/m does within a micron of rolling for the contact forces under
  # the bed (~1e-4 N), while its period for the smallest grain (0.27 ms) stays four times the
  # Hertz contact time, so the step is unchanged.  (Without a spring it did nothing at all: its
  # first runs gave the base's to the last digit; the config now refuses that.)
  contact: {rolling_friction: 0.1, rolling_stiffness_N_m: 100.0}
slab_coarse_wide_E5M_s8_m0p5_mu0p8:
  description: >-
    slab_coarse_wide_E5M_s8_m0p5 with grain friction 0.8 (grain-grain and grain-intruder) at
    release; on the reference's beds
  extends: slab_coarse_wide_E5M_s8_m0p5
  bed_from: slab_coarse_wide
  contact: {friction: 0.8}
# The frontier past the fast rung (issue: a release five to eight times cheaper): softer still at
# the same 8 steps per contact.  The Hertz contact time goes as E^-2/5, so 2 MPa takes 2.5^0.4 =
# 1.44x fewer steps than 5 MPa (5.6x fewer than the reference); the overlaps grow as E^-2/5 too
# (the fast rung's ladder scenes reach 6-12 % of a grain's radius: ~9-17 % expected, under the
# 25 % guard; its 4x drop reached 23 %, which this rung would not hold)
slab_coarse_wide_E2M_s8_m0p5:
  description: >-
    slab_coarse_wide_E5M_s8_m0p5 at E = 2 MPa (8 steps per contact), on the reference's beds
  extends: slab_coarse_wide_E5M_s8_m0p5
  bed_from: slab_coarse_wide
  contact: {youngs_modulus_Pa: 2.0e+6}
# The settling's own lever (issue: the 1.45x overshoot): the half-mass intruder sinks at a nearly
# steady 0.2-0.4 m/s after 0.03 s of free fall, a drag that grows with speed, where the paper's
# sink nearly all the way within 0.2 s.  The reference's collisions rebound at 0.235 (tsuji with
# e = 0.1; docs/physics.md); expanded polystyrene beads rebound at roughly 0.5-0.8, and the paper's
# own gamma_n gives 0.7 for the coarse mean pair under its Kn.  A true head-on 0.7 (damping
# coeff_restitution), on the reference's beds, paired with slab_coarse_wide_E5M_s8_m0p5
slab_coarse_wide_E5M_s8_m0p5_e07:
  description: >-
    slab_coarse_wide_E5M_s8_m0p5 with a head-on restitution of 0.7 (damping coeff_restitution)
    at release; on the reference's beds
  extends: slab_coarse_wide_E5M_s8_m0p5
  bed_from: slab_coarse_wide
  contact: {damping: coeff_restitution, restitution: 0.7}
# The frontier one step further (issue: a release five to eight times cheaper): 1 MPa at 8 steps
# per contact, 2^0.4 = 1.32x fewer steps than 2 MPa (about 7.2x fewer than the reference).  The
# 2 MPa rung's ladder scenes reached 8-16 % of a grain's radius (six seeds each), and an impact's
# Hertz overlap grows as E^-2/5: ~11-21 % expected here, under the 25 % guard, with little margin
# for the worst; its ladder scenes only (the 2 MPa rung already stops in the 4x drop and the
# vertical quartet)
slab_coarse_wide_E1M_s8_m0p5:
  description: >-
    slab_coarse_wide_E5M_s8_m0p5 at E = 1 MPa (8 steps per contact), on the reference's beds
  extends: slab_coarse_wide_E5M_s8_m0p5
  bed_from: slab_coarse_wide
  contact: {youngs_modulus_Pa: 1.0e+6}
# Beds on the fast rung's own terms (issue: a release five to eight times cheaper): the whole
# cell's bed relaxed at 1 MPa and 8 steps per contact instead of the reference's 50 MPa at 12.
# The lattice fall runs at 5 MPa for every model (bed.fall_youngs_modulus_Pa) but at the model's
# steps per contact (8 here, 1.5x fewer steps than the reference's 12), so the poured bed of a
# seed is not the reference's grain for grain: its cost and its packing, seed for seed.
slab_coarse_wide_E1M_s8:
  description: >-
    slab_coarse_wide at E = 1 MPa and 8 steps per contact, on beds of its own (relaxed at its
    own numerics: what a bed costs there)
  extends: slab_coarse_wide
  contact: {youngs_modulus_Pa: 1.0e+6}
  steps_per_contact: 8
# The paper's stated DEM constants read in LAMMPS's SI semantics (docs/physics.md, "What the
# paper's stated DEM constants describe"): Kn = 3.6e5 is 4/3 E* of E = 0.496 MPa at nu = 2/7;
# gamma_n = 6.8e6 1/(m s) through gran/hertz/history, which this project sets from the
# restitution of the mean grain pair at the match speed: 0.703 there gives gamma_n = 6.8e6 (the
# supplement's e = 0.1 does not follow from its gamma_n under either reading).  At the
# reference's 12 steps per contact the step is ~13.7 us; gamma_t is gamma_n (the paper: half).
# A calibration candidate, on the reference's beds with the reference's (half-mass) intruder:
# configs/paper_constants.yaml.
slab_coarse_wide_paper_si_m0p5:
  description: >-
    the reference (slab_coarse_wide_m0p5) with the paper's DEM constants read in SI: E = 0.496
    MPa, gran/hertz/history, gamma_n 6.8e6 1/(m s); on the reference's beds
  extends: slab_coarse_wide_m0p5
  bed_from: slab_coarse_wide
  contact: {youngs_modulus_Pa: 4.96e+5, pair_style: hertz/history, damping: coeff_restitution,
            restitution: 0.703}
# The compiled contact kernel (intruders.kernel.native: pair intruders/granular, the same forces
# and torques as pair granular to round-off by test): the reference and the ladder's whole-cell
# rungs on it, each on the reference's beds; only the engine differs from the model it extends.
slab_coarse_wide_m0p5_kernel:
  description: "the reference (slab_coarse_wide_m0p5) on the compiled contact kernel"
  extends: slab_coarse_wide_m0p5
  bed_from: slab_coarse_wide
  engine: {kernel: compiled}
slab_coarse_wide_E5M_s8_m0p5_kernel:
  description: "slab_coarse_wide_E5M_s8_m0p5 on the compiled contact kernel"
  extends: slab_coarse_wide_E5M_s8_m0p5
  bed_from: slab_coarse_wide
  engine: {kernel: compiled}
slab_coarse_wide_E2M_s8_m0p5_kernel:
  description: "slab_coarse_wide_E2M_s8_m0p5 on the compiled contact kernel"
  extends: slab_coarse_wide_E2M_s8_m0p5
  bed_from: slab_coarse_wide
  engine: {kernel: compiled}
slab_coarse_wide_E1M_s8_m0p5_kernel:
  description: "slab_coarse_wide_E1M_s8_m0p5 on the compiled contact kernel"
  extends: slab_coarse_wide_E1M_s8_m0p5
  bed_from: slab_coarse_wide
  engine: {kernel: compiled}
# The interstitial air (issue of the wall's reach and the sink's clock; docs/calibration.md):
# still air's drag on every grain at Ergun's viscous coefficient for a bed of porosity 0.4
# (release.air_drag_Pa_s: 25 pi mu_air (1 - eps) / eps^2 = 5.3e-3 Pa s), the main job's rung
# otherwise; on the reference's beds, paired with the main job's runs
slab_coarse_wide_E5M_s8_m0p5_kernel_air:
  description: >-
    slab_coarse_wide_E5M_s8_m0p5_kernel with still air's drag on every grain (Ergun's viscous
    term per grain, porosity 0.4; an upper bound on the air's effect); on the reference's beds
  extends: slab_coarse_wide_E5M_s8_m0p5_kernel
  bed_from: slab_coarse_wide
  release: {air_drag_Pa_s: 5.3e-3}
# The far field as a rung (issue 50, item 5): the main job's rung with every grain farther than
# 12 cm from every intruder's surface held still (release.freeze_beyond_m; the set follows the
# intruders).  12 cm is a conservative reach chosen without a measurement of the far grains'
# motion (no committed run keeps its particles): 3.2 intruder radii (3.75 cm), about the
# farthest x0 the scenes start at (11.25 cm), where the calibration still saw the wall reach an
# intruder (docs/calibration.md, "The wall's reach").  On the ladder like any rung, where it fails
# the tolerance (docs/models.md); on the reference's beds
slab_coarse_wide_E5M_s8_m0p5_kernel_far:
  description: >-
    slab_coarse_wide_E5M_s8_m0p5_kernel with the grains farther than 12 cm from every intruder
    held still (the far field as a static boundary); on the reference's beds
  extends: slab_coarse_wide_E5M_s8_m0p5_kernel
  bed_from: slab_coarse_wide
  release: {freeze_beyond_m: 0.12}
# The grain size (issue 52, the wall's reach): the main job's rung with grains 0.75x the
# reference's (radius 1.5-4.875 mm, 1.5x the paper's DEM's): ~2.4x the grains and, the Hertz
# contact time going as the smallest radius, a 0.75x step (~3.2x the CPU per simulated second).
# The one lever is the grains: the intruder (3 mm clump spheres, half mass), contacts and step
# rule are the main job's.  Its beds are its own (a finer bed cannot be the reference's), made at
# its own numerics: relaxed at 5 MPa and 8 steps per contact (the 1 MPa bed made so packed and
# surfaced as the reference's to the third digit: docs/benchmarks.md).  The bottom: one largest
# grain diameter.  Its push is compared unpaired with the main job's seeds.
slab_fine_wide_E5M_s8_m0p5_kernel:
  description: >-
    slab_coarse_wide_E5M_s8_m0p5_kernel with grains 0.75x as large (radius 1.5-4.875 mm, ~2.4x
    as many) on beds of its own; the same 3 mm clump spheres
  # slab_coarse_wide_E5M_s8_m0p5_kernel's own keys on a model that pours its own beds
  # (tests/test_calibration.py checks that only the grains and the bottom differ)
  extends: slab_coarse_wide
  contact: {youngs_modulus_Pa: 5.0e+6}
  steps_per_contact: 8
  shell: {mass_factor: 0.5}
  engine: {kernel: compiled}
  bed: {radius_min_m: 0.0015, radius_max_m: 0.004875}
  release: {bottom_gap_m: 0.00975}
