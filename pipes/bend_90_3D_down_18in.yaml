# A 90 deg bend of centreline radius 3D (pipe bend) in a level 18 in main, turning
# down, into a vertical drop, with 2.5 m straights either side (issue 15's bends in every plane). The bend's
# centreline is 2.155 m long.
name: bend_90_3D_down_18in
inner_diameter_in: 18
segments:
  - {kind: straight, length_m: 2.5}
  - {kind: bend, id: bend, angle_deg: 90, radius_D: 3, turn: down}
  - {kind: straight, length_m: 2.5, expect_inclination_deg: -90}
