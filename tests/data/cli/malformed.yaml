# Malformed YAML: the flow map on line 4 is never closed (the parser notices on line 5).
name: cli_malformed
robot: {file: ../../../robots/smartcrawler.yaml}
pipe: {inner_diameter_in: 14, length_m: 2
goal:
  distance_m: 0.2
