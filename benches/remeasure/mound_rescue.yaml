# physics-findings section 9 (the rescue on 25-35 mm sediment mounds at the default contact): the
# negotiation gate's settings (tests/negotiation/gate.yaml: study seed 2026, 4 seeds paired across
# the modes, obstacle at 1.2 m, 1 m past it, 10 s of timeout margin) on the mounds between the
# gate's 25 mm and the 35 mm the stabilizer alone loses.
name: mound_rescue
base_scenario: default
seed: 2026
seeds: 4
quick_seeds: 2
rescue: [off, reactive, predictive]
obstacle_at_s_m: 1.2
goal_past_obstacle_m: 1.0
timeout_margin_s: 10
obstacles:
  - name: sediment_mound
    sediment: {kind: mound, resolution_mm: 5, length_m: 0.5, width_mm: 200}
    heights_mm: [25, 28, 30, 32, 35]
    quick_heights_mm: [28, 30]
    roll_deg: 60
