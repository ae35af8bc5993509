# The model ladder: each model's runs of the ladder scenes, their error against the reference and
# their cost, the chart, and the choice by data.  Target: `snakemake --cores 2 ladder`.

LADDER = STUDY.ladder


def ladder_runs(model):
    return [
        f"{RESULTS}/{model}/runs/{scene}/seed{seed}.nc"
        for scene in LADDER["scenes"]
        for seed in LADDER["seeds"]
    ]


def ladder_benchmarks(model):
    return [
        f"{RESULTS}/benchmarks/{model}/release/{scene}/seed{seed}.tsv"
        for scene in LADDER["scenes"]
        for seed in LADDER["seeds"]
    ]


def ladder_dataset(model):
    """A model's ladder dataset; the reference's committed copy stands in when present."""
    committed = config.get("ladder", {}).get("reference_dataset")
    if model == LADDER["reference"] and committed and Path(committed).exists():
        return committed
    return f"{RESULTS}/ladder/{model}/dataset.nc"


rule aggregate_ladder:
    input:
        runs=lambda wc: ladder_runs(wc.model),
        benchmarks=lambda wc: ladder_benchmarks(wc.model),
    output:
        RESULTS + "/ladder/{model}/dataset.nc",
    script:
        "../scripts/aggregate_ladder.py"


rule speed_accuracy:
    input:
        datasets=lambda wc: [ladder_dataset(m) for m in STUDY.ladder_models],
    output:
        table=RESULTS + "/ladder/speed_accuracy.nc",
        png=report(RESULTS + "/ladder/speed_accuracy.png", category="ladder"),
        pdf=RESULTS + "/ladder/speed_accuracy.pdf",
        summary=RESULTS + "/ladder/speed_accuracy.md",
    params:
        models=list(STUDY.ladder_models),
        reference=LADDER.get("reference"),
        scenes=LADDER.get("scenes"),
        tolerance=config.get("ladder", {}).get("default_tolerance", 0.1),
    script:
        "../scripts/speed_accuracy.py"


rule figure_reference_comparison:
    """Supplement: a rung's Δx(t), Δz(t) against the reference's, with the nRMSE."""
    input:
        model=lambda wc: ladder_dataset(wc.model),
        reference=lambda wc: ladder_dataset(LADDER["reference"]),
        table=RESULTS + "/ladder/speed_accuracy.nc",
    output:
        png=report(RESULTS + "/ladder/compare_{model}.png", category="ladder"),
        pdf=RESULTS + "/ladder/compare_{model}.pdf",
    script:
        "../scripts/figure_reference_comparison.py"


rule ladder:
    input:
        RESULTS + "/ladder/speed_accuracy.png" if LADDER else [],
        [RESULTS + f"/ladder/compare_{m}.png" for m in LADDER.get("models", [])],
