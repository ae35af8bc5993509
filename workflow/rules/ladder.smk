# The model ladder: each model's runs of the ladder scenes, their error against the reference and
# their cost, the chart, and the choice by data.  Target: `snakemake --cores 2 ladder`.

LADDER_TABLE = LAYOUT.ladder_table()  # its paths (intruders.layout), published by its section


rule aggregate_ladder:
    input:
        runs=lambda wc: study_runs("ladder", wc.model),
        benchmarks=lambda wc: ladder_benchmarks(wc.model),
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
        datasets=lambda wc: [ladder_dataset(m) for m in LADDER.rungs],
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
        model=lambda wc: ladder_dataset(wc.model),
        reference=lambda wc: ladder_dataset(LADDER.baseline_of(wc.model)),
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
