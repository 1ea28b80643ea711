# benches/studies/crown_step.yaml without the balanced lift: the rescue machine as the paper's robot
# has it (an upper-arm retraction is released after 0.15 s, before the free robot tips). Run:
# `obstacle_sweep benches/studies/crown_step_no_balance.yaml`.
base_study: crown_step.yaml
name: crown_step_14in_no_balance
two_wheel_balance: false
