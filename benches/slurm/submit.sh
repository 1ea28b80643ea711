#!/bin/bash
# Submits a sharded study to Slurm: the array job (one shard per task) and its merge job, with every
# log under the study's output folder (OUT/logs/slurm-<job>_<task>.out, OUT/logs/slurm-<job>-merge.out).
#   benches/slurm/submit.sh monte_carlo STUDY.yaml OUT SHARDS [TRIALS]
#   benches/slurm/submit.sh obstacle_sweep STUDY.yaml OUT SHARDS        (QUICK=1 for the quick study)
# TRIALS overrides a Monte Carlo study's trial count without editing the file (every shard and the
# merge agree: shard.meta records it). Run from the repository root, as the scripts' binaries are
# relative to it (MC_BIN, SWEEP_BIN override them). Prints the two job ids and, for a merge left
# pending by a cancelled task (README.md), the command that mends it. SBATCH names the sbatch to use.
set -euo pipefail
usage="usage: benches/slurm/submit.sh monte_carlo|obstacle_sweep STUDY.yaml OUT SHARDS [TRIALS]"
[ $# -ge 4 ] && [ $# -le 5 ] || { echo "$usage" >&2; exit 2; }
kind=$1 study=$2 out=$3 shards=$4 trials=${5:-}
case "$kind" in
  monte_carlo | obstacle_sweep) ;;
  *) echo "submit.sh: unknown study kind '$kind'; $usage" >&2; exit 2 ;;
esac
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || { echo "submit.sh: SHARDS must be a positive integer, got '$shards'" >&2; exit 2; }
if [ -n "$trials" ]; then
  [ "$kind" = monte_carlo ] || { echo "submit.sh: TRIALS is for monte_carlo only (a sweep's count is its study's)" >&2; exit 2; }
  [[ "$trials" =~ ^[1-9][0-9]*$ ]] || { echo "submit.sh: TRIALS must be a positive integer, got '$trials'" >&2; exit 2; }
fi
[ -f "$study" ] || { echo "submit.sh: no study file '$study'" >&2; exit 2; }
here=$(dirname "$0")
sbatch=${SBATCH:-sbatch}
# Slurm does not create the folder of --output: make it before submitting.
mkdir -p "$out/logs"
env="ALL,SHARDS=$shards,STUDY=$study,OUT=$out,TRIALS=$trials,QUICK=${QUICK:-0}"
array=$("$sbatch" --parsable --array="0-$((shards - 1))" --output="$out/logs/slurm-%A_%a.out" --export="$env" \
        "$here/${kind}_array.sbatch")
array=${array%%;*}  # --parsable prints "jobid[;cluster]"
merge=$("$sbatch" --parsable --dependency="afterok:$array" --output="$out/logs/slurm-%j-merge.out" --export="$env" \
        "$here/${kind}_merge.sbatch")
merge=${merge%%;*}
echo "array job $array ($shards shards), merge job $merge; logs in $out/logs/"
echo "if a task is cancelled and resubmitted as job NEW: scontrol update JobId=$merge Dependency=afterok:NEW"
