#!/bin/bash
# One shard of an obstacle sweep per array task (benches/obstacle_sweep, round-robin sharding:
# task i runs the trials k with k mod N == i). Submit with --array=0-(N-1) and SHARDS=N, e.g.
#   sbatch --array=0-9 --export=ALL,SHARDS=10,STUDY=benches/studies/default.yaml,OUT=out/sweep benches/slurm/obstacle_sweep_array.sbatch
# QUICK=1 runs the study's quick heights and seeds (every shard and the merge then hold the quick
# study). A task that is preempted or times out resumes where it stopped when resubmitted (rows.csv).
# benches/slurm/submit.sh submits this and the merge with the logs under OUT/logs/; submitted by
# hand, give --output=OUT/logs/slurm-%A_%a.out (the folder must exist) or the log lands in the
# working directory.
#SBATCH --job-name=inpipe-sweep
#SBATCH --cpus-per-task=2
#SBATCH --time=01:00:00
#SBATCH --output=slurm-%A_%a.out
# Assumed: 2 CPUs and 1 h per shard, as for the Monte Carlo shards (a sweep trial is of the same kind)
set -euo pipefail
: "${SHARDS:?set SHARDS=N, the array size}" "${STUDY:?set STUDY=path/to/study.yaml}" "${OUT:?set OUT=output prefix}"
BIN="${SWEEP_BIN:-build/benches/obstacle_sweep}"
quick=()
if [ "${QUICK:-0}" = 1 ]; then quick=(--quick); fi
exec "$BIN" "$STUDY" "${quick[@]}" --threads "${SLURM_CPUS_PER_TASK:-1}" --shard "${SLURM_ARRAY_TASK_ID}/${SHARDS}" --out "${OUT}/shard_${SLURM_ARRAY_TASK_ID}"
