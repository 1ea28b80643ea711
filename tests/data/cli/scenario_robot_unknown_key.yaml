# A valid scenario whose robot file has an unknown key: the error names the robot file.
name: cli_robot_unknown_key
robot: {file: robot_unknown_key.yaml}
pipe: {inner_diameter_in: 14, length_m: 2}
goal: {distance_m: 0.2}
start: {settle_s: 0.2}
