# The stability study: the sweep's scene released at each (stiffness, steps per contact) point on
# the base model's relaxed beds, then the map.  Target: `snakemake --cores 2 stability`.


rule stability_run:
    input:
        bed=res("{base}/beds/seed{seed}/relaxed.data"),
    output:
        res("stability/{base}/{point}/seed{seed}.nc"),
    log:
        res("logs/stability/{base}/{point}/seed{seed}.log"),
    benchmark:
        res("benchmarks/stability/{base}/{point}/seed{seed}.tsv")
    wildcard_constraints:
        point=r"E[0-9.e+\-]+_k[0-9.]+",
    conda:
        "../../envs/lammps.yaml"
    resources:
        **lammps_resources("stability_run"),
    script:
        "../scripts/stability_run.py"


rule stability_map:
    input:
        expand(
            res("stability/{{base}}/{point}/seed{seed}.nc"),
            point=sweep_points(),
            seed=SWEEP.get("seeds", [1]),
        ),
    output:
        data=res("stability/{base}/stability.nc"),
        png=res("stability/{base}/stability_map.png"),
        pdf=res("stability/{base}/stability_map.pdf"),
        summary=res("stability/{base}/stability.md"),
    log:
        res("logs/stability/{base}/map.log"),
    conda:
        "../../envs/analysis.yaml"
    script:
        "../scripts/stability_map.py"


rule stability:
    input:
        expand(
            res("stability/{base}/stability_map.png"),
            base=[SWEEP["base_model"]] if SWEEP else [],
        ),
