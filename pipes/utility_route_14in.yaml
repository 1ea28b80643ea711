# A ~100 m stretch of a distribution main as a utility map would draw it: 14 in mains with
# long-radius bends, a reducing tee to a 12 in branch, a drop-down, and a reducer to 12 in at the
# end. Lengths are multiples of laying lengths (about 6 m); bends are standard 45 and 90 deg
# fittings at 1.5D and 3D.
name: utility_route_14in
inner_diameter_in: 14
segments:
  - {kind: straight, length_m: 24}
  - {kind: bend, id: bend_a, angle_deg: 45, radius_D: 3, turn: right}
  - {kind: straight, length_m: 12}
  - kind: tee
    id: tee_a
    run_length_m: 0.8
    branch_length_m: 0.5
    branch_angle_deg: 90
    branch: left
    branch_inner_diameter_in: 12
    branch_segments:
      - {kind: straight, length_m: 12}
      - {kind: bend, id: branch_bend, angle_deg: 90, radius_D: 1.5, turn: right}
      - {kind: straight, length_m: 6}
  - {kind: straight, length_m: 12}
  - {kind: bend, id: bend_b, angle_deg: 45, radius_D: 1.5, turn: left}
  - {kind: straight, length_m: 12}
  - {kind: bend, id: dip_down, angle_deg: 45, radius_D: 3, turn: down}
  - {kind: straight, length_m: 3}
  - {kind: bend, id: dip_up, angle_deg: 45, radius_D: 3, turn: up}
  - {kind: straight, length_m: 12, expect_inclination_deg: 0}
  - {kind: bend, id: bend_c, angle_deg: 90, radius_D: 3, turn: left}
  - {kind: straight, length_m: 12}
  - {kind: reducer, id: to_12in, length_m: 0.4, to_inner_diameter_in: 12}
  - {kind: straight, length_m: 8, expect_inner_diameter_in: 12}
