# The SmartCrawler re-sized for 9 in pipes: every parameter of smartcrawler.yaml except those below.
#
# Why a variant and not just another arm module: the paper says modular arms adapt the robot to
# 9-22 in (Sec. II), but with the paper's arm (a = 82 mm, theta at most 66 deg, Sec. III-A) and the
# wheel radius inferred from Fig. 6 (52 mm), an arm pivoted on the 40 mm hull and folded onto its
# stop still holds its wheel's far side 40 + 82 sin(27.7 deg) + 52 = 130 mm from the axis: the
# smallest bore that robot spans is 260 mm (10.2 in), more than a 9 in pipe's 228.6 mm. A 9 in
# robot therefore needs smaller wheels and a smaller processor, which the paper does not give. The
# values below are assumed; what depends on them (torques scale with the wheel radius, so Fig. 6's
# numbers do not apply to this variant) is in docs/physics-findings.md s.9.
base: smartcrawler.yaml
name: smartcrawler_9in

body:
  radius: {value: 30, unit: mm, source: assumed, note: "9 in variant: the processor shrinks so that the pivots sit on the hull with the arms' stroke inside a 228.6 mm bore (40 mm leaves the upper arm 9 mm of stroke)"}

wheel:
  radius: {value: 30, unit: mm, source: assumed, note: "9 in variant: the largest round radius whose disc still clears the 30 mm hull at the folded lower arms (wheel centre 74 mm from the axis, inner edge at 44 mm) with about 28 mm of upper-arm stroke; Fig. 6's 52 mm wheel does not fit a 9 in bore"}

arm:
  modules:
    - {name: 9in, pivot_radius: {value: 36, unit: mm, source: assumed, note: "9 in variant: puts the settled upper arm at beta 53.5 deg, the middle of its 27.7-78.6 deg range, with the lower arms on their fold stop (sag 17.6 mm, upper-arm stroke to its fold stop 27.8 mm)"}}
