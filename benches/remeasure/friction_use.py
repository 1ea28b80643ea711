#!/usr/bin/env python3
"""physics-findings section 3.1's friction-use table from one run's trajectory.csv.

usage: friction_use.py RUN_DIR MU WHEEL_RADIUS_M
Prints, for the rest window (t = 2-3 s of a 3 s settle) and the drive window (t >= 6 s), the mean
normal force N_i, the friction use |F_i| / (mu N_i) and, for the lower wheels (2, 3), the lateral
part sqrt(F^2 - (tau / r_w)^2) estimated from the wheel torque (the wheels do not slip).
"""
import csv
import math
import sys


def means(rows, t0, t1, mu, r_w):
    sel = [r for r in rows if t0 <= float(r["t_s"]) < t1]
    out = {}
    for i in (1, 2, 3):
        n = [float(r[f"wheel{i}_normal_N"]) for r in sel]
        f = [float(r[f"wheel{i}_friction_N"]) for r in sel]
        tq = [float(r[f"wheel{i}_torque_Nm"]) for r in sel]
        use = [fi / (mu * ni) for fi, ni in zip(f, n) if ni > 0]
        lat = [math.sqrt(max(0.0, fi * fi - (ti / r_w) ** 2)) for fi, ti in zip(f, tq)]
        out[i] = (sum(n) / len(n), sum(use) / len(use), sum(lat) / len(lat))
    return out, len(sel)


def main():
    run, mu, r_w = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
    rows = list(csv.DictReader(open(f"{run}/trajectory.csv")))
    for name, (t0, t1) in (("rest", (2.0, 3.0)), ("drive", (6.0, 1e9))):
        m, k = means(rows, t0, t1, mu, r_w)
        print(f"{run} {name} ({k} samples): N {m[1][0]:.2f} / {m[2][0]:.2f} / {m[3][0]:.2f} N, "
              f"friction use {m[1][1]:.2f} / {m[2][1]:.2f} / {m[3][1]:.2f}, "
              f"lower wheels' lateral {m[2][2]:.2f} / {m[3][2]:.2f} N")


if __name__ == "__main__":
    main()
