# The robot file does not exist; the path is relative to this file's directory.
robot: {file: ../config/no_such_robot.yaml}
