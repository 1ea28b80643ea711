# physics-findings section 9, the first table's catalog rows (paper_large_obstacle: a 40 mm block
# under wheel 2; obstacles_weld_beads: three 5 mm beads) in the three rescue modes at the defaults,
# seeds 1-4. Run by benches/remeasure/run.sh part explore9 (monte_carlo).
kind: scenario_set
name: explore9_catalog
scenarios:
  - ../scenarios/paper_large_obstacle.yaml
  - ../scenarios/obstacles_weld_beads.yaml
variants:
  rescue:
    off: {rescue.mode: off}
    reactive: {rescue.mode: reactive}
    predictive: {rescue.mode: predictive}
seeds: {first: 1, last: 4}
