# A near-equal tee: a 14 in run with a 13.5 in branch (0.964 of the run's bore) leaving at 90 deg
# to the left; otherwise the layout of tee_14x12in.yaml. An equal 14 x 14 in tee cannot be meshed
# (its cylinders are tangent at the run's sides; the limit is 0.97, network.cpp), and 13.5 in is the
# first half-inch size above the 14 in arm module's smallest bore, 13.40 in: the folded wheels reach
# 170.1 mm from the axis, this bore's radius is 171.45 mm. The robot cannot pass this tee either way: its opening
# spans 2 asin(0.964) = 149 deg of the run's wall, so at every roll a wheel runs over it, and the
# tests find the robot lost at the opening on the run and on the way to the branch
# (docs/physics-findings.md section 8). It is in the catalog of networks, not of scenarios: it
# documents that finding.
name: tee_near_equal_14in
inner_diameter_in: 14
segments:
  - {kind: straight, length_m: 2.5}
  - kind: tee
    id: tee
    run_length_m: 0.8
    branch_length_m: 0.5
    branch_angle_deg: 90
    branch: left
    branch_inner_diameter_in: 13.5
    branch_segments:
      - {kind: straight, length_m: 2.5}
  - {kind: straight, length_m: 2.5}
