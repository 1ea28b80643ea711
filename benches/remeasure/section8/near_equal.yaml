# Section 8's near-equal tees (14 x 13.5 in and 18 x 17.46 in, branch to the side): the catalog tee
# scenarios with these networks, through the run and toward the branch, started 1.5 m in and driven
# to 0.8 m past the tee's centre (2.9 m), at rolls -60 to 60 deg every 15 deg (with three identical
# arms that covers every placement), at the repository's defaults; seeds 1-4 (as the test
# NearEqualTeeDrive, which runs seed 1). Run by benches/remeasure/explore8.sh.
kind: scenario_set
name: s8_near_equal
scenarios:
  - near_equal_run_14in.yaml
  - near_equal_branch_14in.yaml
  - near_equal_run_18in.yaml
  - near_equal_branch_18in.yaml
seeds: {first: 1, last: 4}
overrides: {start.axial_position_m: 1.5, goal.distance_m: 2.2}
variants:
  roll:
    rm60: {start.roll_deg: -60}
    rm45: {start.roll_deg: -45}
    rm30: {start.roll_deg: -30}
    rm15: {start.roll_deg: -15}
    r0: {start.roll_deg: 0}
    r15: {start.roll_deg: 15}
    r30: {start.roll_deg: 30}
    r45: {start.roll_deg: 45}
    r60: {start.roll_deg: 60}
