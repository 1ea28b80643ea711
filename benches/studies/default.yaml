# The default obstacle-negotiation study of benches/obstacle_sweep (compiled into the binary; run a
# copy with `obstacle_sweep STUDY.yaml`). Every trial: the base scenario, one obstacle of one height
# at obstacle_at_s_m, the goal goal_past_obstacle_m past its far end, one rescue mode, one seed.
# Keys are checked strictly (src/config/study.hpp); units are in the key names.
name: obstacle_sweep_14in

# "default": the embedded benches/scenarios/default.yaml (14 in horizontal straight, 4 m, 0.2 m/s
# against the fitted flow, MEMS-class sensor noise), or a scenario file relative to this file.
base_scenario: default

# Study seed: replicate k of the p-th (obstacle, height) point runs with derive_seed(seed, p * seeds + k)
# (src/core/rng.hpp) in every rescue mode, so the modes see the same sensor noise. The seed drives
# the sensor noise.
seed: 1

# Trials per (obstacle, height, rescue mode). Assumed: 8 is the smallest n at which all-pass
# bounds the rate above ~0.68 (Wilson 95 %, docs/background.md); --quick uses quick_seeds.
seeds: 8
quick_seeds: 2

rescue: [off, reactive, predictive]

# Where each obstacle starts. Inferred from docs/physics-findings.md §9 (its experiments put the
# obstacle at s = 1.2 m): 0.7 m of drive from the 0.5 m start, past the 1 s speed ramp, before it.
obstacle_at_s_m: 1.2
# The goal: the body centre this far past the obstacle's far end. Assumed: 1 m is four robot
# lengths (the trailing wheels clear the obstacle about 0.1 m behind the centre) and 5 s at
# 0.2 m/s, time for an attitude lost on the far side to show; short, so that --quick fits in 5 min.
goal_past_obstacle_m: 1.0
# timeout = settle + speed ramp + drive distance at the goal speed + this. Assumed: 10 s leaves room
# for the rescue machine's slow passes, retries and backing up; a stalled run ends earlier as
# `stuck` (monitor.stuck_window_s 5 s of the base scenario).
timeout_margin_s: 10

obstacles:
  # A girth-weld bead, 10 mm wide, rounded (obstacles/weld_bead_5mm.yaml's width). Heights: docs/background.md, pipes and obstacles
  # quote 3-6 mm as the beads standards allow; §8 passed 1-3 mm and lost 5 mm (rescue off).
  - name: weld_bead
    obstacle: {kind: weld_bead, length_mm: 10}
    heights_mm: [1, 2, 3, 4, 5, 6]
    quick_heights_mm: [2, 4, 6]
    roll_deg: 0          # upright V stance, as the catalog's obstacles_weld_beads
  # A joint offset: the bore smaller all round (span 360 deg) over 0.5 m with sharp faces, the
  # geometry of obstacles/step_10mm.yaml (a misaligned spigot or a lining repair). Chosen over a
  # crown step because a real joint offset is a full ring, and §9 already shows crown steps of 6 mm
  # and more lost in every mode; the heights bracket the weld-bead range and the file's 10 mm.
  - name: step
    obstacle: {kind: step, length_mm: 500, angle_deg: 0, span_deg: 360}
    heights_mm: [1, 2, 3, 4, 6, 8, 10]
    quick_heights_mm: [2, 4, 8]
    roll_deg: 0
  # A sediment mound under the floor wheel: obstacles/mound_15mm_14in.yaml's recipe (0.5 m long,
  # 0.2 m wide, 5 mm voxels) with the height swept; the robot rolled 60 deg so that wheel 2 runs on
  # the floor (benches/scenarios/straight_sediment_mound.yaml). §8: 15 mm passed, 25 mm unstable.
  # The recipe needs at least two voxels of height (10 mm at 5 mm).
  - name: sediment_mound
    sediment: {kind: mound, resolution_mm: 5, length_m: 0.5, width_mm: 200}
    heights_mm: [10, 15, 20, 25, 30]
    quick_heights_mm: [10, 20, 30]
    roll_deg: 60
