# Robot file with an unknown key: wheel.colour is not a robot parameter.
name: cli_robot_unknown_key
wheel:
  colour: {value: 1, unit: "1", source: assumed, note: "not a parameter"}
