#!/bin/sh
# Regenerates the single-run explorations of docs/physics-findings.md section 8 at the repository's
# defaults (whatever contact, wheel motor and localization they are when it runs), seeds 1-4 each.
# Run from the repository root after building inpipe, monte_carlo and held_arm (README's first
# command, then `cmake --build build -j2 --target inpipe monte_carlo held_arm`):
#   benches/remeasure/explore8.sh [OUT_DIR] [PART...]
# PARTs (named after section 8's tables): sediment beads bends bend_roll tee_windows near_equal
# crown_modes crown_flow crown_roll riser riser_rolled, held_arm (benches/remeasure/held_arm.cpp: an
# arm held by its string across the 14 x 12 in tee's opening at roll 0), and earlier (the outcomes that moved, on the
# earlier path beside today's: section8/earlier_*.yaml) (default: all, one after another). Each is a
# scenario-set study (benches/remeasure/section8/PART.yaml) written to OUT_DIR/PART/ (report.md,
# trials.csv, trials/*.yaml to replay a trial); the table printed is section8/summarize.py's.
# bend_roll also replays every trial for the roll at its end; crown_flow replays seed 1 of each
# flow for the balancer's trim; earlier replays its bend-roll trials likewise. About 0.5-4 min a
# part on 2 threads (earlier: 7 min), about 30 min in all (2026-12-21, machine load 2-9).
set -eu
out=${1:-out/explore8}
[ $# -gt 0 ] && shift
parts=${*:-sediment beads bends bend_roll tee_windows near_equal crown_modes crown_flow crown_roll riser riser_rolled held_arm earlier}
here=$(dirname "$0")/section8
mkdir -p "$out"
study() {
  rm -rf "${out:?}/$1"  # a fresh run: the runner resumes an output folder of the same study, refuses another's
  build/benches/monte_carlo "$here/$1.yaml" --threads 2 --out "$out/$1" > "$out/$1.log"
  tail -n 2 "$out/$1.log"
  python3 "$here/summarize.py" "$out/$1" | tee "$out/$1/table.md"
}
# Replays trial rows of OUT/PART/trials.csv (those matching the awk filter) and prints one figure
# of each replay: the roll at the run's end (trajectory.csv) or the balancer's trim (summary.json).
replay() {
  part=$1 filter=$2 what=$3
  awk -F, "NR > 1 && $filter {print \$1, \$2, \$3, \$4}" "$out/$part/trials.csv" | while read -r n case variant seed; do
    dir="$out/$part/replay/$n"
    f=$(printf '%06d' "$n")
    build/inpipe run "$out/$part/trials/$f.yaml" --out "$dir" --quiet
    case $what in
      roll) python3 -c "import csv,sys; r=list(csv.DictReader(open(sys.argv[1]))); print(sys.argv[2], sys.argv[4], 'seed', sys.argv[3], 'roll at the end %.2f deg' % float(r[-1]['roll_deg']))" \
              "$dir/trajectory.csv" "$case" "$seed" "$variant" ;;
      trim) python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(sys.argv[2], sys.argv[3], 'trim %.1f deg, lift refused %s' % (d['rescue_balance_trim_tilt_deg'], d['rescue_balanced_lift_refused']))" \
              "$dir/summary.json" "$case" "$variant" ;;
    esac
  done | tee "$out/$part/replays.txt"
}
for part in $parts; do
  echo "== $part"
  case $part in
    sediment|beads|bends|tee_windows|near_equal|crown_modes|crown_roll|riser|riser_rolled) study "$part" ;;
    bend_roll) study bend_roll; replay bend_roll 1 roll ;;
    crown_flow) study crown_flow; replay crown_flow '$4 == 1' trim ;;
    held_arm) mkdir -p "$out/held_arm"; build/benches/held_arm "$PWD/benches/scenarios" 4 | tee "$out/held_arm/table.txt" ;;
    earlier) study earlier_beads; study earlier_bends; study earlier_tees; study earlier_bend_roll; replay earlier_bend_roll 1 roll ;;
    *) echo "explore8.sh: unknown part '$part' (allowed: sediment beads bends bend_roll tee_windows near_equal crown_modes crown_flow crown_roll riser riser_rolled held_arm earlier)" >&2; exit 2 ;;
  esac
done
