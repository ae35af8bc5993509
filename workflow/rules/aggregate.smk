# Aggregation of the default study's runs of a model, and which model runs each scene.

from intruders.store.committed import stopped_models


rule aggregate:
    input:
        # the default study's runs of the model only (another study's are that study's)
        runs=lambda wc: readable(
            LAYOUT.runs(wc.model, RESOLVED_CONFIG.default_runs(wc.model)), "run"
        ),
    output:
        LAYOUT.dataset(),
    log:
        LAYOUT.log("{model}/aggregate"),
    conda:
        "../../envs/analysis.yaml"
    script:
        "../scripts/aggregate.py"


rule model_choice:
    """Which model runs each scene of the study, and why (``model: auto`` asks the ladder), with
    the error the ladder measured of each model against its reference."""
    input:
        ladder=committed_table("ladder"),
    output:
        LAYOUT.model_choice(),
    log:
        LAYOUT.log("model_choice"),
    conda:
        "../../envs/analysis.yaml"
    params:
        rows=[
            (
                scene,
                *RESOLVED_CONFIG.scene_models.get(
                    scene, (", ".join(RESOLVED_CONFIG.study_models), "the study's models")
                ),
            )
            for scene in RESOLVED_CONFIG.study_scenes
        ],
        stand_ins=LADDER_STAND_INS,
        # rungs a committed run shows stopped on a guard (read where this job is planned)
        stopped=lambda wildcards: sorted(
            stopped_models(COMMITTED_RUNS, RESOLVED_CONFIG.study_scenes)
        ),
    script:
        "../scripts/model_choice.py"
