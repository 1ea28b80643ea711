# Two 45 deg bends of centreline radius 3D in an S in a level 14 in main: left, 1 m of straight,
# right (issue 15). Each bend's centreline is 0.838 m long; the main leaves parallel to how it came.
name: s_bend_45_3D_14in
inner_diameter_in: 14
segments:
  - {kind: straight, length_m: 2.5}
  - {kind: bend, id: bend_left, angle_deg: 45, radius_D: 3, turn: left}
  - {kind: straight, length_m: 1}
  - {kind: bend, id: bend_right, angle_deg: 45, radius_D: 3, turn: right}
  - {kind: straight, length_m: 2.5, expect_inclination_deg: 0}
