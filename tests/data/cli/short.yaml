# A short valid run (about 1.2 s of sim time) for CLI tests where the run itself is not the point.
name: cli_short
robot: {file: ../../../robots/smartcrawler.yaml}
pipe: {inner_diameter_in: 14, length_m: 2}
goal: {distance_m: 0.2}
start: {settle_s: 0.2}
sensors: {imu_angle_noise_deg: 0.05, imu_rate_noise_deg_s: 0.2, speed_noise_mps: 0.002}
