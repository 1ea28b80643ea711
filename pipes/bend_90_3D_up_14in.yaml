# A 90 deg bend of centreline radius 3D (pipe bend) in a level 14 in main, turning
# up, into a vertical riser, with 2.5 m straights either side (issue 15's bends in every plane). The bend's
# centreline is 1.676 m long.
name: bend_90_3D_up_14in
inner_diameter_in: 14
segments:
  - {kind: straight, length_m: 2.5}
  - {kind: bend, id: bend, angle_deg: 90, radius_D: 3, turn: up}
  - {kind: straight, length_m: 2.5, expect_inclination_deg: 90}
