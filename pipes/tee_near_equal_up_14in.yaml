# The near-equal tee of tee_near_equal_14in.yaml (14 x 13.5 in, 0.964 of the run's bore) with its
# branch leaving upward, off the crown: a riser tee (e.g. for an air valve or a hydrant). In the
# upright V stance the opening, 149 deg of the run's wall around the crown, lies across the track of
# wheel 1, the upper wheel, only; the lower wheels, 120 deg from the crown, run 45 deg clear of it.
# benches/scenarios/tee_run_crown_14x13p5in.yaml crosses it with the balanced lift.
name: tee_near_equal_up_14in
inner_diameter_in: 14
segments:
  - {kind: straight, length_m: 2.5}
  - kind: tee
    id: tee
    run_length_m: 0.8
    branch_length_m: 0.5
    branch_angle_deg: 90
    branch: up
    branch_inner_diameter_in: 13.5
    branch_segments:
      - {kind: straight, length_m: 2.5}
  - {kind: straight, length_m: 2.5}
