# A level 14 in main turning up into a vertical riser through a 90 deg 3D bend.
name: riser_bend_14in
inner_diameter_in: 14
segments:
  - {kind: straight, length_m: 2.5}
  - {kind: bend, id: up, angle_deg: 90, radius_D: 3, turn: up}
  - {kind: straight, length_m: 3, expect_inclination_deg: 90}
