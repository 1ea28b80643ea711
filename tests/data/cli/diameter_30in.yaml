# Out of range: the robot's arm modules cover 9-22 in pipes.
name: cli_diameter_30in
robot: {file: ../../../robots/smartcrawler.yaml}
pipe: {inner_diameter_in: 30, length_m: 2}
goal: {distance_m: 0.2}
start: {settle_s: 0.2}
