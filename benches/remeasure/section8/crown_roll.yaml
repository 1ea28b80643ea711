# Section 8's crown tees' roll windows (the catalog files as they are, predictive with the balanced
# lift, only the start roll and position changed), from the file's start (0.5 m in) and started
# 1.5 m in, at the repository's defaults. Seeds 1-4. Run by benches/remeasure/explore8.sh.
kind: scenario_set
name: s8_crown_roll
scenarios:
  - ../../scenarios/tee_run_crown_14x13p5in.yaml
  - ../../scenarios/tee_run_crown_18x17p46in.yaml
seeds: {first: 1, last: 4}
variants:
  start:
    s05: {start.axial_position_m: 0.5}
    s15: {start.axial_position_m: 1.5, goal.distance_m: 3.5}
  roll:
    rm40: {start.roll_deg: -40}
    rm30: {start.roll_deg: -30}
    rm25: {start.roll_deg: -25}
    rm20: {start.roll_deg: -20}
    rm15: {start.roll_deg: -15}
    rm10: {start.roll_deg: -10}
    rm5: {start.roll_deg: -5}
    r0: {start.roll_deg: 0}
    r5: {start.roll_deg: 5}
    r10: {start.roll_deg: 10}
    r15: {start.roll_deg: 15}
    r20: {start.roll_deg: 20}
    r25: {start.roll_deg: 25}
    r30: {start.roll_deg: 30}
    r40: {start.roll_deg: 40}
