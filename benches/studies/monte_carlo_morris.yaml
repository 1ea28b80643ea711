# The Morris screening of benches/studies/monte_carlo.yaml: the same base scenario and uncertain
# parameters, run on a Morris design instead of independent draws (design.method morris; the
# points and the seeds: src/stats/include/inpipe/stats/sensitivity.hpp), so that report.md ranks
# the parameters by their elementary effects on failure and on the margins.
#   build/benches/monte_carlo benches/studies/monte_carlo_morris.yaml --threads 2 --out out/mc_morris
# Assumed: 8 trajectories (9 parameters: 80 runs), the smallest r at which mu*'s standard error is
# reported with some meaning; the artefact check is left out here (it would triple the cost of the
# failures; benches/studies/monte_carlo.yaml runs it).
name: monte_carlo_14in_morris

# The design's points and seeds derive from this seed (src/stats/sensitivity.cpp).
seed: 1
# Not read by a design (the design sets the runs); kept as the plain study's.
trials: 20
# Assumed: 6 levels. With 4 the grid puts the patch's angle only at 0, 120, 240 and 360 deg, midway
# between the three wheels of the V stance (60, 180, 300 deg), so no grid point has a wheel on the
# patch and its height shows no effect (docs/physics-findings.md section 12); 6 levels give
# 0, 72, ..., 360 deg.
design: {method: morris, trajectories: 8, levels: 6}
artefact_check: false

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
