# Robot file: body.colour is not a robot parameter.
name: unknown_key
body:
  mass: {value: 0.4, unit: kg, source: assumed, note: "n"}
  colour: {value: 1, unit: "1", source: assumed, note: "not a parameter"}
