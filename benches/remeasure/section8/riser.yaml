# Section 8's riser tees of every branch size on the 14 in run (the crown tee scenario with a 9, 10,
# 12 or 13.5 in branch), started 1.5 m in, roll 0, rescue off and predictive (with the balanced
# lift), at 0.2 m/s and at the fitted flow, at the repository's defaults. Seeds 1-4.
# Run by benches/remeasure/explore8.sh.
kind: scenario_set
name: s8_riser
scenarios:
  - riser_9in_14in.yaml
  - riser_10in_14in.yaml
  - riser_12in_14in.yaml
  - ../../scenarios/tee_run_crown_14x13p5in.yaml
seeds: {first: 1, last: 4}
overrides: {start.axial_position_m: 1.5, goal.distance_m: 3.5}
variants:
  flow:
    f020: {flow.speed_mps: 0.2}
    fitted: {flow.speed_mps: fitted}
  mode:
    off: {rescue.mode: off}
    predictive: {rescue.mode: predictive}
