# A valid scenario naming a robot file with a problem: the error names the robot file.
robot: {file: robot_bad_unit.yaml}
