$schema: "https://json-schema.org/draft/2020-12/schema"
description: Configuration of the intruders workflow (SI units throughout).
type: object
required: [models, scenes]
additionalProperties: false
definitions:
  positive: {type: number, exclusiveMinimum: 0}
  count:  # `--config 'cluster={tasks: {paper: 32}}'` hands nested numbers over as strings
    oneOf: [{type: integer, minimum: 1}, {type: string, pattern: "^[1-9][0-9]*$"}]
  section:
    type: object
  # the bounds below are intruders.models' MAX_SEED and MAX_SEED_COUNT (tests/test_config.py)
  seed:
    description: >-
      a seed is 1 to 900 000 000: LAMMPS's fix langevin (a lattice fall's damping) refuses larger
      seeds, and every stage takes the same seed
    type: integer
    minimum: 1
    maximum: 900000000
  seed_count:
    description: >-
      a count N of seeds (1..N) is 1 to 1 000: each seed is a bed and a release per scene (list
      the seeds to run others)
    type: integer
    minimum: 1
    maximum: 1000
  seeds:
    description: >-
      N (seeds 1..N, N at most 1 000) or a list of seeds, each 1 to 900 000 000 (LAMMPS's fix
      langevin refuses larger seeds, and every stage takes the same seed)
    oneOf:
      - {$ref: "#/definitions/seed_count"}
      - {type: array, items: {$ref: "#/definitions/seed"}, minItems: 1}
properties:
  results_dir:
    description: Where products go (default results/).
    type: string
  committed_runs:
    description: >-
      Where finished runs are committed in the repository (default inputs/runs/, <model>/<scene>/seed<N>.nc
      and its benchmark .tsv; `python -m intruders.store.committed MODEL...` keeps them): each is copied
      into the results instead of released while its hash is the current model's.
    type: string
  committed_beds:
    description: >-
      Where relaxed beds are committed in the repository (default inputs/beds/, <model>/seed<N>/ with
      relaxed.data and bed_state.json; `python -m intruders.store.committed --beds MODEL...` keeps
      them): a release reads a committed bed instead of its bed being prepared again while the bed
      hash its state records is the current model's (not for the default study's models).
    type: string
  from_scratch:
    description: >-
      Ignore every committed run and bed (committed_runs, committed_beds): each release and bed
      is made again, e.g. to measure what the main job costs from nothing (`--config
      from_scratch=true`; default false).  The committed datasets and the published tables that
      other studies stand on (the ladder's, which chooses models) stay.
    # Snakemake hands `--config` values over as text
    enum: [true, false, "true", "false"]
  committed_datasets:
    description: >-
      Model -> a committed aggregated dataset of its runs (under inputs/; provenance in its
      attributes) that stands in for costly runs while each run's hash is the current model's:
      as each study's section says (committed_stand_in), the ladder takes a model's whole (every
      run it asks, or none), the slab study and the calibration run by run (the others are
      released).
    type: object
    additionalProperties: {type: string}
  model_files:
    description: >-
      YAML files of the model catalogue (name -> model), merged into models before this schema
      is checked (intruders.config.merge_model_files).
    type: array
    items: {type: string}
  seeds:
    description: >-
      N (seeds 1..N, N at most 1 000) or a list of distinct seeds, each 1 to 900 000 000 (LAMMPS's
      fix langevin refuses larger seeds, and every stage takes the same seed).
    oneOf:
      - {$ref: "#/definitions/seed_count"}
      - {type: array, items: {$ref: "#/definitions/seed"}, minItems: 1, uniqueItems: true}
  cluster:
    description: >-
      MPI ranks of the LAMMPS jobs on a cluster (intruders.schedule.cluster): 2D models one, 3D models one
      per particles_per_task particles, at most max_tasks; tasks names a model's count outright.
    type: object
    additionalProperties: false
    properties:
      tasks: {type: object, additionalProperties: {$ref: "#/definitions/count"}}
      particles_per_task: {$ref: "#/definitions/count"}
      max_tasks: {$ref: "#/definitions/count"}
  stability:
    type: object
    additionalProperties: false
    required: [base_model, scene, youngs_modulus_Pa, steps_per_contact, t_max_s]
    properties:
      base_model: {type: string}
      scene: {type: string}
      seeds: {type: array, items: {$ref: "#/definitions/seed"}, minItems: 1}
      youngs_modulus_Pa: {type: array, items: {$ref: "#/definitions/positive"}, minItems: 1}
      steps_per_contact: {type: array, items: {$ref: "#/definitions/positive"}, minItems: 2}
      t_max_s: {$ref: "#/definitions/positive"}
      also:
        description: further models swept on the same scene, seeds and t_max_s, one map each
        type: array
        items:
          type: object
          additionalProperties: false
          required: [base_model, youngs_modulus_Pa, steps_per_contact]
          properties:
            base_model: {type: string}
            youngs_modulus_Pa: {type: array, items: {$ref: "#/definitions/positive"}, minItems: 1}
            steps_per_contact: {type: array, items: {$ref: "#/definitions/positive"}, minItems: 2}
  sensitivity:
    description: One knob at a time around base_model; knobs are dotted model keys -> values.
    type: object
    additionalProperties: false
    required: [base_model, scenes, knobs]
    properties:
      base_model: {type: string}
      scenes: {type: array, items: {type: string}, minItems: 1}
      seeds: {$ref: "#/definitions/seeds"}
      knobs:
        description: each a dotted model key (e.g. contact.friction) and the values it takes
        type: array
        minItems: 1
        items:
          type: object
          additionalProperties: false
          required: [key, values]
          properties:
            key: {type: string}
            values: {type: array, minItems: 1}
  calibration:
    description: >-
      Candidate reference models released on the calibration scenes and measured against the
      paper's numbers (intruders.studies.calibration.analysis); chosen names the calibrated reference.
    type: object
    additionalProperties: false
    required: [candidates, scenes, chosen]
    properties:
      scenes: {type: array, items: {type: string}, minItems: 1}
      seeds: {$ref: "#/definitions/seeds"}
      chosen: {type: string}
      label: {type: string}
      candidates:
        type: array
        minItems: 1
        items:
          type: object
          additionalProperties: false
          required: [model]
          properties:
            model: {type: string}
            paired_with: {type: string}
            scenes: {type: array, items: {type: string}, minItems: 1}
            seeds: {$ref: "#/definitions/seeds"}
  slab_study:
    description: >-
      3D slab rungs released on the singles and the twins, side by side with the committed 2D
      reference and the paper's numbers (intruders.studies.slab.analysis; `snakemake slab`).
    type: object
    additionalProperties: false
    required: [models, scenes, reference_2d]
    properties:
      scenes: {type: array, items: {type: string}, minItems: 1}
      models:
        description: >-
          slab model -> its seeds (a count N means 1..N, or a list), or {seeds, scenes}: a rung
          run on some of the section's scenes only
        type: object
        minProperties: 1
        additionalProperties:
          oneOf:
            - {$ref: "#/definitions/seed_count"}
            - {type: array, items: {$ref: "#/definitions/seed"}, minItems: 1}
            - type: object
              additionalProperties: false
              required: [seeds]
              properties:
                seeds: {$ref: "#/definitions/seeds"}
                scenes: {type: array, items: {type: string}, minItems: 1}
                against: {type: string, description: "the rung on the same beds it is compared with"}
      reference_2d:
        type: object
        additionalProperties: false
        required: [model, dataset]
        properties:
          model: {type: string}
          dataset: {type: string, description: "committed aggregated dataset of that model"}
  ladder:
    type: object
    additionalProperties: false
    required: [reference, models, scenes]
    properties:
      reference: {type: string}
      table: {type: string}
      default_tolerance: {$ref: "#/definitions/positive"}
      models: {type: array, items: {type: string}, minItems: 1}
      scenes: {type: array, items: {type: string}, minItems: 1}
      seeds: {$ref: "#/definitions/seeds"}
      model_seeds:
        description: rung (or the reference) -> its own seeds, N or a list, where not the ladder's
        type: object
        additionalProperties: {$ref: "#/definitions/seeds"}
      convergence:
        description: >-
          rungs that are the reference with one numerical knob changed (step, stiffness), on its
          beds: the report's convergence table
        type: array
        items: {type: string}
  study:
    type: object
    additionalProperties: false
    properties:
      models: {type: array, items: {type: string}, minItems: 1}
      scenes: {type: array, items: {type: string}, minItems: 1}
  models:
    type: object
    minProperties: 1
    additionalProperties:
      type: object
      additionalProperties: false
      properties:
        description: {type: string, description: "one line: what the model is"}
        extends: {type: string}
        bed_from: {type: string}
        enforce_step_bound: {type: boolean}
        steps_per_contact: {$ref: "#/definitions/positive"}
        dimension: {type: integer, enum: [2, 3]}
        time_step_s: {$ref: "#/definitions/positive"}
        container:
          type: object
          additionalProperties: false
          properties:
            width_m: {$ref: "#/definitions/positive"}
            height_m: {$ref: "#/definitions/positive"}
            thickness_m: {$ref: "#/definitions/positive"}
        bed:
          type: object
          additionalProperties: false
          properties:
            fill_height_m: {$ref: "#/definitions/positive"}
            radius_min_m: {$ref: "#/definitions/positive"}
            radius_max_m: {$ref: "#/definitions/positive"}
            density_kg_m3: {$ref: "#/definitions/positive"}
            radius_mode_m: {type: [number, "null"], exclusiveMinimum: 0}
            packing_fraction_3d: {type: number, exclusiveMinimum: 0, maximum: 1}
            packing_fraction_2d: {type: number, exclusiveMinimum: 0, maximum: 1}
            batch_band_height_m: {$ref: "#/definitions/positive"}
            batch_area_fraction: {type: number, exclusiveMinimum: 0, maximum: 0.9}
            batch_gap_m: {type: number, minimum: 0}
            batch_settle_s: {$ref: "#/definitions/positive"}
            max_batches:  # intruders.models.MAX_POUR_BATCHES
              description: >-
                at most 10 000: a batch pours several cm of bed at the defaults, so a bed far
                deeper than any cell would fill long before
              type: integer
              minimum: 1
              maximum: 10000
            method: {type: string, enum: [pour, lattice]}
            lattice_gap_m: {type: number, minimum: 0}
            fall_youngs_modulus_Pa: {$ref: "#/definitions/positive"}
            fall_friction: {type: [number, "null"], minimum: 0}
            fall_damping_time_s: {type: [number, "null"], exclusiveMinimum: 0}
            fall_rest_rms_speed_m_s: {$ref: "#/definitions/positive"}
            fall_max_s: {$ref: "#/definitions/positive"}
        contact:
          type: object
          additionalProperties: false
          properties:
            youngs_modulus_Pa: {$ref: "#/definitions/positive"}
            poisson_ratio: {type: number, exclusiveMinimum: -1, exclusiveMaximum: 0.5}
            restitution: {type: number, exclusiveMinimum: 0, maximum: 1}
            friction: {type: number, minimum: 0}
            wall_friction: {type: number, minimum: 0}
            normal_model: {type: string}
            rolling_stiffness_N_m: {type: number, minimum: 0}
            rolling_damping_N_s_m: {type: number, minimum: 0}
            rolling_friction: {type: number, minimum: 0}
            intruder_friction: {type: [number, "null"], minimum: 0}
            damping: {type: string}
            pair_style: {type: string}
            damping_match_speed_m_s: {type: [number, "null"], exclusiveMinimum: 0}
        relax:
          type: object
          additionalProperties: false
          properties:
            chunk_s: {$ref: "#/definitions/positive"}
            rest_rms_speed_m_s: {$ref: "#/definitions/positive"}
            rest_leave_out_fastest_fraction: {type: number, minimum: 0}
            max_chunks:  # intruders.models.MAX_RELAX_CHUNKS
              description: >-
                at most 1 000: past what one job can finish (the beds here rested in 6-21
                chunks; a chunk of the full slab costs ~150 CPU s)
              type: integer
              minimum: 1
              maximum: 1000
        release:
          type: object
          additionalProperties: false
          properties:
            t_max_s: {$ref: "#/definitions/positive"}
            sample_interval_s: {$ref: "#/definitions/positive"}
            stop_at_rest: {type: boolean}
            rest_displacement_m: {$ref: "#/definitions/positive"}
            rest_hold_s: {$ref: "#/definitions/positive"}
            t_min_s: {type: number, minimum: 0}
            max_overlap_fraction: {type: number, exclusiveMinimum: 0}
            snapshot_times_s: {type: array, items: {type: number, minimum: 0}}
            movie_interval_s: {type: [number, "null"], exclusiveMinimum: 0}
            max_cpu_s: {type: [number, "null"], exclusiveMinimum: 0}
            cut_beyond_m: {type: [number, "null"], exclusiveMinimum: 0}
            bottom_gap_m: {type: [number, "null"], exclusiveMinimum: 0}
            plate_forces: {type: boolean}
            air_drag_Pa_s: {type: number, minimum: 0, maximum: 1}
            freeze_beyond_m: {type: [number, "null"], exclusiveMinimum: 0}
        shell:
          type: object
          additionalProperties: false
          properties:
            lattice_spacing_m: {$ref: "#/definitions/positive"}
            filled: {type: boolean}
            mass_factor: {$ref: "#/definitions/positive"}
        engine:
          type: object
          additionalProperties: false
          properties:
            neighbor_skin_m: {$ref: "#/definitions/positive"}
            suffix: {type: [string, "null"]}
            kernel: {enum: [lammps, compiled]}
        restart:
          description: restart files of relax and release (cost only, never physics)
          type: object
          additionalProperties: false
          properties:
            interval_s: {type: [number, "null"], exclusiveMinimum: 0}
  scenes:
    type: object
    minProperties: 1
    additionalProperties:
      type: object
      required: [kind]
      additionalProperties: false
      properties:
        kind: {type: string}
        x0_m:
          oneOf:
            - {type: number}
            - {type: array, items: {type: number}, minItems: 1}
        height_m: {type: number}
        count:
          description: >-
            at most 100: a row's or column's intruders touch, so more than a few dozen leave any
            cell here (the paper's groups are of two and four)
          type: integer
          minimum: 1
          maximum: 100
        labels: {type: array, items: {type: string}}
        rigid: {type: boolean}
        model: {type: string, description: "a model name, or auto (the ladder's pick at tolerance, passing over a rung that a committed run of the scene, its own or its engine twin's, shows stopped on a guard; read from its table before the study loads: intruders.config.auto_models)"}
        tolerance: {$ref: "#/definitions/positive"}
        density_factor: {$ref: "#/definitions/positive"}
        intruder:
          type: object
          additionalProperties: false
          properties:
            radius_m: {type: number}
            length_m: {type: number}
            mass_kg: {type: number}
        intruders:
          type: array
          items:
            type: object
            additionalProperties: false
            properties:
              label: {type: string}
              x0_m: {type: number}
              height_m: {type: number}
