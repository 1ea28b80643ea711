#!/bin/bash
# Merges the shards of obstacle_sweep_array.sbatch once every array task succeeded (afterok dependency):
#   sbatch --dependency=afterok:JOBID --export=ALL,SHARDS=10,OUT=out/sweep benches/slurm/obstacle_sweep_merge.sbatch
# Run it from the directory the shards ran in: the merge reads the study file again (its path is in
# each shard.meta) to write the report. Exits 2 (job failed) when a shard is missing, incomplete, of
# another study, or the study file changed since the shards ran.
#SBATCH --job-name=inpipe-sweep-merge
#SBATCH --cpus-per-task=1
#SBATCH --time=00:10:00
#SBATCH --output=slurm-%j-merge.out
set -euo pipefail
: "${SHARDS:?set SHARDS=N}" "${OUT:?set OUT=output prefix}"
BIN="${SWEEP_BIN:-build/benches/obstacle_sweep}"
dirs=()
for ((i = 0; i < SHARDS; i++)); do dirs+=("${OUT}/shard_${i}"); done
exec "$BIN" merge "${dirs[@]}" --out "${OUT}/merged"
