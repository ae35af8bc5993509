# Bed preparation: pouring, then relaxation as a checkpoint (data-dependent number of chunks).


rule prepare_bed:
    output:
        bed=RESULTS + "/{model}/beds/seed{seed}/poured.data",
        state=RESULTS + "/{model}/beds/seed{seed}/poured.json",
    log:
        RESULTS + "/logs/{model}/prepare_bed/seed{seed}.log",
    benchmark:
        RESULTS + "/benchmarks/{model}/prepare_bed/seed{seed}.tsv"
    threads: 1
    params:
        model_hash=model_hash,
    script:
        "../scripts/prepare_bed.py"


checkpoint relax:
    input:
        bed=rules.prepare_bed.output.bed,
    output:
        bed=RESULTS + "/{model}/beds/seed{seed}/relaxed.data",
        state=RESULTS + "/{model}/beds/seed{seed}/bed_state.json",
        chunks=directory(RESULTS + "/{model}/beds/seed{seed}/relax_chunks"),
    log:
        RESULTS + "/logs/{model}/relax/seed{seed}.log",
    benchmark:
        RESULTS + "/benchmarks/{model}/relax/seed{seed}.tsv"
    threads: 1
    params:
        model_hash=model_hash,
    script:
        "../scripts/relax.py"


def relax_chunk_records(wildcards):
    """Every chunk record of every bed of the model: known only once each relax has run."""
    records = []
    for seed in STUDY.seeds_for_beds(wildcards.model):
        chunk_dir = checkpoints.relax.get(model=wildcards.model, seed=seed).output.chunks
        records += sorted(str(p) for p in Path(chunk_dir).glob("chunk_*.json"))
    return records


rule bed_history:
    input:
        chunks=relax_chunk_records,
        states=lambda wc: expand(
            RESULTS + "/{model}/beds/seed{seed}/bed_state.json",
            model=wc.model,
            seed=STUDY.seeds_for_beds(wc.model),
        ),
    output:
        RESULTS + "/{model}/bed_history.nc",
    script:
        "../scripts/bed_history.py"
