# A launch fitting for the 14 in main sized for the designed robot design_step_seeds_more_3
# (robots/designed/design_step_seeds_more_3.yaml, folded 334.13 mm):
# the smallest bore on a 0.1 mm grid that holds it folded (every arm on its fold stop, sim/folded.hpp),
# a straight launch tube of 334.2 mm bore, coaxial with the main, joined to it by a concentric reducer
# (334.2 mm -> 14 in over 0.33 m, cone half angle atan((0.1778 - 0.16710) / 0.33) = 1.9 deg), then 4 m
# of the main; the same layout as pipes/launch_345mm_to_14in.yaml (docs/design-study.md, Launch bores
# per design). Assumed: the reducer's length is that of an ASME B16.9 NPS 14 concentric reducer
# (330 mm); the model keeps only the tube's bore and the cone into the main, coaxial and level.
name: launch_334p2mm_to_14in
inner_diameter_m: 0.3342
segments:
  - {kind: straight, id: fitting, length_m: 1.0}
  - {kind: reducer, id: launch_reducer, length_m: 0.33, to_inner_diameter_in: 14}
  - {kind: straight, id: main, length_m: 4, expect_inner_diameter_in: 14}
