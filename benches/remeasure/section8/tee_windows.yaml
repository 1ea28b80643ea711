# Section 8's roll windows of the reducing tees' runs (the catalog's tee_run_14x12in and
# tee_run_18x12in, from their own start, only the start roll changed), at the repository's defaults.
# Rolls -60 to 10 deg every 5 deg, the earlier edges (-53, -37, -34, -14, -2) and the new ones
# (-52, -51, -39, -38, -12, -11, 1, 2, 3); seeds 1-4.
# Run by benches/remeasure/explore8.sh.
kind: scenario_set
name: s8_tee_windows
scenarios:
  - ../../scenarios/tee_run_14x12in.yaml
  - ../../scenarios/tee_run_18x12in.yaml
seeds: {first: 1, last: 4}
variants:
  roll:
    rm60: {start.roll_deg: -60}
    rm55: {start.roll_deg: -55}
    rm53: {start.roll_deg: -53}
    rm52: {start.roll_deg: -52}
    rm51: {start.roll_deg: -51}
    rm50: {start.roll_deg: -50}
    rm45: {start.roll_deg: -45}
    rm40: {start.roll_deg: -40}
    rm39: {start.roll_deg: -39}
    rm38: {start.roll_deg: -38}
    rm37: {start.roll_deg: -37}
    rm35: {start.roll_deg: -35}
    rm34: {start.roll_deg: -34}
    rm30: {start.roll_deg: -30}
    rm25: {start.roll_deg: -25}
    rm20: {start.roll_deg: -20}
    rm15: {start.roll_deg: -15}
    rm14: {start.roll_deg: -14}
    rm12: {start.roll_deg: -12}
    rm11: {start.roll_deg: -11}
    rm10: {start.roll_deg: -10}
    rm5: {start.roll_deg: -5}
    rm2: {start.roll_deg: -2}
    r0: {start.roll_deg: 0}
    r1: {start.roll_deg: 1}
    r2: {start.roll_deg: 2}
    r3: {start.roll_deg: 3}
    r5: {start.roll_deg: 5}
    r10: {start.roll_deg: 10}
