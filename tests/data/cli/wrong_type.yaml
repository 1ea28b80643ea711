# Wrong type: goal.distance_m must be a number.
name: cli_wrong_type
robot: {file: ../../../robots/smartcrawler.yaml}
pipe: {inner_diameter_in: 14, length_m: 2}
goal: {distance_m: far}
start: {settle_s: 0.2}
