# Release: one run per (model, scene, seed), on the relaxed bed of (model, seed); a run committed to
# the repository (`committed_runs`, intruders.store.committed) is copied back instead, while its
# hash is the current model's.


ruleorder: restore_run > release


rule restore_run:
    input:
        run=lambda wc: committed_run(wc, ".nc"),
        benchmark=lambda wc: committed_run(wc, ".tsv"),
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
        bed=lambda wc: bed_of(wc, "relaxed.data"),
        bed_state=lambda wc: bed_of(wc, "bed_state.json"),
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
        **lammps_resources("release"),
    params:
        run_hash=run_hash,
    script:
        "../scripts/release.py"
