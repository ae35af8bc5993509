# Bed preparation: pouring or a lattice fall (bed.method), then relaxation as a checkpoint
# (data-dependent number of chunks).


rule prepare_bed:
    output:
        bed=LAYOUT.bed(name="poured.data"),
        state=LAYOUT.bed(name="poured.json"),
    log:
        LAYOUT.log("{model}/prepare_bed/seed{seed}"),
    benchmark:
        LAYOUT.benchmark("{model}", "prepare_bed", "seed{seed}")
    conda:
        "../../envs/lammps.yaml"
    threads: 1
    resources:
        **lammps_resources("prepare_bed"),
    params:
        model_hash=model_hash,
    script:
        "../scripts/prepare_bed.py"


checkpoint relax:
    input:
        bed=rules.prepare_bed.output.bed,
    output:
        bed=LAYOUT.bed(name="relaxed.data"),
        state=LAYOUT.bed(name="bed_state.json"),
        chunks=directory(LAYOUT.bed(name="relax_chunks")),
    log:
        LAYOUT.log("{model}/relax/seed{seed}"),
    benchmark:
        LAYOUT.benchmark("{model}", "relax", "seed{seed}")
    conda:
        "../../envs/lammps.yaml"
    threads: 1
    resources:
        **lammps_resources("relax"),
    params:
        model_hash=model_hash,
    script:
        "../scripts/relax.py"


rule bed_history:
    input:
        chunks=relax_chunk_records,
        states=lambda wc: [
            bed_file(wc.model, seed, "bed_state.json")
            for seed in RESOLVED_CONFIG.seeds_for_beds(wc.model)
        ],
    output:
        LAYOUT.bed_history(),
    log:
        LAYOUT.log("{model}/bed_history"),
    conda:
        "../../envs/analysis.yaml"
    script:
        "../scripts/bed_history.py"
