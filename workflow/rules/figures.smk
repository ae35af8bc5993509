# Figures of the paper and the claims report, drawn from each model's dataset.


rule figure_time_series:
    """Paper Figs. 4 (dx), 5 (dz), 8 (dtheta): twins against single intruders."""
    input:
        RESULTS + "/{model}/dataset.nc",
    output:
        png=report(RESULTS + "/{model}/figures/fig{number}_{quantity}.png", category="figures"),
        pdf=RESULTS + "/{model}/figures/fig{number}_{quantity}.pdf",
    wildcard_constraints:
        number="4|5|8",
        quantity="dx|dz|dtheta",
    script:
        "../scripts/figure_time_series.py"


rule figure_trajectories:
    """Paper Fig. 3: paths of the twins, CMTwin, RTwin and Single at x0 = 4 cm."""
    input:
        RESULTS + "/{model}/dataset.nc",
    output:
        png=report(RESULTS + "/{model}/figures/fig3_trajectories.png", category="figures"),
        pdf=RESULTS + "/{model}/figures/fig3_trajectories.pdf",
    script:
        "../scripts/figure_trajectories.py"


rule figure_x0_sweep:
    """Claims 1 and 7: final displacement of a single intruder against x0."""
    input:
        RESULTS + "/{model}/dataset.nc",
    output:
        png=report(RESULTS + "/{model}/figures/x0_sweep.png", category="figures"),
        pdf=RESULTS + "/{model}/figures/x0_sweep.pdf",
    script:
        "../scripts/figure_x0_sweep.py"


rule figure_snapshots:
    """Paper Figs. 2, 6, 7: particles at the paper's times (first seed) and the paths."""
    input:
        run=lambda wc: f"{RESULTS}/{wc.model}/runs/{wc.scene}/seed{STUDY.seeds[0]}.nc",
        snapshots=lambda wc: f"{RESULTS}/{wc.model}/snapshots/{wc.scene}/seed{STUDY.seeds[0]}",
    output:
        png=report(RESULTS + "/{model}/figures/snapshots_{scene}.png", category="figures"),
        pdf=RESULTS + "/{model}/figures/snapshots_{scene}.pdf",
    params:
        width_m=lambda wc: STUDY.models[wc.model].container.width_m,
    script:
        "../scripts/figure_snapshots.py"


rule figure_bed:
    """Supplement: render of the relaxed bed of the first seed."""
    input:
        lambda wc: f"{RESULTS}/{STUDY.models[wc.model].bed_model}/beds/"
        f"seed{STUDY.seeds[0]}/relaxed.data",
    output:
        png=report(RESULTS + "/{model}/figures/figS1_bed.png", category="figures"),
        pdf=RESULTS + "/{model}/figures/figS1_bed.pdf",
    params:
        width_m=lambda wc: STUDY.models[wc.model].container.width_m,
    script:
        "../scripts/figure_bed.py"


rule report:
    """The nine claims of the paper, measured: results/{model}/report.md."""
    input:
        RESULTS + "/{model}/dataset.nc",
    output:
        report(RESULTS + "/{model}/report.md", category="claims"),
    script:
        "../scripts/report.py"
