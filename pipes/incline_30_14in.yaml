# A 14 in main climbing at 30 deg for 6 m (a hillside run).
name: incline_30_14in
inner_diameter_in: 14
start: {inclination_deg: 30}
segments:
  - {kind: straight, length_m: 6, expect_inclination_deg: 30}
