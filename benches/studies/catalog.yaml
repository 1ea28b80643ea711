# The catalog over seeds (issue 15, item 6): every benches/scenarios/*.yaml, each in its own rescue
# mode and with its own keys, at seeds 1-16. Its outcomes are pinned in tests/catalog/outcomes.csv
# and checked by the ctest label `catalog` (tests/catalog/README.md); the README's catalog table is
# generated from those pins. Run by benches/monte_carlo (study/scenario_set.hpp):
#   build/benches/monte_carlo benches/studies/catalog.yaml --threads 2 --out out/catalog
# tests/catalog checks that this list is every file of benches/scenarios/, so a new scenario is not
# left out silently.
kind: scenario_set
name: catalog

scenarios:
  - ../scenarios/bend_45_3D_14in.yaml
  - ../scenarios/bend_90_1p5D_14in.yaml
  - ../scenarios/bend_90_1p5D_18in.yaml
  - ../scenarios/bend_90_1p5D_down_14in.yaml
  - ../scenarios/bend_90_1p5D_down_18in.yaml
  - ../scenarios/bend_90_1p5D_left_14in.yaml
  - ../scenarios/bend_90_1p5D_left_18in.yaml
  - ../scenarios/bend_90_1p5D_right_14in.yaml
  - ../scenarios/bend_90_1p5D_right_18in.yaml
  - ../scenarios/bend_90_1p5D_up_14in.yaml
  - ../scenarios/bend_90_1p5D_up_18in.yaml
  - ../scenarios/bend_90_3D_down_14in.yaml
  - ../scenarios/bend_90_3D_down_18in.yaml
  - ../scenarios/bend_90_3D_left_14in.yaml
  - ../scenarios/bend_90_3D_left_18in.yaml
  - ../scenarios/bend_90_3D_right_14in.yaml
  - ../scenarios/bend_90_3D_right_18in.yaml
  - ../scenarios/bend_90_3D_up_14in.yaml
  - ../scenarios/bend_90_3D_up_18in.yaml
  - ../scenarios/default.yaml
  - ../scenarios/default_creep.yaml
  - ../scenarios/incline_30_14in.yaml
  - ../scenarios/obstacles_weld_beads.yaml
  - ../scenarios/paper_large_obstacle.yaml
  - ../scenarios/reducer_14to12in.yaml
  - ../scenarios/rescue_demo.yaml
  - ../scenarios/riser_14in.yaml
  - ../scenarios/riser_bend_14in.yaml
  - ../scenarios/s_bend_45_3D_14in.yaml
  - ../scenarios/straight_9in.yaml
  - ../scenarios/straight_sediment_bed.yaml
  - ../scenarios/straight_sediment_dunes.yaml
  - ../scenarios/straight_sediment_mound.yaml
  - ../scenarios/tee_branch_14x12in.yaml
  - ../scenarios/tee_branch_18x12in.yaml
  - ../scenarios/tee_run_14x12in.yaml
  - ../scenarios/tee_run_18x12in.yaml
  - ../scenarios/tee_run_crown_14x13p5in.yaml
  - ../scenarios/tee_run_crown_18x17p46in.yaml
  - ../scenarios/tee_run_then_bend_14in.yaml
  - ../scenarios/weld_bead_stall_16in.yaml
  # Issue 18 item 4, appended so that the earlier trials keep their indices.
  - ../scenarios/extraction_14in_345mm.yaml
  - ../scenarios/insertion_345mm_14in.yaml
  - ../scenarios/insertion_lower_arms_345mm_14in.yaml

# Assumed: 16 seeds, the issue's count; 16/16 bounds the pass rate above 0.81 (Wilson 95 %).
seeds: {first: 1, last: 16}
