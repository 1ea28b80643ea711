# A straight, level run of 16 in inner diameter, 6 m long (one joint length, as straight_14in).
# Nominal size used as the inner diameter (assumed, as straight_14in).
name: straight_16in
inner_diameter_in: 16
segments:
  - {kind: straight, length_m: 6}
