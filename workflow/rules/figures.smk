# Figures of the paper and the claims report, drawn from each model's dataset.


rule figure_time_series:
    """Paper Figs. 4 (dx), 5 (dz), 8 (dtheta): twins against single intruders."""
    input:
        lambda wc: readable(LAYOUT.dataset(wc.model), "dataset"),
    output:
        png=report(
            LAYOUT.figure(name="fig{number}_{quantity}.png"),
            category="figures",
            caption="../report/figure.rst",
        ),
        pdf=LAYOUT.figure(name="fig{number}_{quantity}.pdf"),
    log:
        LAYOUT.log("{model}/figures/fig{number}_{quantity}"),
    wildcard_constraints:
        number="4|5|8",
        quantity="dx|dz|dtheta",
    conda:
        "../../envs/analysis.yaml"
    script:
        "../scripts/figure_time_series.py"


rule figure_trajectories:
    """Paper Fig. 3: paths of the twins, CMTwin, RTwin and Single at x0 = 4 cm."""
    input:
        lambda wc: readable(LAYOUT.dataset(wc.model), "dataset"),
    output:
        png=report(
            LAYOUT.figure(name="fig3_trajectories.png"),
            category="figures",
            caption="../report/figure.rst",
        ),
        pdf=LAYOUT.figure(name="fig3_trajectories.pdf"),
    log:
        LAYOUT.log("{model}/figures/fig3_trajectories"),
    conda:
        "../../envs/analysis.yaml"
    script:
        "../scripts/figure_trajectories.py"


rule figure_x0_sweep:
    """Claims 1 and 7: final displacement of a single intruder against x0."""
    input:
        lambda wc: readable(LAYOUT.dataset(wc.model), "dataset"),
    output:
        png=report(
            LAYOUT.figure(name="x0_sweep.png"), category="figures", caption="../report/figure.rst"
        ),
        pdf=LAYOUT.figure(name="x0_sweep.pdf"),
    log:
        LAYOUT.log("{model}/figures/x0_sweep"),
    conda:
        "../../envs/analysis.yaml"
    script:
        "../scripts/figure_x0_sweep.py"


rule figure_snapshots:
    """Paper Figs. 2, 6, 7: particles at the paper's times (first seed) and the paths."""
    input:
        run=lambda wc: LAYOUT.run(wc.model, wc.scene, RESOLVED_CONFIG.seeds[0]),
        snapshots=lambda wc: LAYOUT.snapshots(wc.model, wc.scene, RESOLVED_CONFIG.seeds[0]),
    output:
        png=report(
            LAYOUT.figure(name="snapshots_{scene}.png"),
            category="figures",
            caption="../report/figure.rst",
        ),
        pdf=LAYOUT.figure(name="snapshots_{scene}.pdf"),
    log:
        LAYOUT.log("{model}/figures/snapshots_{scene}"),
    conda:
        "../../envs/analysis.yaml"
    params:
        width_m=lambda wc: RESOLVED_CONFIG.models[wc.model].container.width_m,
    script:
        "../scripts/figure_snapshots.py"


rule figure_bed:
    """Supplement: render of the relaxed bed of the first seed."""
    input:
        lambda wc: bed_file(
            RESOLVED_CONFIG.models[wc.model].bed_model, RESOLVED_CONFIG.seeds[0], "relaxed.data"
        ),
    output:
        png=report(
            LAYOUT.figure(name="figS1_bed.png"),
            category="figures",
            caption="../report/figure.rst",
        ),
        pdf=LAYOUT.figure(name="figS1_bed.pdf"),
    log:
        LAYOUT.log("{model}/figures/figS1_bed"),
    conda:
        "../../envs/analysis.yaml"
    params:
        width_m=lambda wc: RESOLVED_CONFIG.models[wc.model].container.width_m,
    script:
        "../scripts/figure_bed.py"


rule report:
    """The claims of the paper, measured: results/{model}/report.md, with the committed
    calibration's and ladder's tables (where present) saying how far to trust the model."""
    input:
        dataset=lambda wc: readable(LAYOUT.dataset(wc.model), "dataset"),
        calibration=committed_table("calibration"),
        ladder=committed_table("ladder"),
    output:
        md=LAYOUT.report(),
        html=report(LAYOUT.claims_html(), category="claims", caption="../report/claims.rst"),
    log:
        LAYOUT.log("{model}/report"),
    conda:
        "../../envs/analysis.yaml"
    params:
        stand_in=lambda wc: LADDER_STAND_INS.get(wc.model),
    script:
        "../scripts/report.py"
