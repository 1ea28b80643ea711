# Out of range: the robot's top speed is 1.56 m/s.
name: cli_goal_speed_2mps
robot: {file: ../../../robots/smartcrawler.yaml}
pipe: {inner_diameter_in: 14, length_m: 2}
goal: {distance_m: 0.2, speed_mps: 2}
start: {settle_s: 0.2}
