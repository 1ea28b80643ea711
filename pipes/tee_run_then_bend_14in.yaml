# A 14 x 12 in tee (pipes/tee_14x12in.yaml's) followed 1.5 m after its run by a 90 deg 1.5D bend to
# the left, in a level 14 in main: a junction sequence of issue 15. The bend's centreline is
# 0.838 m long.
name: tee_run_then_bend_14in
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
  - {kind: straight, length_m: 1.5}
  - {kind: bend, id: bend, angle_deg: 90, radius_D: 1.5, turn: left}
  - {kind: straight, length_m: 2.5, expect_inclination_deg: 0}
