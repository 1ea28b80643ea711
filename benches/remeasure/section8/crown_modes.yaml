# Section 8's crown tees (the catalog's tee_run_crown_14x13p5in and _18x17p46in) with the rescue
# off, reactive and predictive (the file's), at the file's 0.2 m/s flow and at the fitted flow (where
# the run refuses the balanced lift), from the file's start and started 1.5 m in, at the
# repository's defaults. Seeds 1-4. Run by benches/remeasure/explore8.sh.
kind: scenario_set
name: s8_crown_modes
scenarios:
  - ../../scenarios/tee_run_crown_14x13p5in.yaml
  - ../../scenarios/tee_run_crown_18x17p46in.yaml
seeds: {first: 1, last: 4}
variants:
  mode:
    off: {rescue.mode: off}
    reactive: {rescue.mode: reactive}
    predictive: {rescue.mode: predictive}
  flow:
    f020: {flow.speed_mps: 0.2}
    fitted: {flow.speed_mps: fitted}
  start:
    s05: {start.axial_position_m: 0.5}
    s15: {start.axial_position_m: 1.5, goal.distance_m: 3.5}
