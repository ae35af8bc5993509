# Smoke study (what CI runs end to end, about two minutes; standalone: not merged over
# config.yaml): a tiny model, a 20 cm container, ~500
# coarse grains, short times.  `snakemake --cores 2 --configfile configs/smoke.yaml`.
seeds: 1
study:
  models: [tiny]
  scenes: [single, twins, triplet, rigid_twin]
models:
  tiny:
    dimension: 2
    time_step_s: 4.0e-6
    container: {width_m: 0.20, height_m: 0.40, thickness_m: 0.053}
    bed: {fill_height_m: 0.15, radius_min_m: 0.003, radius_max_m: 0.005, density_kg_m3: 14.0,
          batch_settle_s: 0.12}
    contact: {youngs_modulus_Pa: 5.0e+7, restitution: 0.1, friction: 0.5}
    relax: {chunk_s: 0.05, rest_rms_speed_m_s: 2.0e-3, max_chunks: 10}
    release: {t_max_s: 0.6, sample_interval_s: 2.0e-3, stop_at_rest: true, bottom_gap_m: 0.01}
# Intruders scaled down to the tiny bed: radius 2 cm, 0.03 kg (0.4x the paper's density).  Most
# sink to the floor of this shallow bed (stop_reason bottom) or rest within 0.6 s, so that their
# end is final ("final" means at rest) and the claims are measured.
  tiny_ref:                       # the smoke ladder's reference: stiffer, finer step
    extends: tiny
    bed_from: tiny
    contact: {youngs_modulus_Pa: 2.0e+8}
    steps_per_contact: 20
  tiny_soft:
    extends: tiny
    bed_from: tiny
    contact: {youngs_modulus_Pa: 5.0e+6}
    steps_per_contact: 20
  # A tiny slab: 3D spheres between plates 5.3 cm apart, intruders as rigid sphere clumps
  # (released on request only: `snakemake --cores 2 --configfile configs/smoke.yaml --
  # results/tiny_slab/runs/twins/seed1.nc`, the `--` ending the config file list; the 3D test
  # does that).
  tiny_slab:
    dimension: 3
    time_step_s: 4.0e-6
    container: {width_m: 0.12, height_m: 0.30, thickness_m: 0.053}
    bed: {fill_height_m: 0.07, radius_min_m: 0.003, radius_max_m: 0.005, density_kg_m3: 14.0,
          batch_settle_s: 0.1, batch_band_height_m: 0.04}
    contact: {youngs_modulus_Pa: 5.0e+7, restitution: 0.1, friction: 0.5}
    relax: {chunk_s: 0.05, rest_rms_speed_m_s: 2.0e-3, max_chunks: 10}
    release: {t_max_s: 0.1, sample_interval_s: 2.0e-3, stop_at_rest: false}
    shell: {lattice_spacing_m: 0.005}
  tiny_slab_filled:               # the same clumps filled: shows the shell alone is enough
    extends: tiny_slab
    bed_from: tiny_slab
    shell: {filled: true}
  tiny_slab_kernel:               # the same on the compiled contact kernel: a paired release
    extends: tiny_slab
    bed_from: tiny_slab
    engine: {kernel: compiled}

ladder:
  reference: tiny_ref
  models: [tiny, tiny_soft]
  scenes: [twins]
  seeds: [1]
  default_tolerance: 0.1

sensitivity:                      # one point: rougher intruders (the knob the supplement names)
  base_model: tiny
  scenes: [single_x0_0cm]
  seeds: [1]
  knobs:
    - {key: contact.intruder_friction, values: [1.0]}

calibration:                      # the study's own runs and the ladder reference's twins
  scenes: [single_x0_0cm, single_x0_4cm, twins]
  seeds: [1]
  candidates:
    - {model: tiny}
    - {model: tiny_ref, scenes: [twins]}
  chosen: tiny

stability:
  base_model: tiny
  scene: twins
  seeds: [1]
  youngs_modulus_Pa: [5.0e+7]
  steps_per_contact: [20, 1]
  t_max_s: 0.05

scenes:
  single: {kind: single, x0_m: [0.0, 0.04], intruder: {radius_m: 0.02, mass_kg: 0.03}}
  twins: {kind: row, count: 2, x0_m: 0.0, labels: [NearTwin, FarTwin],
          intruder: {radius_m: 0.02, mass_kg: 0.03}}
  # a scene the code has never named: three touching intruders, defined here only
  triplet: {kind: row, count: 3, x0_m: 0.0, labels: [T1, T2, T3],
            intruder: {radius_m: 0.02, mass_kg: 0.03}}
  rigid_twin: {kind: row, count: 2, x0_m: 0.0, rigid: true, labels: [NearRTwin, FarRTwin],
               intruder: {radius_m: 0.02, mass_kg: 0.03}}
  # a heavy intruder (30x) that sinks to the floor: its run stops there, ok (requested by a test)
  sinker: {kind: single, x0_m: 0.06, height_m: 0.03, density_factor: 30.0, labels: [Sinker],
           intruder: {radius_m: 0.02, mass_kg: 0.03}}
