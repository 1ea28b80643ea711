# physics-findings section 9, "Where it does not work": rescue_demo (the 20 mm crown step against
# 0.2 m/s of flow, balanced lift) driven at 0.2 m/s cruise instead of its 0.1 m/s, in its three
# rescue modes at seeds 1-4, at the defaults.
kind: scenario_set
name: rescue_demo_cruise_0p2
scenarios:
  - ../scenarios/rescue_demo.yaml
variants:
  rescue:
    off: {rescue.mode: off, goal.speed_mps: 0.2}
    reactive: {rescue.mode: reactive, goal.speed_mps: 0.2}
    predictive: {rescue.mode: predictive, goal.speed_mps: 0.2}
seeds: {first: 1, last: 4}
