"""An example of inpipe from Python (docs/python.md): one scenario over a few seeds, a dict variant
of it, and a small Monte Carlo study with a progress line. Run from the repository root:
    PYTHONPATH=build/python /usr/bin/python3 python/examples/seeds_and_study.py
"""
import sys

import numpy as np

import inpipe

# One scenario file, three seeds: the summary as a dict, the trajectory as a structured array.
for seed in (1, 2, 3):
    r = inpipe.run("benches/scenarios/default.yaml", seed=seed)
    t = r["trajectory"]
    driving = t[t["phase"] == "drive"]
    print("seed %d: %s, max |pitch| %.3f deg, mean lower-wheel normal force %.2f N"
          % (seed, r["summary"]["outcome"], np.abs(driving["pitch_deg"]).max(),
             np.mean([driving["wheel2_normal_N"], driving["wheel3_normal_N"]])))

# A scenario as a dict: the same strict checks as a file (robot.file is relative to base_dir).
scenario = {
    "name": "riser_dict",
    "robot": {"file": "robots/smartcrawler.yaml"},
    "pipe": {"inner_diameter_in": 14, "length_m": 3, "inclination_deg": 90},
    "goal": {"distance_m": 0.5, "speed_mps": 0.1},
}
r = inpipe.run(scenario, rescue="off")
print("riser at 0.1 m/s:", r["summary"]["outcome"], "- mean torques", r["summary"]["mean_wheel_torque_Nm"])
try:
    inpipe.run(dict(scenario, goal={"speed_mps": 9}))
except inpipe.InputError as e:
    print("refused:", e.key_path, "-", e)

# A Monte Carlo study through the project's study runner, with a progress callback.
def progress(done, total):
    sys.stdout.write("\r  monte carlo: %d/%d trials" % (done, total))
    sys.stdout.flush()

s = inpipe.run_monte_carlo("benches/studies/monte_carlo.yaml", "out/py_mc", trials=4, threads=2, progress=progress)
print("\n  ran %d, resumed %d; trials.csv:" % (s["ran"], s["resumed"]))
for row in inpipe.read_trials("out/py_mc"):
    print("   ", row["trial"], row["outcome"])
