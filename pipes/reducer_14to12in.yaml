# A concentric reducer from 14 in to 12 in over 0.4 m (cone half angle atan((0.1778 - 0.1524) / 0.4)
# = 3.6 deg), level, with 2.5 m straights either side.
name: reducer_14to12in
inner_diameter_in: 14
segments:
  - {kind: straight, length_m: 2.5}
  - {kind: reducer, id: reducer, length_m: 0.4, to_inner_diameter_in: 12}
  - {kind: straight, length_m: 2.5, expect_inner_diameter_in: 12}
