#!/bin/sh
# Regenerates the rows of docs/physics-findings.md section 9's paragraph "Balancing on two wheels"
# at the repository's defaults: balance_sweep over seeds 1-4 (one line per case and seed), then the
# [figures] lines of the TwoWheelBalanceLoop tests (seed 1). Run from the repository root after
# building (README's first command):
#   benches/remeasure/balance.sh [OUT_DIR] [--earlier[=PIECES]] [PART...]
# PARTs: flow speed crown (default all). --earlier: the same runs on the earlier path's contact and
# odometry (balance_sweep's comment; the comparison the paragraph's brackets come from). About 35 s
# on one thread, 2 min with --earlier (2026-12-21).
set -eu
out=${1:-out/remeasure}
[ $# -gt 0 ] && shift
mkdir -p "$out"
name=balance_sweep
case " $* " in *" --earlier"*) name=balance_sweep_earlier ;; esac
build/benches/balance_sweep "$PWD/benches/scenarios" 4 "$@" | tee "$out/$name.txt"
ctest --test-dir build -R 'TwoWheelBalanceLoop\.' -V | grep '\[figures\]' | tee "$out/balance_figures.txt"
