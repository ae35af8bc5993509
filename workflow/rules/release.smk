# Release: one run per (model, scene, seed), on the relaxed bed of (model, seed); a run committed to
# the repository (`committed_runs`, intruders.store.committed) is copied back instead, while its
# hash is the current model's.

from intruders.store.committed import committed_file
from intruders.store.provenance import release_hash


ruleorder: restore_run > release


rule restore_run:
    input:
        run=lambda wc: committed_file(COMMITTED_RUNS, wc.model, wc.scene, wc.seed, ".nc"),
        benchmark=lambda wc: committed_file(COMMITTED_RUNS, wc.model, wc.scene, wc.seed, ".tsv"),
    output:
        run=LAYOUT.run(),
        benchmark=LAYOUT.run_benchmark(),
    log:
        LAYOUT.log("{model}/restore/{scene}/seed{seed}"),
    localrule: True
    conda:
        "../../envs/analysis.yaml"
    script:
        "../scripts/restore_run.py"


rule release:
    input:
        # the relaxed bed of the model's bed model (``bed_from``)
        bed=lambda wc: bed_file(RESOLVED_CONFIG.models[wc.model].bed_model, wc.seed, "relaxed.data"),
        bed_state=lambda wc: bed_file(
            RESOLVED_CONFIG.models[wc.model].bed_model, wc.seed, "bed_state.json"
        ),
    output:
        run=LAYOUT.run(),
        snapshots=directory(LAYOUT.snapshots()),
    log:
        LAYOUT.log("{model}/release/{scene}/seed{seed}"),
    benchmark:
        LAYOUT.run_benchmark()
    conda:
        "../../envs/lammps.yaml"
    threads: 1
    resources:
        **SIZING.rule_resources("release"),
    params:
        run_hash=lambda wc: release_hash(
            RESOLVED_CONFIG.models[wc.model], RESOLVED_CONFIG.scenes[wc.scene]
        ),
    script:
        "../scripts/release.py"
