# A near-equal tee: an 18 in run with a 17.46 in branch (0.97 of the run's bore, the mesher's
# limit, network.cpp) leaving at 90 deg to the left; otherwise the layout of tee_18x12in.yaml. The
# 18 in arm module's folded wheels reach 220.1 mm from the axis, this bore's radius is 221.7 mm. The
# opening spans 2 asin(0.97) = 152 deg of the run's wall: at every roll a wheel runs over it, and the
# tests find the robot lost there on the run and on the way to the branch
# (docs/physics-findings.md section 8).
name: tee_near_equal_18in
inner_diameter_in: 18
segments:
  - {kind: straight, length_m: 2.5}
  - kind: tee
    id: tee
    run_length_m: 0.8
    branch_length_m: 0.5
    branch_angle_deg: 90
    branch: left
    branch_inner_diameter_in: 17.46
    branch_segments:
      - {kind: straight, length_m: 2.5}
  - {kind: straight, length_m: 2.5}
