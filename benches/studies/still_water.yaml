# The default study (benches/studies/default.yaml: 14 in straight, 0.2 m/s, same obstacles, heights and
# modes, 4 seeds) in still water: the flow speed set to 0, so the drag is the robot's own motion
# through the water only (the drag law's c v^2, 1.3 N at 0.2 m/s instead of 13.4 N against the
# fitted 0.43 m/s flow). Separates what the obstacle's geometry does from what the traction the
# drag leaves does. Run: `obstacle_sweep benches/studies/still_water.yaml`.
base_study: default.yaml
name: obstacle_sweep_14in_still_water
flow_speed_mps: 0
# 4 seeds per point, as the 9 in studies (benches/studies/nine_inch.yaml says why).
seeds: 4
