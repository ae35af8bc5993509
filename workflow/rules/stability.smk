# The stability study: the sweep's scene released at each (stiffness, steps per contact) point on
# the base model's relaxed beds, then the map.  Target: `snakemake --cores 2 stability`.

SWEEP = config.get("stability", {})


def sweep_points():
    from intruders.stability_sweep import point_name

    return [
        point_name(e, k)
        for e in SWEEP.get("youngs_modulus_Pa", [])
        for k in SWEEP.get("steps_per_contact", [])
    ]


rule stability_run:
    input:
        bed=RESULTS + "/{base}/beds/seed{seed}/relaxed.data",
    output:
        RESULTS + "/stability/{base}/{point}/seed{seed}.nc",
    log:
        RESULTS + "/logs/stability/{base}/{point}/seed{seed}.log",
    benchmark:
        RESULTS + "/benchmarks/stability/{base}/{point}/seed{seed}.tsv"
    wildcard_constraints:
        point=r"E[0-9.e+\-]+_k[0-9.]+",
    script:
        "../scripts/stability_run.py"


rule stability_map:
    input:
        expand(
            RESULTS + "/stability/{{base}}/{point}/seed{seed}.nc",
            point=sweep_points(),
            seed=SWEEP.get("seeds", [1]),
        ),
    output:
        data=RESULTS + "/stability/{base}/stability.nc",
        png=RESULTS + "/stability/{base}/stability_map.png",
        pdf=RESULTS + "/stability/{base}/stability_map.pdf",
        summary=RESULTS + "/stability/{base}/stability.md",
    script:
        "../scripts/stability_map.py"


rule stability:
    input:
        expand(
            RESULTS + "/stability/{base}/stability_map.png",
            base=[SWEEP["base_model"]] if SWEEP else [],
        ),
