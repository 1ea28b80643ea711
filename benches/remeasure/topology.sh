#!/bin/sh
# Regenerates docs/design-study.md's "Topologies" tables: the passive drive (sim/passive_drive.hpp)
# of the paper's robot and of the designed topologies (robots/designed/four_arm_ring.yaml,
# two_ring_3x2.yaml, two_ring_4x2.yaml) through five scenarios, at seeds 1-16 (each seed draws the
# start roll uniformly over the ring's period: the passive drive draws no other noise), on today's
# contact and (--earlier) on the earlier path, with the wheels' speed loops (speed_loops) and with
# the stabilizer re-derived for each topology (stabilized, control/wheel_layout.hpp). Run from the repository root after building
# topology_drive (`cmake --build build -j2 --target topology_drive`):
#   benches/remeasure/topology.sh [OUT_DIR] [CONTROL...]   (CONTROL: speed_loops stabilized; default both)
# Writes OUT_DIR/<scenario>.<robot>.<path>.<control>.txt (one line per seed) and prints one summary
# line each: the outcome counts, the passes' Wilson 95 % interval and the rolls that passed. Its
# run time is in docs/design-study.md section 4.
set -eu
out=${1:-out/topology}
[ $# -gt 0 ] && shift
controls=${*:-speed_loops stabilized}
for c in $controls; do
  case "$c" in speed_loops|stabilized) ;; *) echo "topology.sh: unknown control '$c' (allowed: speed_loops stabilized)" >&2; exit 2 ;; esac
done
mkdir -p "$out"
scenarios="benches/scenarios/default.yaml benches/remeasure/section8/near_equal_run_14in.yaml
benches/scenarios/tee_run_14x12in.yaml benches/scenarios/tee_run_18x12in.yaml
benches/scenarios/bend_90_1p5D_14in.yaml"
robots="robots/smartcrawler.yaml robots/designed/four_arm_ring.yaml robots/designed/two_ring_3x2.yaml
robots/designed/two_ring_4x2.yaml"
for control in $controls; do
  for sc in $scenarios; do
    for robot in $robots; do
      for path in today earlier; do
        flags=""
        [ "$path" = earlier ] && flags="--earlier"
        [ "$control" = stabilized ] && flags="$flags --stabilized"
        file="$out/$(basename "$sc" .yaml).$(basename "$robot" .yaml).$path.$control.txt"
        build/benches/topology_drive $flags "$sc" "$robot" --seeds 16 > "$file"
        awk -F' [|] ' -v sc="$(basename "$sc" .yaml)" -v robot="$(basename "$robot" .yaml)" -v path="$path.$control" '
          /^passed [0-9]+ of/ { wilson = $0; next }
          NR > 1 { n[$5]++; if ($5 == "passed") rolls = rolls (rolls == "" ? "" : ",") $4 }
          END { line = sc " | " robot " | " path " |"; split("passed stuck unstable lost_contact timeout physics_fault", o, " ");
                for (i = 1; i <= 6; ++i) if (n[o[i]] > 0) line = line " " o[i] " " n[o[i]];
                print line " | " wilson " | passed at " (rolls == "" ? "none" : rolls) }' "$file"
      done
    done
  done
done
