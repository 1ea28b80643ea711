# Malformed: the flow map on line 4 is never closed (the parser notices on line 5).
name: malformed
robot: {file: ../../../robots/smartcrawler.yaml}
pipe: {inner_diameter_in: 14, length_m: 4
goal:
  distance_m: 3
