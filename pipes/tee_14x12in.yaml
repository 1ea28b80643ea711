# A reducing tee: a 14 in run with a 12 in branch leaving at 90 deg to the left. A route takes it
# with `route: {tee: run}` (straight through) or `route: {tee: branch}`. A branch may be
# at most 0.97 of the run's bore (an equal tee's intersection curve is tangent to the run wall at its
# sides, which the mesher cannot triangulate); tee_near_equal_14in.yaml and _18in.yaml are 0.964 and 0.97.
name: tee_14x12in
inner_diameter_in: 14
segments:
  - {kind: straight, length_m: 2.5}
  - kind: tee
    id: tee
    run_length_m: 0.8
    branch_length_m: 0.5
    branch_angle_deg: 90
    branch: left
    branch_inner_diameter_in: 12
    branch_segments:
      - {kind: straight, length_m: 2.5}
  - {kind: straight, length_m: 2.5}
