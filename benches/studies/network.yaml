# The network study of issue 15: every 90 deg bend of the catalog (1.5D and 3D, turning up, down,
# left and right, in 14 and 18 in), the 45 deg S-bend, the riser entered and left through bends,
# and a tee run followed by a bend; seeds 1-16 of each, with the default localization (fused) and
# with wheel odometry alone beside it. Run by benches/monte_carlo (study/scenario_set.hpp):
#   build/benches/monte_carlo benches/studies/network.yaml --threads 2 --out out/network
# Keys are checked strictly (config/scenario_set.hpp). Each case is its catalog file as it stands
# (rescue off, the phase machine, against the fitted flow at 0.1 m/s); the seed is the file's
# sim.seed, so trial (case, seed k) replays with `inpipe run CASE --seed k` and the variant's key.
kind: scenario_set
name: network

scenarios:
  - ../scenarios/bend_90_1p5D_up_14in.yaml
  - ../scenarios/bend_90_1p5D_down_14in.yaml
  - ../scenarios/bend_90_1p5D_left_14in.yaml
  - ../scenarios/bend_90_1p5D_right_14in.yaml
  - ../scenarios/bend_90_3D_up_14in.yaml
  - ../scenarios/bend_90_3D_down_14in.yaml
  - ../scenarios/bend_90_3D_left_14in.yaml
  - ../scenarios/bend_90_3D_right_14in.yaml
  - ../scenarios/bend_90_1p5D_up_18in.yaml
  - ../scenarios/bend_90_1p5D_down_18in.yaml
  - ../scenarios/bend_90_1p5D_left_18in.yaml
  - ../scenarios/bend_90_1p5D_right_18in.yaml
  - ../scenarios/bend_90_3D_up_18in.yaml
  - ../scenarios/bend_90_3D_down_18in.yaml
  - ../scenarios/bend_90_3D_left_18in.yaml
  - ../scenarios/bend_90_3D_right_18in.yaml
  - ../scenarios/s_bend_45_3D_14in.yaml
  - ../scenarios/riser_bend_14in.yaml
  - ../scenarios/tee_run_then_bend_14in.yaml

# Assumed: 16 seeds, the issue's count; 16/16 bounds the pass rate above 0.81 (Wilson 95 %).
seeds: {first: 1, last: 16}

# The sensors, the contact and the localization are the defaults (realistic MEMS-class noise with
# the accelerometer's 0.05 m/s^2 and 2 mg bias, fused localization, issue 16's converged contact);
# the odometry variant states wheel odometry for the comparison.
variants:
  localization:
    fused: {sensors.localization: fused}
    odometry: {sensors.localization: odometry}
