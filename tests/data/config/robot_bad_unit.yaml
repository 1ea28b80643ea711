# Robot file: body.mass is given in a length unit.
name: bad_unit
body:
  mass: {value: 0.4, unit: mm, source: assumed, note: "a mass in mm"}
