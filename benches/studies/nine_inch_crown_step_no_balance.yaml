# benches/studies/nine_inch_crown_step.yaml without the balanced lift (the paper's machine). Run:
# `obstacle_sweep benches/studies/nine_inch_crown_step_no_balance.yaml`.
base_study: nine_inch_crown_step.yaml
name: crown_step_9in_no_balance
two_wheel_balance: false
