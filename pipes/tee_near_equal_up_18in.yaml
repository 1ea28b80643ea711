# The near-equal tee of tee_near_equal_18in.yaml (18 x 17.46 in, 0.97 of the run's bore) with its
# branch leaving upward, off the crown. In the upright V stance the opening, 152 deg of the run's
# wall around the crown, lies across the track of wheel 1 only; the lower wheels run 44 deg clear of
# it. benches/scenarios/tee_run_crown_18x17p46in.yaml crosses it with the balanced lift.
name: tee_near_equal_up_18in
inner_diameter_in: 18
segments:
  - {kind: straight, length_m: 2.5}
  - kind: tee
    id: tee
    run_length_m: 0.8
    branch_length_m: 0.5
    branch_angle_deg: 90
    branch: up
    branch_inner_diameter_in: 17.46
    branch_segments:
      - {kind: straight, length_m: 2.5}
  - {kind: straight, length_m: 2.5}
