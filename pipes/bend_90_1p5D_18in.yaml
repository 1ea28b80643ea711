# A 90 deg long-radius (1.5D) elbow in a level 18 in main, turning right: the bend catalog's second
# diameter.
name: bend_90_1p5D_18in
inner_diameter_in: 18
segments:
  - {kind: straight, length_m: 2.5}
  - {kind: bend, id: bend, angle_deg: 90, radius_D: 1.5, turn: right}
  - {kind: straight, length_m: 2.5}
