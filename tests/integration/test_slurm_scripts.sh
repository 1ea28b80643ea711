#!/bin/bash
# benches/slurm as a user runs it, without a cluster: submit.sh against a stand-in sbatch that records
# its arguments (logs under OUT/logs, the merge's afterok on the array job, TRIALS passed on, the
# mending command printed, bad arguments exit 2), then the Monte Carlo array and merge scripts as
# plain shell scripts with SLURM_ARRAY_TASK_ID set and TRIALS=3, whose merged trials.csv must be
# the single process's byte for byte.
#   test_slurm_scripts.sh REPO MC_BIN WORK_DIR
set -euo pipefail
repo=$1 mc=$2 work=$3
fail() { echo "test_slurm_scripts: FAILED: $*" >&2; exit 1; }
rm -rf "$work"
mkdir -p "$work/bin"
cd "$work"
cat > study.yaml <<'YAML'
name: slurm_tiny_mc
seed: 11
trials: 6
base_scenario:
  inline:
    name: tiny_base
    pipe: {inner_diameter_in: 14, length_m: 2}
    goal: {distance_m: 0.25, speed_mps: 0.2, acceleration_mps2: 0.2, timeout_s: 6}
    start: {axial_position_m: 0.5, settle_s: 0.5}
parameters:
  - {field: robot.wheel_friction, distribution: uniform, low: 0.5, high: 0.7, source: assumed, note: test}
YAML
cat > bin/sbatch <<'SH'
#!/bin/bash
n=$(( $(cat "$SBATCH_LOG.count" 2>/dev/null || echo 99) + 1 ))
echo "$n" > "$SBATCH_LOG.count"
echo "$*" >> "$SBATCH_LOG"
echo "$n;cluster"
SH
chmod +x bin/sbatch
export SBATCH_LOG="$work/sbatch.log"

out=$(SBATCH="$work/bin/sbatch" "$repo/benches/slurm/submit.sh" monte_carlo study.yaml res 2 3)
[ -d res/logs ] || fail "submit.sh did not create res/logs"
grep -q -- "--array=0-1 --output=res/logs/slurm-%A_%a.out" sbatch.log || fail "array job's log not under res/logs: $(cat sbatch.log)"
grep -q -- "TRIALS=3" sbatch.log || fail "TRIALS not exported: $(cat sbatch.log)"
grep -q -- "--dependency=afterok:100 --output=res/logs/slurm-%j-merge.out" sbatch.log || fail "merge job: $(cat sbatch.log)"
grep -q "monte_carlo_merge.sbatch" sbatch.log || fail "no merge submitted"
echo "$out" | grep -q "scontrol update JobId=101 Dependency=afterok:NEW" || fail "no mending command: $out"
for bad in "monte_carlo study.yaml res 0" "fly study.yaml res 2" "obstacle_sweep study.yaml res 2 5" "monte_carlo missing.yaml res 2"; do
  set +e
  SBATCH="$work/bin/sbatch" "$repo/benches/slurm/submit.sh" $bad > /dev/null 2>&1
  code=$?
  set -e
  [ "$code" = 2 ] || fail "submit.sh $bad exited $code, expected 2"
done

# The array and merge scripts themselves, task by task.
for i in 0 1; do
  SLURM_ARRAY_TASK_ID=$i SHARDS=2 STUDY=study.yaml OUT=res TRIALS=3 MC_BIN="$mc" \
    bash "$repo/benches/slurm/monte_carlo_array.sbatch" > "res/logs/task_$i.out" 2>&1 || fail "array task $i: $(cat res/logs/task_$i.out)"
done
SHARDS=2 OUT=res MC_BIN="$mc" bash "$repo/benches/slurm/monte_carlo_merge.sbatch" > res/logs/merge.out 2>&1 ||
  fail "merge: $(cat res/logs/merge.out)"
"$mc" study.yaml --trials 3 --out single > /dev/null
cmp res/merged/trials.csv single/trials.csv || fail "merged trials.csv differs from the single run's"
[ "$(($(wc -l < res/merged/trials.csv) - 1))" = 3 ] || fail "merged trials.csv does not hold 3 trials"
echo "test_slurm_scripts: passed"
