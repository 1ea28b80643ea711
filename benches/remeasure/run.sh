#!/bin/sh
# Regenerates the tables of docs/physics-findings.md sections 3, 3.1, 9, 10 and 11 at
# the repository's defaults (whatever contact, wheel motor and localization they are when it runs).
# Run from the repository root after building (README's first command):
#   benches/remeasure/run.sh [OUT_DIR] [PART...]
# PARTs: drive friction mounds s10 s11 explore9 (default: all). Each study writes
# OUT_DIR/<name>/report.md, whose "largest height negotiated" table and counts are what the sections
# quote. On 2 threads: drive ~2 min, friction ~1 min, mounds ~2 min, s10 ~15 min, s11 ~25 min,
# explore9 ~13 min (2026-12-21, machine load about 7). explore9 is section 9's rescue_demo in its three
# modes, in still water and at 0.2 m/s cruise, its seed-1 explorations over seeds 1-4
# (benches/remeasure/explore9_*.yaml; compliance_sweep, every compliance row, ~1.5 min), and the
# [figures] lines of the compliance, two-wheel and
# rescue_demo tests.
# Section 9's balancing paragraph: benches/remeasure/balance.sh; section 8's explorations:
# benches/remeasure/explore8.sh.
set -eu
out=${1:-out/remeasure}
[ $# -gt 0 ] && shift
parts=${*:-drive friction mounds s10 s11 explore9}
mkdir -p "$out"
here=$(dirname "$0")
sweep() { build/benches/obstacle_sweep "$1" --threads 2 --out "$out/$2" | sed -n '/^Negotiation rate/,/^Critical/p'; }
set_run() { build/benches/monte_carlo "$1" --threads 2 --out "$out/$2" > "$out/$2.log"; cat "$out/$2/report.md"; }
for part in $parts; do
  case $part in
    drive)  # section 3: the [figures] lines of the drive and climb tests at the default contact
      ctest --test-dir build -R 'Drive\.|DriveWithMoreFriction|ClimbsAtTheDefaultContact|TractionLimited|NineInch' -V \
        | grep '\[figures\]' > "$out/drive_figures.txt"; cat "$out/drive_figures.txt" ;;
    friction)  # section 3.1's friction-use rows: a 3 s settle, then 3 m at 0.2 m/s, still and against the flow
      for flow in 0 fitted; do
        sed -e 's/^  settle_s: 1$/  settle_s: 3/' -e "s/^  speed_mps: fitted$/  speed_mps: $flow/" \
            -e 's#\.\./\.\./#'"$PWD"'/#g' benches/scenarios/default.yaml > "$out/friction_flow_$flow.yaml"
        build/inpipe run "$out/friction_flow_$flow.yaml" --out "$out/friction_flow_$flow" --quiet
        python3 "$here/friction_use.py" "$out/friction_flow_$flow" 0.6 0.052
      done ;;
    mounds) sweep "$here/mound_rescue.yaml" mound_rescue ;;  # section 9: the rescue on 25-35 mm mounds
    s10) sweep benches/studies/default.yaml default ;;
    s11)
      for s in still_water nine_inch nine_inch_still_water crown_step crown_step_no_balance \
               nine_inch_crown_step nine_inch_crown_step_no_balance; do
        sweep "benches/studies/$s.yaml" "$s"
      done ;;
    explore9)  # section 9: rescue_demo's modes, the seed-1 explorations over seeds 1-4, the tests' figures
      set_run "$here/rescue_demo_modes.yaml" rescue_demo_modes
      set_run "$here/rescue_demo_still_water.yaml" rescue_demo_still_water
      set_run "$here/rescue_demo_cruise_0p2.yaml" rescue_demo_cruise_0p2
      set_run "$here/explore9_catalog.yaml" explore9_catalog
      for s in strike strike_slow strike_0p1 largest; do sweep "$here/explore9_$s.yaml" "explore9_$s"; done
      build/benches/compliance_sweep "$PWD/benches/scenarios" 4 | tee "$out/compliance_sweep.txt"
      ctest --test-dir build -R 'RescueCompliance|TwoWheelBalanceLoop|RescueDemo' -V \
        | grep '\[figures\]' > "$out/explore9_figures.txt"; cat "$out/explore9_figures.txt" ;;
    *) echo "run.sh: unknown part '$part' (allowed: drive friction mounds s10 s11 explore9)" >&2; exit 2 ;;
  esac
done
