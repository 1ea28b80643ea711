# A 45 deg bend of centreline radius 1.5D in a level 14 in main, turning left, with 2.5 m straights
# either side. 1.5D is a standard radius (1.5D: long-radius elbow; 3D: pipe bend).
name: bend_45_1p5D_14in
inner_diameter_in: 14
segments:
  - {kind: straight, length_m: 2.5}
  - {kind: bend, id: bend, angle_deg: 45, radius_D: 1.5, turn: left}
  - {kind: straight, length_m: 2.5}
