# physics-findings section 9: rescue_demo (the 20 mm crown step against 0.2 m/s of flow, balanced
# lift) in its three rescue modes at seeds 1-8, at the defaults; the catalog label runs its own
# mode (reactive) over seeds 1-16.
kind: scenario_set
name: rescue_demo_modes
scenarios:
  - ../scenarios/rescue_demo.yaml
variants:
  rescue:
    off: {rescue.mode: off}
    reactive: {rescue.mode: reactive}
    predictive: {rescue.mode: predictive}
seeds: {first: 1, last: 8}
