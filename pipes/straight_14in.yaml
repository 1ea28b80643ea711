# A straight, level run of 14 in inner diameter, 6 m long (two 3 m sections of a lay length; docs/background.md, pipes and obstacles:
# lay lengths are 12-20 ft, so a 6 m run is one joint length). Nominal size used as the inner
# diameter (assumed; ductile-iron class-52 bores are within 0.5 in of nominal).
name: straight_14in
inner_diameter_in: 14
segments:
  - {kind: straight, length_m: 6}
