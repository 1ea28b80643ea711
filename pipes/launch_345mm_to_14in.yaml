# A launch fitting for the 14 in main: a straight launch tube of 345 mm bore, coaxial with the main,
# joined to it by a concentric reducer (345 mm -> 14 in over 0.33 m, cone half angle
# atan((0.1778 - 0.1725) / 0.33) = 0.9 deg), then 4 m of the main. The robot starts folded in the
# tube (insertion scenarios, docs/design-study.md, Insertion and extraction).
# Assumed: the bore is the smallest the paper's robot with its 14 in arm module fits folded
# (340.2 mm by the statics, sim/folded.hpp) with 2.4 mm of radial clearance; the reducer's length is
# that of an ASME B16.9 NPS 14 concentric reducer (330 mm). A real launch is a lateral or tapping
# tee with a gate valve and an insertion tube (or a pig launcher's barrel and reducer); this model
# keeps only the tube's bore and the cone into the main, coaxial and level.
name: launch_345mm_to_14in
inner_diameter_m: 0.345
segments:
  - {kind: straight, id: fitting, length_m: 1.0}
  - {kind: reducer, id: launch_reducer, length_m: 0.33, to_inner_diameter_in: 14}
  - {kind: straight, id: main, length_m: 4, expect_inner_diameter_in: 14}
