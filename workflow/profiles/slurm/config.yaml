# The cohort workflow on a SLURM cluster, through Snakemake 7.21's own SLURM executor:
#   snakemake -s workflow/Snakefile -d OUTDIR --profile workflow/profiles/slurm --config cohort=/abs/cohort.csv
# Each study is one sbatch job asking for its rule's threads (--cpus-per-task), mem_mb (--mem) and runtime
# (-t, minutes); the cohort's table is made where Snakemake runs. Snakemake itself must keep running (on a login
# node, in screen or tmux, or as a job of its own) until the cohort is done.
# The partition: SLURM's default one, unless given, e.g. --default-resources slurm_partition=short; likewise
# slurm_account=NAME where the cluster wants an account.
slurm: true
# At most this many studies queued or running at once.
jobs: 100
# A job's files can show up late on the login node of a shared file system.
latency-wait: 60
# A study that SLURM stops (its time or memory limit) is reported, and the other studies go on.
keep-going: true
# A study interrupted while Snakemake was stopped runs again.
rerun-incomplete: true
printshellcmds: true
# Snakemake 7.21 asks SLURM (sacct, then scontrol) once per job per check: one check a second at most. (Above 1
# it falls back to a check every 33 s.)
max-status-checks-per-second: 1
