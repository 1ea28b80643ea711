# Out of range: inclination is 0 (horizontal) to 90 deg (vertical riser).
name: cli_inclination_95deg
robot: {file: ../../../robots/smartcrawler.yaml}
pipe: {inner_diameter_in: 14, length_m: 2, inclination_deg: 95}
goal: {distance_m: 0.2}
start: {settle_s: 0.2}
