# Crown steps in the track of wheel 1 (the upper wheel of the upright V stance), the obstacle of
# benches/scenarios/rescue_demo.yaml with its height swept, in the default 14 in straight against a
# 0.2 m/s flow at 0.1 m/s, with the rescue's balanced lift on (rescue.two_wheel_balance: the
# upper wheel lifted by its string, the robot balanced on the lower two; docs/physics-findings.md
# section 9). benches/studies/crown_step_no_balance.yaml is the same study with the lift as the
# paper's machine makes it (the upper arm held in for at most 0.15 s). Run:
# `obstacle_sweep benches/studies/crown_step.yaml`.
name: crown_step_14in
base_scenario: default
flow_speed_mps: 0.2
goal_speed_mps: 0.1
two_wheel_balance: true
seed: 1
# 4 seeds per point, as the still-water and 9 in studies (benches/studies/nine_inch.yaml says why).
seeds: 4
quick_seeds: 2
rescue: [off, reactive, predictive]
# As benches/studies/default.yaml and rescue_demo: the step at s = 1.2 m.
obstacle_at_s_m: 1.2
goal_past_obstacle_m: 1.0
# Assumed: the balanced lift adds up to 15 s (a backup of 0.1 m at 0.05 m/s, a 0.8 s fold, a 0.2 m
# pass at 0.05 m/s, the landing), and a retry as much again.
timeout_margin_s: 40
obstacles:
  # A joint offset or encrustation hanging from the crown: 75 deg of wall, 80 mm long, sharp faces
  # (obstacles/crown_step_20mm.yaml's geometry). Heights: from what the stabilizer alone rides over
  # (10 mm) to beyond what the balanced lift passes (35 mm is stuck in every mode, measured).
  - name: crown_step
    obstacle: {kind: step, length_mm: 80, angle_deg: 180, span_deg: 75}
    heights_mm: [5, 10, 15, 20, 25, 30, 35, 40]
    quick_heights_mm: [10, 20, 30, 40]
    roll_deg: 0
