# A vertical 14 in riser, 5 m, climbing (e.g. into an elevated tank's inlet).
name: riser_14in
inner_diameter_in: 14
start: {inclination_deg: 90}
segments:
  - {kind: straight, length_m: 5, expect_inclination_deg: 90}
