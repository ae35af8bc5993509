# Bed preparation: pouring or a lattice fall (bed.method), then relaxation as a checkpoint
# (data-dependent number of chunks).

from intruders.store.committed import relax_records
from intruders.store.provenance import bed_hash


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
        **SIZING.rule_resources("prepare_bed"),
    params:
        # what makes the bed: a changed one re-runs it (release settings left out)
        model_hash=lambda wc: bed_hash(RESOLVED_CONFIG.models[wc.model]),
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
        **SIZING.rule_resources("relax"),
    params:
        model_hash=lambda wc: bed_hash(RESOLVED_CONFIG.models[wc.model]),
    script:
        "../scripts/relax.py"


rule bed_history:
    input:
        # every chunk record of every bed of the model: known once each relax checkpoint has run
        chunks=lambda wc: relax_records(
            COMMITTED_BEDS,
            wc.model,
            RESOLVED_CONFIG.bed_history_seeds(wc.model),
            lambda seed: checkpoints.relax.get(model=wc.model, seed=seed).output.chunks,
        ),
        states=lambda wc: [
            bed_file(wc.model, seed, "bed_state.json")
            for seed in RESOLVED_CONFIG.bed_history_seeds(wc.model)
        ],
    output:
        LAYOUT.bed_history(),
    log:
        LAYOUT.log("{model}/bed_history"),
    conda:
        "../../envs/analysis.yaml"
    script:
        "../scripts/bed_history.py"
