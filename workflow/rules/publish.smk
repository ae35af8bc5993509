# Publishing: copy small products the charts need into studies/ (committed).  Each netCDF gains
# the revision and the config hash that produced it; figures and tables are copied beside it.
# `snakemake publish` runs all three; each part also runs alone, from its own results.
# The destinations are in the source tree and deliberately not outputs (Snakemake would delete
# committed files before a run); they are Paths, not path strings, for that reason.


rule publish_ladder:
    input:
        # the reference's dataset: its committed copy where there is one (never re-run it here)
        netcdf=[
            ladder_dataset(LADDER.get("reference", "none")),
            res("ladder/speed_accuracy.nc"),
        ],
        files=expand(res("ladder/speed_accuracy.{ext}"), ext=["png", "pdf", "md"])
        + [f"{RESULTS}/ladder/compare_{m}.png" for m in LADDER.get("models", [])],
    output:
        res("published/ladder.txt"),
    log:
        res("logs/publish/ladder.log"),
    conda:
        "../../envs/analysis.yaml"
    params:
        config_hash=PUBLISH_HASH,
        target=Path("studies", "ladder"),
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
            res("stability/{base}/stability.nc"), base=[SWEEP["base_model"]] if SWEEP else []
        ),
        files=expand(
            res("stability/{base}/{name}"),
            base=[SWEEP["base_model"]] if SWEEP else [],
            name=["stability_map.png", "stability_map.pdf", "stability.md"],
        ),
    output:
        res("published/stability.txt"),
    log:
        res("logs/publish/stability.log"),
    conda:
        "../../envs/analysis.yaml"
    params:
        config_hash=PUBLISH_HASH,
        target=Path("studies", "stability"),
        rename={},
    script:
        "../scripts/publish.py"


rule publish_sensitivity:
    input:
        netcdf=expand(res("sensitivity/{base}/sensitivity.nc"), base=SENSITIVITY_BASE),
        files=expand(
            res("sensitivity/{base}/{name}"),
            base=SENSITIVITY_BASE,
            name=["sensitivity.png", "sensitivity.pdf", "sensitivity.md"],
        ),
    output:
        res("published/sensitivity.txt"),
    log:
        res("logs/publish/sensitivity.log"),
    conda:
        "../../envs/analysis.yaml"
    params:
        config_hash=PUBLISH_HASH,
        target=Path("studies", "sensitivity"),
        rename={},
    script:
        "../scripts/publish.py"


rule publish_calibration:
    input:
        netcdf=[res("calibration/calibration.nc")],
        files=expand(
            res("calibration/{name}"),
            name=["calibration.png", "calibration.pdf", "calibration.md"],
        ),
    output:
        res("published/calibration.txt"),
    log:
        res("logs/publish/calibration.log"),
    conda:
        "../../envs/analysis.yaml"
    params:
        config_hash=PUBLISH_HASH,
        target=Path("studies", "calibration"),
        rename={},
    script:
        "../scripts/publish.py"


rule publish_slab:
    input:
        netcdf=[res("slab/slab.nc")],
        files=expand(res("slab/{name}"), name=["slab.png", "slab.pdf", "slab.md"]),
    output:
        res("published/slab.txt"),
    log:
        res("logs/publish/slab.log"),
    conda:
        "../../envs/analysis.yaml"
    params:
        config_hash=PUBLISH_HASH,
        target=Path("studies", "slab"),
        rename={},
    script:
        "../scripts/publish.py"


rule publish_study:
    """The default study's dataset, report and figures (PNG; the PDFs are regenerated from the
    dataset by `snakemake`), per model in use."""
    input:
        netcdf=expand(res("{model}/dataset.nc"), model=STUDY.models_in_use),
        files=[path for model in STUDY.models_in_use for path in figure_targets(model)]
        + [res("model_choice.md")],
    output:
        res("published/study.txt"),
    log:
        res("logs/publish/study.log"),
    conda:
        "../../envs/analysis.yaml"
    params:
        config_hash=PUBLISH_HASH,
        target=Path("studies", "default"),
        rename={},
        mirror=True,
        pdf=False,
    script:
        "../scripts/publish.py"


rule publish:
    input:
        expand(
            res("published/{part}.txt"),
            part=["ladder", "stability", "study"]
            + (["sensitivity"] if SENSITIVITY_BASE else [])
            + (["calibration"] if STUDY.calibration else [])
            + (["slab"] if STUDY.slab_study else []),
        ),
