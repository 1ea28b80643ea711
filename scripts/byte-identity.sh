#!/usr/bin/env bash
# Byte-identity check for refactors that must not change behaviour: runs the catalog scenarios and
# the quick studies with two builds and compares every output file byte for byte.
#
#   scripts/byte-identity.sh run BUILD_DIR OUT_DIR    write the outputs of BUILD_DIR's binaries
#   scripts/byte-identity.sh compare REF_DIR NEW_DIR  compare two such output folders (exit 1 on any
#                                                     difference, listing the files)
#   scripts/byte-identity.sh check REV [BUILD_DIR]    build REV (a commit) in a worktree kept in
#                                                     ${TMPDIR:-/tmp}/inpipe-ref-REV, run both it
#                                                     and BUILD_DIR (default: build), and compare
#
# Both builds read the same input files (this checkout's benches/, pipes/, obstacles/, robots/),
# and write into folders of the same relative layout. Before comparing, what depends on the clock
# or on where things live is normalised (see run_outputs): wall times (the studies' run-info.json is
# dropped), the replay commands' path to the binary, the checkout's path, and the resume journal
# rows.csv.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

usage() { sed -n '2,13p' "$0" >&2; exit 2; }

# The scenarios: every catalog file with its own rescue mode at seeds 1 and 2, and the rescue
# demo in every mode.
run_outputs() {
  local build out
  build=$(cd "$1" && pwd)
  out=$2
  local bin="$build/inpipe"
  [ -x "$bin" ] || { echo "byte-identity: no $bin" >&2; exit 2; }
  mkdir -p "$out"
  out=$(cd "$out" && pwd)
  (
    cd "$out"
    for f in "$root"/benches/scenarios/*.yaml; do
      n=$(basename "$f" .yaml)
      for seed in 1 2; do
        "$bin" run "$f" --seed "$seed" --out "runs/$n-s$seed" --quiet >/dev/null
      done
    done
    for mode in off reactive predictive; do
      "$bin" run "$root/benches/scenarios/rescue_demo.yaml" --rescue "$mode" --out "runs/rescue_demo-$mode" --quiet >/dev/null
    done
    "$bin" statics --json > statics.json
    "$bin" torques --quick --json > torques.json
    # The quick studies: the default sweep and two companions on 2 threads, Monte Carlo on 2
    # threads and as two merged shards.
    for s in default crown_step nine_inch; do
      "$build/benches/obstacle_sweep" "$root/benches/studies/$s.yaml" --quick --threads 2 --out "studies/sweep-$s" >/dev/null 2>&1
    done
    local mc="$build/benches/monte_carlo"
    "$mc" "$root/benches/studies/monte_carlo.yaml" --trials 12 --threads 2 --out studies/mc >/dev/null 2>&1
    "$mc" "$root/benches/studies/monte_carlo.yaml" --trials 12 --shard 0/2 --out studies/mc-shard0 >/dev/null 2>&1
    "$mc" "$root/benches/studies/monte_carlo.yaml" --trials 12 --shard 1/2 --out studies/mc-shard1 >/dev/null 2>&1
    "$mc" merge studies/mc-shard0 studies/mc-shard1 --out studies/mc-merged >/dev/null 2>&1
  )
  # What depends on the clock or on where the build lives, only: wall times (run-info.json; the
  # seds below are for outputs of builds before it), the replay commands' path to the binary, and
  # rows.csv (the resume journal, in completion order; the deterministic trials.csv is made from it).
  local rel
  rel=$(realpath --relative-to="$out" "$bin")
  find "$out" \( -name rows.csv -o -name run-info.json \) -delete
  find "$out" -name summary.json -exec sed -i '/"wall_time_s"/d' {} +
  find "$out" \( -name report.md -o -name trials.csv \) -exec sed -i -E \
    -e "s#$rel run #<inpipe> run #g" \
    -e 's/ in [0-9.]+ s\././' -e 's/[0-9.]+ s wall, [0-9.]+ trials\/s/<wall time>/' {} +
  # Inputs are named by absolute path in resolved.yaml comments, report.md and shard.meta: the
  # checkout's path becomes <root>, so that two checkouts compare (after the binary's path above,
  # which may contain it).
  grep -rlF "$root" "$out" | xargs -r sed -i "s#$root#<root>#g"
}

compare_outputs() {
  local a=$1 b=$2
  if diff -rq "$a" "$b" > /tmp/byte-identity.$$ 2>&1; then
    echo "byte-identity: identical ($(find "$a" -type f | wc -l) files)"
    rm -f /tmp/byte-identity.$$
  else
    echo "byte-identity: DIFFERENT" >&2
    cat /tmp/byte-identity.$$ >&2
    rm -f /tmp/byte-identity.$$
    exit 1
  fi
}

case "${1:-}" in
  run) [ $# -eq 3 ] || usage; run_outputs "$2" "$3" ;;
  compare) [ $# -eq 3 ] || usage; compare_outputs "$2" "$3" ;;
  check)
    [ $# -ge 2 ] || usage
    rev=$(git -C "$root" rev-parse --short "$2") build=${3:-$root/build}
    # The reference build is kept (and reused) in ${TMPDIR:-/tmp}/inpipe-ref-REV.
    ref=${TMPDIR:-/tmp}/inpipe-ref-$rev
    tmp=$(mktemp -d)
    trap 'rm -rf "$tmp"' EXIT
    if [ ! -x "$ref/build/benches/monte_carlo" ]; then
      git -C "$root" worktree remove --force "$ref/src" >/dev/null 2>&1 || true
      git -C "$root" worktree add --detach "$ref/src" "$rev" >/dev/null
      cmake -S "$ref/src" -B "$ref/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
      cmake --build "$ref/build" -j2 --target inpipe obstacle_sweep monte_carlo >/dev/null
    fi
    run_outputs "$ref/build" "$tmp/ref"
    run_outputs "$build" "$tmp/new"
    compare_outputs "$tmp/ref" "$tmp/new"
    ;;
  *) usage ;;
esac
