# Aggregation of all runs of a model, and the figures drawn from it.


rule aggregate:
    input:
        runs=lambda wildcards: runs_of(wildcards.model),
    output:
        LAYOUT.dataset(),
    log:
        LAYOUT.log("{model}/aggregate"),
    conda:
        "../../envs/analysis.yaml"
    script:
        "../scripts/aggregate.py"


rule model_choice:
    """Which model runs each scene of the study, and why (``model: auto`` asks the ladder)."""
    output:
        res("model_choice.md"),
    log:
        LAYOUT.log("model_choice"),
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
    run:
        lines = ["| scene | model | why |", "| --- | --- | --- |"]
        lines += [f"| {scene} | {model} | {why} |" for scene, model, why in params.rows]
        Path(output[0]).write_text("\n".join(lines) + "\n")
