# pipes/tee_near_equal_up_14in.yaml with a 12 in branch: a riser tee on a 14 in run. docs/physics-findings.md section 8.
name: tee_riser_12in_14in
inner_diameter_in: 14
segments:
  - {kind: straight, length_m: 2.5}
  - kind: tee
    id: tee
    run_length_m: 0.8
    branch_length_m: 0.5
    branch_angle_deg: 90
    branch: up
    branch_inner_diameter_in: 12
    branch_segments:
      - {kind: straight, length_m: 2.5}
  - {kind: straight, length_m: 2.5}
