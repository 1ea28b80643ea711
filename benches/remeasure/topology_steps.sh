#!/bin/sh
# Regenerates docs/design-study.md's "Topologies" table of full-ring steps: the passive drive
# (sim/passive_drive.hpp) of the paper's robot and the designed topologies over a full-ring step
# (500 mm long, 360 deg) at s = 1.2 m of benches/scenarios/default.yaml, heights 1-8 mm, seeds 1-8
# (random start rolls), with the speed loops and stabilized, on today's contact and the earlier path.
# Run from the repository root after building topology_drive:
#   benches/remeasure/topology_steps.sh [OUT_DIR]
# Writes the step scenarios to OUT_DIR/step_<h>mm.yaml and prints one line per robot, control and
# contact path: the passes out of 8 at each height. Its run time is in docs/design-study.md section 4.
set -eu
out=${1:-out/topology_steps}
mkdir -p "$out"
root=$(pwd)
heights="1 2 3 4 5 6 7 8"
for h in $heights; do
  sed "s|^name: default|name: step_${h}mm|; s|file: ../../robots/smartcrawler.yaml|file: $root/robots/smartcrawler.yaml|" \
    benches/scenarios/default.yaml > "$out/step_${h}mm.yaml"
  printf 'obstacles:\n  - {kind: step, height_mm: %s, length_mm: 500, angle_deg: 0, span_deg: 360, at_s_m: 1.2}\n' "$h" \
    >> "$out/step_${h}mm.yaml"
done
for control in speed_loops stabilized; do
  for path in today earlier; do
    for robot in robots/smartcrawler.yaml robots/designed/four_arm_ring.yaml robots/designed/two_ring_3x2.yaml \
                 robots/designed/two_ring_4x2.yaml; do
      flags=""
      [ "$path" = earlier ] && flags="--earlier"
      [ "$control" = stabilized ] && flags="$flags --stabilized"
      line="$(basename "$robot" .yaml) | $control | $path |"
      for h in $heights; do
        passed=$(build/benches/topology_drive $flags "$out/step_${h}mm.yaml" "$robot" --seeds 8 | tail -n 1 | awk '{print $2}')
        line="$line ${h} mm $passed/8;"
      done
      echo "$line"
    done
  done
done
