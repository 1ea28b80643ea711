# benches/studies/creep.yaml in still water (flow 0, as benches/studies/still_water.yaml), 4 seeds.
base_study: creep.yaml
name: obstacle_sweep_14in_creep_still_water
flow_speed_mps: 0
seeds: 4
