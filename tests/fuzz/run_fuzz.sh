#!/usr/bin/env bash
# ctest's short libFuzzer run of one harness (README.md here, "What ctest runs"):
#   run_fuzz.sh FUZZER RUNS MAX_SECONDS SCRATCH_DIR [libFuzzer options...]
# runs FUZZER with seed 1 for RUNS inputs, with -max_total_time=MAX_SECONDS as a backstop, and
# fails unless the fuzzer exited 0 having executed all RUNS inputs: libFuzzer exits 0 when the
# time limit stops it early, and a run that did not try its whole count must not pass.
set -uo pipefail
if [ $# -lt 4 ]; then echo "usage: run_fuzz.sh FUZZER RUNS MAX_SECONDS SCRATCH_DIR [options...]" >&2; exit 2; fi
fuzzer=$1 runs=$2 max=$3 scratch=$4
shift 4
log=$(mktemp)
trap 'rm -f "$log"' EXIT
start=$SECONDS
INPIPE_FUZZ_SCRATCH=$scratch "$fuzzer" -seed=1 -runs="$runs" -max_total_time="$max" -print_final_stats=1 "$@" 2>&1 | tee "$log"
rc=${PIPESTATUS[0]}
done_runs=$(sed -n 's/^stat::number_of_executed_units: *\([0-9]*\).*/\1/p' "$log" | tail -n 1)
name=${fuzzer##*/}
if [ "$rc" -ne 0 ]; then
  echo "run_fuzz.sh: $name exited $rc (a finding: see the report above and the artifact it names)" >&2
  exit 1
fi
if [ -z "$done_runs" ] || [ "$done_runs" -lt "$runs" ]; then
  echo "run_fuzz.sh: $name stopped after ${done_runs:-?} of $runs inputs: -max_total_time=$max s reached" >&2
  exit 1
fi
echo "run_fuzz.sh: $name ran $done_runs inputs in $((SECONDS - start)) s"
