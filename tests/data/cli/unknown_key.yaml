# Unknown scenario key: goal.distanse_m is a typo of distance_m.
name: cli_unknown_key
robot: {file: ../../../robots/smartcrawler.yaml}
pipe: {inner_diameter_in: 14, length_m: 2}
goal:
  distanse_m: 0.2
start: {settle_s: 0.2}
