#!/bin/bash
# Merges the shards of monte_carlo_array.sbatch once every array task succeeded (afterok dependency):
#   sbatch --dependency=afterok:JOBID --export=ALL,SHARDS=10,OUT=out/mc benches/slurm/monte_carlo_merge.sbatch
# Exits 2 (job failed) when a shard is missing, incomplete or of another study.
#SBATCH --job-name=inpipe-mc-merge
#SBATCH --cpus-per-task=1
#SBATCH --time=00:10:00
#SBATCH --output=slurm-%j-merge.out
set -euo pipefail
: "${SHARDS:?set SHARDS=N}" "${OUT:?set OUT=output prefix}"
BIN="${MC_BIN:-build/benches/monte_carlo}"
dirs=()
for ((i = 0; i < SHARDS; i++)); do dirs+=("${OUT}/shard_${i}"); done
exec "$BIN" merge "${dirs[@]}" --out "${OUT}/merged"
