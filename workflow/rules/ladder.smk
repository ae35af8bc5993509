# The model ladder: each model's runs of the ladder scenes, their error against the reference and
# their cost, the chart, and the choice by data.  Target: `snakemake --cores 2 ladder`.

from intruders.models import describe
from intruders.store.committed import stand_ins, unused_datasets

LADDER = RESOLVED_CONFIG.section("ladder")  # None where the config has no ladder
LADDER_TABLE = LAYOUT.ladder_table()  # its paths (intruders.layout), published by its section
# each rung's ladder dataset: its committed copy (committed_datasets) where that holds every
# ladder run as the current model makes them, else aggregate_ladder's; read at parse time, as it
# decides whether a rung's runs are released (the others said once)
_WHOLE = stand_ins(RESOLVED_CONFIG, "ladder")
LADDER_DATASETS = {
    m: _WHOLE[m][0] if m in _WHOLE else LAYOUT.ladder_dataset(m)
    for m in (LADDER.rungs if LADDER else ())
}
for _line in unused_datasets(RESOLVED_CONFIG, "ladder"):
    print(f"committed dataset not used for {_line}", file=sys.stderr)
# a model off the ladder that equals a rung but for the intruder's body: that rung's measured
# error speaks for its numerics (the model choice table and the claims report say so)
LADDER_STAND_INS = (
    LADDER.stand_ins(RESOLVED_CONFIG.models_in_use, RESOLVED_CONFIG.models) if LADDER else {}
)


rule aggregate_ladder:
    input:
        runs=lambda wc: study_runs("ladder", wc.model),
        # each run's benchmark: the dataset's CPU per run
        benchmarks=lambda wc: [
            LAYOUT.run_benchmark(wc.model, scene, seed)
            for scene, seed in RESOLVED_CONFIG.study_runs("ladder").get(wc.model, [])
        ],
    output:
        LAYOUT.ladder_dataset(),
    log:
        LAYOUT.log("ladder/{model}/aggregate"),
    conda:
        "../../envs/analysis.yaml"
    script:
        "../scripts/aggregate_ladder.py"


rule speed_accuracy:
    input:
        datasets=lambda wc: readable([LADDER_DATASETS[m] for m in LADDER.rungs], "ladder"),
    output:
        table=LADDER_TABLE.data,
        png=report(LADDER_TABLE.png, category="ladder"),
        pdf=LADDER_TABLE.pdf,
        summary=LADDER_TABLE.summary,
    log:
        LAYOUT.log("ladder/speed_accuracy"),
    conda:
        "../../envs/analysis.yaml"
    params:
        models=list(LADDER.rungs) if LADDER else [],
        reference=LADDER.reference if LADDER else None,
        scenes=list(LADDER.scenes) if LADDER else None,
        tolerance=LADDER.default_tolerance if LADDER else None,
        descriptions=(
            {m: describe(RESOLVED_CONFIG.models[m]) for m in LADDER.rungs} if LADDER else {}
        ),
        beds={m: RESOLVED_CONFIG.models[m].bed_model for m in LADDER.rungs} if LADDER else {},
        convergence=list(LADDER.convergence) if LADDER else [],
        baselines=dict(LADDER.baselines) if LADDER else {},
    script:
        "../scripts/speed_accuracy.py"


rule figure_reference_comparison:
    """Supplement: a rung's Δx(t), Δz(t) against its baseline's (the reference's, or the
    reference's numerics at the rung's intruder), with the nRMSE."""
    input:
        model=lambda wc: readable(LADDER_DATASETS[wc.model], "ladder"),
        reference=lambda wc: readable(LADDER_DATASETS[LADDER.baseline_of(wc.model)], "ladder"),
        table=LADDER_TABLE.data,
    output:
        png=report(LAYOUT.ladder_comparison(), category="ladder"),
        pdf=LAYOUT.ladder_comparison(ext="pdf"),
    log:
        LAYOUT.log("ladder/compare_{model}"),
    conda:
        "../../envs/analysis.yaml"
    script:
        "../scripts/figure_reference_comparison.py"


# the study's target (`snakemake ladder`), named by its section (intruders.studies)
rule:
    name:
        STUDY_TARGETS["ladder"]
    input:
        LADDER_TABLE.png if LADDER else [],
        [LAYOUT.ladder_comparison(m) for m in LADDER.models] if LADDER else [],
