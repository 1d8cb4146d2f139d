#!/usr/bin/env bash
# Writes SWEEP_DIR/jobs.sbatch: a Slurm job array over SWEEP_DIR/jobs.txt,
# array task N running line N (one walk job per task, one CPU each).
#
#   samples/sweep-sbatch.sh SWEEP_DIR
#   sbatch --wait SWEEP_DIR/jobs.sbatch      # options given here win: --partition, --time, --array=1-45%10
#
# The jobs' paths are absolute: SWEEP_DIR and the tools must be on a folder
# every node sees at the same path. Slurm's own output of task N goes to
# SWEEP_DIR/parts/slurm-N.out.
set -euo pipefail
[ $# -eq 1 ] || { echo "usage: sweep-sbatch.sh SWEEP_DIR" >&2; exit 1; }
sweep=$(cd "$1" && pwd)
jobs=$sweep/jobs.txt
count=$(wc -l < "$jobs")
[ "$count" -gt 0 ] || { echo "sweep-sbatch.sh: $jobs: no jobs" >&2; exit 1; }
cat > "$sweep/jobs.sbatch.tmp" <<SCRIPT
#!/bin/bash
# Slurm job array over $jobs: task N runs its line N.
#SBATCH --job-name=$(basename "$sweep")
#SBATCH --array=1-$count
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --output=$sweep/parts/slurm-%a.out
set -euo pipefail
job=\$(sed -n "\${SLURM_ARRAY_TASK_ID}p" $(printf %q "$jobs"))
[ -n "\$job" ] || { echo "no line \$SLURM_ARRAY_TASK_ID in $jobs" >&2; exit 1; }
exec bash -c "\$job"
SCRIPT
mv "$sweep/jobs.sbatch.tmp" "$sweep/jobs.sbatch"
