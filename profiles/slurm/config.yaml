# snakemake --profile profiles/slurm : every job becomes a SLURM job (snakemake-executor-plugin-slurm).
# Measured on a single-node SLURM 22.05 here: without an accounting database the plugin's default
# status command (sacct) hangs, hence squeue and no account.
executor: slurm
jobs: 50
latency-wait: 30
retries: 1
slurm-status-command: squeue
slurm-no-account: true
default-resources:
  slurm_partition: debug
  runtime: 600        # minutes
  mem_mb: 2000
  cpus_per_task: 1
