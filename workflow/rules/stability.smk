# The stability study: the sweep's scene released by every (stiffness, steps per contact) point
# of each swept model (`base_model`, then `also`),
# each an ordinary model of its own (intruders.studies.stability.section) released by the ordinary
# `release` rule on the base model's relaxed beds, then the map.
# Target: `snakemake --cores 2 stability`.

# each base's paths (intruders.layout), published by its section
STABILITY_MAP = LAYOUT.stability_map()


rule stability_map:
    input:
        lambda wc: [
            path
            for point in RESOLVED_CONFIG.section("stability").points_of(wc.base)
            for path in study_runs("stability", point)
        ],
    output:
        data=STABILITY_MAP.data,
        png=STABILITY_MAP.png,
        pdf=STABILITY_MAP.pdf,
        summary=STABILITY_MAP.summary,
    log:
        LAYOUT.log("stability/{base}/map"),
    conda:
        "../../envs/analysis.yaml"
    script:
        "../scripts/stability_map.py"


# the study's target (`snakemake stability`), named by its section (intruders.studies)
rule:
    name:
        STUDY_TARGETS["stability"]
    input:
        [
            LAYOUT.stability_map(base).png
            for section in [RESOLVED_CONFIG.section("stability")]
            if section
            for base in section.base_models
        ],
