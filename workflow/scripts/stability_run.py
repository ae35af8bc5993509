"""Snakemake script: one stability sweep point (past the step bound on purpose)."""

from intruders.config import load_study
from intruders.parallel import relaunch_under_mpi
from intruders.release import release_run
from intruders.stability_sweep import parse_point, sweep_model

relaunch_under_mpi(snakemake)  # noqa: F821  (tasks > 1: on every MPI rank, then exit)

study = load_study(snakemake.config, check_engine=False)  # noqa: F821
wc = snakemake.wildcards  # noqa: F821
sweep = snakemake.config["stability"]  # noqa: F821
e, k = parse_point(wc.point)
model = sweep_model(study.models[wc.base], e, k, float(sweep["t_max_s"]))
release_run(model, study.scenes[sweep["scene"]], int(wc.seed), snakemake.input.bed,  # noqa: F821
            snakemake.output[0], log_path=snakemake.log[0],  # noqa: F821
            extra_attrs={"sweep_E_Pa": e, "sweep_k": k}, enforce_step_bound=False)
