# The negotiation gate (ctest label `negotiation`, tests/negotiation/test_negotiation.cpp): a
# fixed-seed obstacle sweep whose exact counts guard the headline results. The counts in the test
# were measured with this file on main (see the test's header); a change that moves any of them
# changed obstacle negotiation and must say why.
name: negotiation_gate
base_scenario: default
seed: 2026
seeds: 4
quick_seeds: 4
rescue: [off, reactive, predictive]
obstacle_at_s_m: 1.2
goal_past_obstacle_m: 1.0
timeout_margin_s: 10
# The gate pins the recorded outcomes, which the artefact check never changes (it only adds columns
# and a report section; the sweep's own tests check it): off here, so the label does not pay for the
# reruns of every failure (about 2.2 x the sweep's time, docs/studies.md).
artefact_check: false
obstacles:
  # Sediment under the floor wheel (robot rolled 60 deg): at the default contact (analytic wall,
  # direct solve, creep) the 10 mm and 25 mm mounds are negotiated in every mode. With the earlier
  # rigid-Coulomb contact the 25 mm mound was lost by the stabilizer alone and by the reactive
  # rescue and negotiated by the predictive rescue (docs/physics-findings.md §3.2, §9).
  - name: sediment_mound
    sediment: {kind: mound, resolution_mm: 5, length_m: 0.5, width_mm: 200}
    heights_mm: [10, 25]
    quick_heights_mm: [10, 25]
    roll_deg: 60
  # A 6 mm weld bead (within the 3-6 mm standards allow): lost by the stabilizer alone and by both
  # rescue modes with this robot (docs/physics-findings.md §8-§9).
  - name: weld_bead
    obstacle: {kind: weld_bead, length_mm: 10}
    heights_mm: [6]
    quick_heights_mm: [6]
    roll_deg: 0
