# The robot file does not exist; robot.file is resolved against this file's directory.
name: cli_missing_robot
robot: {file: no_such_robot.yaml}
pipe: {inner_diameter_in: 14, length_m: 2}
goal: {distance_m: 0.2}
start: {settle_s: 0.2}
