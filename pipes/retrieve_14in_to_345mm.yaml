# The launch fitting of pipes/launch_345mm_to_14in.yaml seen from the main: 3 m of the 14 in main,
# the concentric reducer (14 in -> 345 mm over 0.33 m) and the 345 mm tube the robot is withdrawn
# into (extraction scenarios, docs/design-study.md, Insertion and extraction). Same assumptions.
name: retrieve_14in_to_345mm
inner_diameter_in: 14
segments:
  - {kind: straight, id: main, length_m: 3}
  - {kind: reducer, id: launch_reducer, length_m: 0.33, to_inner_diameter_m: 0.345}
  - {kind: straight, id: fitting, length_m: 1.2, expect_inner_diameter_m: 0.345}
