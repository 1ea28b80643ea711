# Section 8's crown tees against which flows (the catalog files as they are, predictive with the
# balanced lift, only flow.speed_mps changed), at the repository's defaults. Seeds 1-4.
# Run by benches/remeasure/explore8.sh.
kind: scenario_set
name: s8_crown_flow
scenarios:
  - ../../scenarios/tee_run_crown_14x13p5in.yaml
  - ../../scenarios/tee_run_crown_18x17p46in.yaml
seeds: {first: 1, last: 4}
variants:
  flow:
    f0: {flow.speed_mps: 0}
    f01: {flow.speed_mps: 0.1}
    f015: {flow.speed_mps: 0.15}
    f02: {flow.speed_mps: 0.2}
    f025: {flow.speed_mps: 0.25}
    f028: {flow.speed_mps: 0.28}
    f03: {flow.speed_mps: 0.3}
    f035: {flow.speed_mps: 0.35}
    fitted: {flow.speed_mps: fitted}
