#!/usr/bin/env bash
#
# One shard of an hdi study as one task of a Slurm job array: task K of an array
# numbered 0 to N-1 runs shard K/N of the design into OUT/shard-K. deploy/slurm/submit
# submits it (docs/cluster.md); by hand:
#
#   sbatch --array=0-7 --output=OUT/logs/array-%A_%a.out \
#       deploy/slurm/study-array.sbatch CONFIG OUT 8 [--preset P] [--set KEY=VALUE]...
#
# with CONFIG and OUT absolute, and the binary in $HDI (exported) or hdi on PATH.
#
# A task that runs again (resubmitted, requeued) resumes its shard: OUT/shard-K keeps
# every run it finished, and hdi skips them ("N already done" in the task's output).
# The shard is K/N from the task id and the N given here, not from
# SLURM_ARRAY_TASK_COUNT, so that resubmitting only some tasks (--array=3,7) gives each
# its own shard again.
#
# Edit the lines below for your cluster; a line starting '##' is off (remove one '#').
# Options on the sbatch command line (or SBATCH_* variables) override them.
#
# Threads: hdi runs one worker a CPU of --cpus-per-task (it reads SLURM_CPUS_PER_TASK).
# Memory: one worker holds one run (its disk grid); docs/cluster.md has measurements.
# Time: a shard holds 1/N of the design's runs; a run of studies/table1.toml takes
# 0.42 CPU-seconds on average, at most some 2.5 s on one core (docs/cluster.md).
#
#SBATCH --job-name=hdi-study
#SBATCH --cpus-per-task=4
#SBATCH --mem-per-cpu=500M
#SBATCH --time=01:00:00
##SBATCH --partition=PARTITION
##SBATCH --account=ACCOUNT
#SBATCH --open-mode=append

set -euo pipefail

usage="usage: sbatch --array=0-(N-1) study-array.sbatch CONFIG OUT N [--preset P] [--set KEY=VALUE]... [--retry-failed]"
if [[ $# -lt 3 ]]; then
    echo "$usage" >&2
    exit 2
fi
config=$1 out=$2 n=$3
shift 3
if [[ -z ${SLURM_ARRAY_TASK_ID:-} ]]; then
    echo "not a task of a job array (no SLURM_ARRAY_TASK_ID): $usage" >&2
    exit 2
fi
k=$SLURM_ARRAY_TASK_ID
hdi=${HDI:-hdi}

echo "hdi study: shard $k/$n of $config into $out/shard-$k;" \
    "task ${SLURM_ARRAY_JOB_ID:-?}_$k on $(hostname), ${SLURM_CPUS_PER_TASK:-all} CPUs," \
    "$(date -u +%FT%TZ)" >&2
exec "$hdi" study --quiet --config "$config" --out "$out/shard-$k" --shard "$k/$n" "$@"
