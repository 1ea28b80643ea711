# Robot file: the second arm module's pivot radius (40 mm) is not outside the body (radius 40 mm).
name: pivot_inside_body
body:
  mass: {value: 0.4, unit: kg, source: assumed, note: "n"}
  radius: {value: 40, unit: mm, source: assumed, note: "n"}
  length: {value: 240, unit: mm, source: assumed, note: "n"}
  friction: {value: 0.3, unit: "1", source: assumed, note: "n"}
arm:
  length: {value: 82, unit: mm, source: paper, note: "n"}
  mass: {value: 0.05, unit: kg, source: assumed, note: "n"}
  com_from_pivot: {value: 60, unit: mm, source: assumed, note: "n"}
  pivot_axial_offset: {value: 55, unit: mm, source: assumed, note: "n"}
  damping: {value: 0.02, unit: "N m s/rad", source: assumed, note: "n"}
  modules:
    - {name: 12in, pivot_radius: {value: 55, unit: mm, source: assumed, note: "n"}}
    - {name: small, pivot_radius: {value: 40, unit: mm, source: assumed, note: "n"}}
