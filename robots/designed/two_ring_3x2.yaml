# A topology beyond the paper's, designed by hand (not by a design study): two rings of the paper's
# three arms, ring 2 450 mm behind ring 1 and rolled 60 deg, on a hull long enough to carry both.
# Every arm, spring, wheel and motor is the paper robot's; only the values below differ.
# It runs without the stabilizer (the controller stack refuses it; sim/passive_drive.hpp):
#   build/benches/topology_drive benches/remeasure/section8/near_equal_run_14in.yaml robots/designed/two_ring_3x2.yaml
# docs/design-study.md, "Topologies", has what it measured.
base: "../smartcrawler.yaml"
name: "two_ring_3x2"
body:
  mass:   {value: 1.15, unit: kg, source: assumed, note: "the paper robot's hull mass per length (0.40 kg over 240 mm) over 690 mm"}
  length: {value: 690, unit: mm, source: designed, note: "holds ring 2's pivots inside the hull: ring 1 at +280 mm, ring 2 at -170 mm from the centre"}
arm:
  pivot_axial_offset: {value: 280, unit: mm, source: designed, note: "ring 1 ahead of the hull's centre so that the two rings straddle it"}
topology:
  arms_per_ring: 3
  rings: 2
  ring_spacing: {value: 450, unit: mm, source: designed, note: "longer than a 14 x 13.5 in tee's opening along the run (342.9 mm, the branch bore), so that one ring is on solid wall while the other crosses it"}
  ring_roll_offset: {value: 60, unit: deg, source: designed, note: "ring 2's wheels midway between ring 1's: six tracks 60 deg apart"}
