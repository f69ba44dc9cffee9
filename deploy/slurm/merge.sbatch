#!/usr/bin/env bash
#
# Joins the shards OUT/shard-0 ... OUT/shard-(N-1) of an hdi study into OUT/merged and
# fits its regression. deploy/slurm/submit submits it after the array
# (--dependency=afterok:ARRAY_JOB); by hand:
#
#   sbatch --dependency=afterok:ARRAY_JOB --kill-on-invalid-dep=yes \
#       --output=OUT/logs/merge-%j.out \
#       deploy/slurm/merge.sbatch CONFIG OUT N [--preset P] [--set KEY=VALUE]...
#
# with CONFIG and OUT absolute, and the binary in $HDI (exported) or hdi on PATH.
#
# With the same CONFIG, --preset and --set as the array, so that the merge checks every
# shard against the study they describe. A merge that finds runs missing fails (exit 2)
# and lists them; it is whole when it exits 0 and its output says "M of M runs".
#
# One thread and little memory: it reads CSV files and fits a least-squares problem.
#
#SBATCH --job-name=hdi-merge
#SBATCH --cpus-per-task=1
#SBATCH --mem=1G
#SBATCH --time=00:15:00
##SBATCH --partition=PARTITION
##SBATCH --account=ACCOUNT

set -euo pipefail

usage="usage: sbatch merge.sbatch CONFIG OUT N [--preset P] [--set KEY=VALUE]... [--partial]"
if [[ $# -lt 3 ]]; then
    echo "$usage" >&2
    exit 2
fi
config=$1 out=$2 n=$3
shift 3
hdi=${HDI:-hdi}

# The shard folders that exist; a missing one (a task that never started) shows up as
# its runs missing in the merge's error.
shards=()
for ((k = 0; k < n; k++)); do
    if [[ -e $out/shard-$k/study.json ]]; then
        shards+=("$out/shard-$k")
    else
        echo "note: $out/shard-$k holds no study" >&2
    fi
done
if [[ ${#shards[@]} -eq 0 ]]; then
    echo "no shard of $out holds a study: did the array run?" >&2
    exit 2
fi

echo "hdi study merge: ${#shards[@]} of $n shards of $config into $out/merged, $(date -u +%FT%TZ)" >&2
exec "$hdi" study merge --config "$config" "$@" --out "$out/merged" "${shards[@]}"
