# A topology beyond the paper's, designed by hand (not by a design study): one ring of four of the
# paper's arms at 90 deg. Every arm, spring, wheel and motor is the paper robot's.
# It runs without the stabilizer (the controller stack refuses it; sim/passive_drive.hpp):
#   build/benches/topology_drive benches/remeasure/section8/near_equal_run_14in.yaml robots/designed/four_arm_ring.yaml
# docs/design-study.md, "Topologies", has what it measured.
base: "../smartcrawler.yaml"
name: "four_arm_ring"
topology:
  arms_per_ring: 4
  rings: 1
