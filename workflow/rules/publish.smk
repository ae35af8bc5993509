# Publishing: copy small products the charts need into studies/ (committed).  Each netCDF gains
# the revision and the config hash that produced it; figures and tables are copied beside it.
# `snakemake publish` runs all three; each part also runs alone, from its own results.

PUBLISH_HASH = config_hash({k: config.get(k) for k in ("models", "scenes", "ladder", "stability")})


rule publish_ladder:
    input:
        # the reference's dataset: its committed copy where there is one (never re-run it here)
        netcdf=[
            ladder_dataset(LADDER.get("reference", "none")),
            RESULTS + "/ladder/speed_accuracy.nc",
        ],
        files=expand(RESULTS + "/ladder/speed_accuracy.{ext}", ext=["png", "pdf", "md"])
        + [RESULTS + f"/ladder/compare_{m}.png" for m in LADDER.get("models", [])],
    output:
        RESULTS + "/published/ladder.txt",
    params:
        config_hash=PUBLISH_HASH,
        target="studies/ladder",
        rename={
            ladder_dataset(
                LADDER.get("reference", "none")
            ): f"{LADDER.get('reference', 'none')}_dataset.nc"
        },
    script:
        "../scripts/publish.py"


rule publish_stability:
    input:
        netcdf=expand(
            RESULTS + "/stability/{base}/stability.nc", base=[SWEEP["base_model"]] if SWEEP else []
        ),
        files=expand(
            RESULTS + "/stability/{base}/{name}",
            base=[SWEEP["base_model"]] if SWEEP else [],
            name=["stability_map.png", "stability_map.pdf", "stability.md"],
        ),
    output:
        RESULTS + "/published/stability.txt",
    params:
        config_hash=PUBLISH_HASH,
        target="studies/stability",
        rename={},
    script:
        "../scripts/publish.py"


rule publish_study:
    """The default study's dataset, report and figures (PNG; the PDFs are regenerated from the
    dataset by `snakemake`), per model in use."""
    input:
        netcdf=expand(RESULTS + "/{model}/dataset.nc", model=STUDY.models_in_use),
        files=[path for model in STUDY.models_in_use for path in figure_targets(model)]
        + [RESULTS + "/model_choice.md"],
    output:
        RESULTS + "/published/study.txt",
    params:
        config_hash=PUBLISH_HASH,
        target="studies/default",
        rename={},
        results=RESULTS,
        pdf=False,
    script:
        "../scripts/publish.py"


rule publish:
    input:
        expand(RESULTS + "/published/{part}.txt", part=["ladder", "stability", "study"]),
