# Section 8's reducing riser tees (9 and 12 in branches on the 14 in run) crossed rolled, the
# inverted V (the opening between the two upper wheels): rescue off, the fitted flow, started 1.5 m
# in, rolls -60, -50, 50 and 60 deg, at the repository's defaults. Seeds 1-4.
# Run by benches/remeasure/explore8.sh.
kind: scenario_set
name: s8_riser_rolled
scenarios:
  - riser_9in_14in.yaml
  - riser_12in_14in.yaml
seeds: {first: 1, last: 4}
overrides: {start.axial_position_m: 1.5, goal.distance_m: 3.5, rescue.mode: off, flow.speed_mps: fitted}
variants:
  roll:
    rm60: {start.roll_deg: -60}
    rm50: {start.roll_deg: -50}
    r50: {start.roll_deg: 50}
    r60: {start.roll_deg: 60}
