# The default Monte Carlo study of benches/monte_carlo: ~10 s trials (1 s settle, 1 s ramp, 1.6 m
# at 0.2 m/s) in a straight pipe past one partial joint offset, with the robot's physical
# parameters, the flow, the obstacle, the sensor noise and the pipe size uncertain.
#   build/benches/monte_carlo benches/studies/monte_carlo.yaml --threads 2 --out out/mc
# Keys are checked strictly (src/config/mc_study.hpp); each parameter names the scenario field it
# perturbs, its unit in the name, and says where its distribution comes from.
name: monte_carlo_14in

# Trial i runs with derive_seed(seed, i) (src/core/rng.hpp).
seed: 1
# Assumed: 20, the benchmark size of the issue (1 and 2 threads); pass --trials for more.
trials: 20

# The sensitivity of the outcome and the margins to the parameters below: a Sobol (Saltelli) design
# run after the 20 plain trials, as trials 20-723 (src/config/mc_study.hpp, docs/studies.md;
# report.md's Sensitivity section). Assumed: 4 independent replicates (a t interval over them) of
# 16 base rows of the Sobol' sequence, 4 x 16 x (9 + 2) = 704 runs: the smallest design whose
# indices on failure resolve the leading parameters (docs/physics-findings.md section 12). Sobol
# rather than Morris: a Morris grid of 4 levels puts the patch's angle only at 0, 120, 240 and 360
# deg, which is 3 places, in step with the robot's three wheels (section 12).
sensitivity: {method: sobol, base_samples: 16, replicates: 4, sampling: sobol_sequence}

# The base scenario, inline (the embedded robot robots/smartcrawler.yaml, since no robot is named).
# Every key left out takes the scenario.hpp default, as in benches/scenarios/default.yaml.
base_scenario:
  inline:
    name: monte_carlo_base
    pipe: {inner_diameter_in: 14, length_m: 3, inclination_deg: 0}
    flow: {speed_mps: fitted, direction: against}
    # Assumed: 1.6 m makes a ~10 s trial (1 s settle + 1 s ramp + 8 s at 0.2 m/s), the issue's size.
    goal: {distance_m: 1.6, speed_mps: 0.2, acceleration_mps2: 0.2, timeout_s: 20}
    start: {axial_position_m: 0.5, settle_s: 1}
    sensors: {imu_angle_noise_deg: 0.05, imu_rate_noise_deg_s: 0.2, speed_noise_mps: 0.002,
              localization: odometry, encoder_noise_deg: 0.1, encoder_counts_per_rev: 1000}
    # A partial joint offset (a lining patch, 90 deg of the wall): the geometry of
    # obstacles/step_10mm.yaml's kind with a small height; height, place and angle are drawn below.
    obstacles:
      - {kind: step, at_s_m: 1.2, height_mm: 3, length_mm: 300, angle_deg: 0, span_deg: 90}

parameters:
  - field: robot.wheel_friction
    distribution: uniform
    low: 0.45
    high: 0.75
    source: assumed
    note: "+-25 % around the robot file's 0.6 (rubber on a wet wall, itself assumed; the paper gives none)"
  - field: flow.speed_mps
    distribution: normal
    mean: 0.43
    stddev: 0.1
    low: 0.2
    high: 0.7
    source: inferred
    note: "centred on the drag fit's 0.43 m/s (robot drag points, paper Sec. IV-C); the spread is assumed"
  - field: robot.spring_stiffness_factor
    distribution: normal
    mean: 1
    stddev: 0.05
    low: 0.85
    high: 1.15
    source: assumed
    note: "a +-10 % spring-rate tolerance taken as 2 sigma, common for catalogue compression springs"
  - field: robot.body_mass_kg
    distribution: uniform
    low: 0.32
    high: 0.48
    source: assumed
    note: "+-20 % around the robot file's 0.40 kg central processor: battery and electronics options"
  - field: obstacle.height_mm
    distribution: uniform
    low: 1
    high: 6
    source: inferred
    note: "docs/physics-findings.md: 1-3 mm obstacles passed, >= 5-6 mm lost; the range brackets the change"
  - field: obstacle.at_s_m
    distribution: uniform
    low: 1.0
    high: 1.4
    source: assumed
    note: "after the speed ramp (the robot reaches 0.2 m/s by s = 0.6 m) and with 0.5 m+ of goal beyond"
  - field: obstacle.angle_deg
    distribution: uniform
    low: 0
    high: 360
    source: assumed
    note: "a patch anywhere around the wall"
  - field: sensors.noise_factor
    distribution: uniform
    low: 0.5
    high: 2
    source: assumed
    note: "the base noise is MEMS-class and assumed; half to twice covers better and worse IMUs"
  - field: pipe.inner_diameter_in
    distribution: choice
    values: [12, 14, 16]
    source: assumed
    note: "the robot's arm-module catalogue sizes around the default 14 in (robots/smartcrawler.yaml)"
