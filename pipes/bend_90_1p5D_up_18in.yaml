# A 90 deg bend of centreline radius 1.5D (long-radius elbow) in a level 18 in main, turning
# up, into a vertical riser, with 2.5 m straights either side (issue 15's bends in every plane). The bend's
# centreline is 1.077 m long.
name: bend_90_1p5D_up_18in
inner_diameter_in: 18
segments:
  - {kind: straight, length_m: 2.5}
  - {kind: bend, id: bend, angle_deg: 90, radius_D: 1.5, turn: up}
  - {kind: straight, length_m: 2.5, expect_inclination_deg: 90}
