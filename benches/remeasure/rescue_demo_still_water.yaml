# physics-findings section 9 ("Where it does not work"): rescue_demo in still water (the balanced
# robot leans back and the lifted wheel meets the step) in both rescue modes at seeds 1-4, at the
# defaults. Run by benches/remeasure/run.sh part explore9 (monte_carlo).
kind: scenario_set
name: rescue_demo_still_water
scenarios:
  - ../scenarios/rescue_demo.yaml
overrides: {flow.speed_mps: 0}
variants:
  rescue:
    reactive: {rescue.mode: reactive}
    predictive: {rescue.mode: predictive}
seeds: {first: 1, last: 4}
