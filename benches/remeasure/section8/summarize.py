#!/usr/bin/env python3
"""docs/physics-findings.md section 8's tables from one scenario-set study's trials.csv.

usage: summarize.py STUDY_OUT_DIR
Prints, per case and variant (in the study's order): passed k/n with the Wilson 95 % interval, the
outcome counts, the range of s where the runs ended (the "s = X m" of each outcome's detail), the
largest |pitch| and |yaw| after the transient, the range of rescue activations, and the first
non-passing trial's detail.
"""
import csv
import math
import re
import sys


def wilson(k, n, z=1.959964):
    if n == 0:
        return (0.0, 1.0)
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (max(0.0, c - h), min(1.0, c + h))


def main():
    rows = list(csv.DictReader(open(f"{sys.argv[1]}/trials.csv")))
    groups = {}
    for r in rows:
        groups.setdefault((r["case"], r["variant"]), []).append(r)
    print("| case | variant | passed | Wilson 95 % | outcomes | s at the end (m) | max pitch, yaw (deg) | activations | first failure |")
    print("|---|---|---|---|---|---|---|---|---|")
    for (case, variant), g in groups.items():
        k = sum(r["outcome"] == "passed" for r in g)
        lo, hi = wilson(k, len(g))
        counts = {}
        for r in g:
            counts[r["outcome"]] = counts.get(r["outcome"], 0) + 1
        s = []
        for r in g:
            m = re.findall(r"s = (-?[0-9.]+) m", r["outcome_detail"])
            if m:
                s.append(float(m[-1]))
        s_txt = f"{min(s):.3f}-{max(s):.3f}" if s else "-"
        pitch = max(float(r["max_abs_pitch_deg"]) for r in g)
        yaw = max(float(r["max_abs_yaw_deg"]) for r in g)
        act = [int(r["rescue_activations"]) for r in g]
        fail = next((r for r in g if r["outcome"] != "passed"), None)
        fail_txt = f"seed {fail['seed']}: {fail['outcome']}, {fail['outcome_detail']}" if fail else "-"
        outs = ", ".join(f"{o} {c}" for o, c in counts.items())
        print(f"| {case} | {variant} | {k}/{len(g)} | {lo:.2f}-{hi:.2f} | {outs} | {s_txt} | {pitch:.2f}, {yaw:.2f} | "
              f"{min(act)}-{max(act)} | {fail_txt} |")


if __name__ == "__main__":
    main()
