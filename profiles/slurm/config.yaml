# snakemake --profile profiles/slurm : every job but the local rules (Snakefile) becomes a SLURM
# job through snakemake-executor-plugin-slurm (the `cluster` extra installs it).  What each job
# asks for (tasks, mpi, runtime, mem_mb) comes from the rules: intruders.schedule.cluster sizes the LAMMPS
# jobs per model from measured benchmarks or estimates; the light jobs take default-resources.
# Tested for real against a single-node SLURM 22.05 (tests/test_slurm.py).
executor: slurm
jobs: 100                   # SLURM jobs queued or running at once
retries: 2                  # a job killed for time or memory comes back with attempt x as much
keep-going: true            # a failed job stops only what depends on it
rerun-incomplete: true
latency-wait: 60            # shared file systems show a job's outputs late
printshellcmds: true
# Status checks without an accounting database: sacct hangs or finds nothing there, squeue shows
# a finished job for MinJobAge seconds (300 by default), longer than the check interval (20 s,
# growing by 10 s while nothing finishes, at most 180 s).
slurm-status-command: squeue
slurm-init-seconds-before-status-checks: 20
slurm-no-account: true      # or remove it and set slurm_account below
slurm-keep-successful-logs: true   # .snakemake/slurm_logs/rule_<rule>/<wildcards>/<jobid>.log
default-resources:
  runtime: 30               # minutes
  mem_mb: 2000
  cpus_per_task: 1
  # slurm_partition: <name>  # without it, the cluster's default partition
  # slurm_account: <name>
