#!/bin/bash
# One shard of a Monte Carlo study per array task (benches/monte_carlo, round-robin sharding:
# task i runs the trials k with k mod N == i). Submit with --array=0-(N-1) and SHARDS=N, e.g.
#   sbatch --array=0-9 --export=ALL,SHARDS=10,STUDY=benches/studies/monte_carlo.yaml,OUT=out/mc benches/slurm/monte_carlo_array.sbatch
# A task that is preempted or times out resumes where it stopped when resubmitted (rows.csv).
# benches/slurm/submit.sh submits this and the merge with the logs under OUT/logs/; submitted by
# hand, give --output=OUT/logs/slurm-%A_%a.out (the folder must exist) or the log lands in the
# working directory.
#SBATCH --job-name=inpipe-mc
#SBATCH --cpus-per-task=2
#SBATCH --time=01:00:00
#SBATCH --output=slurm-%A_%a.out
# Assumed: 2 CPUs and 1 h per shard; measured here ~0.3-0.45 CPU-s per 10 s trial, so 1 h is ample
set -euo pipefail
: "${SHARDS:?set SHARDS=N, the array size}" "${STUDY:?set STUDY=path/to/study.yaml}" "${OUT:?set OUT=output prefix}"
BIN="${MC_BIN:-build/benches/monte_carlo}"
# TRIALS=N: the study's first N trials instead of its `trials:` (no edit of the file).
trials=()
if [ -n "${TRIALS:-}" ]; then trials=(--trials "$TRIALS"); fi
exec "$BIN" "$STUDY" "${trials[@]}" --threads "${SLURM_CPUS_PER_TASK:-1}" --shard "${SLURM_ARRAY_TASK_ID}/${SHARDS}" --out "${OUT}/shard_${SLURM_ARRAY_TASK_ID}"
