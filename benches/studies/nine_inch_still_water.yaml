# The 9 in study (benches/studies/nine_inch.yaml) in still water at the default study's 0.2 m/s:
# flow speed 0, so the drag is the robot's own motion only (1.3 N at 0.2 m/s). Against the fitted
# flow the 9 in variant is traction-limited even on a clean pipe above 0.1 m/s (benches/scenarios/
# straight_9in.yaml); this study shows what its geometry alone allows.
# Run: `obstacle_sweep benches/studies/nine_inch_still_water.yaml`.
base_study: nine_inch.yaml
name: obstacle_sweep_9in_still_water
flow_speed_mps: 0
goal_speed_mps: 0.2
