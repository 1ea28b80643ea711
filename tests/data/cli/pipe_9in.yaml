# Within the loader's 9-22 in range, but physically impossible: no arm module spans a 9 in pipe.
name: cli_pipe_9in
robot: {file: ../../../robots/smartcrawler.yaml}
pipe: {inner_diameter_in: 9, length_m: 2}
goal: {distance_m: 0.2}
start: {settle_s: 0.2}
