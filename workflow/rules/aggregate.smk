# Aggregation of all runs of a model, and the figures drawn from it.


rule aggregate:
    input:
        runs=lambda wildcards: runs_of(wildcards.model),
    output:
        RESULTS + "/{model}/dataset.nc",
    log:
        RESULTS + "/logs/{model}/aggregate.log",
    script:
        "../scripts/aggregate.py"
