"""The Python package against the command-line tools it wraps: the same scenario gives the same
trajectory bytes through inpipe.run and `inpipe run`, a dict scenario is checked like a file, and a
Monte Carlo study run from Python with a progress callback writes the trials.csv `monte_carlo` writes."""
import json
import os
import subprocess

import numpy as np
import pytest

import inpipe

REPO = os.environ.get("INPIPE_SOURCE_DIR", os.getcwd())
CLI = os.environ.get("INPIPE_CLI", os.path.join(REPO, "build", "inpipe"))
MC = os.environ.get("INPIPE_MC", os.path.join(REPO, "build", "benches", "monte_carlo"))

SHORT = {
    "name": "py_short",
    "robot": {"file": os.path.join(REPO, "robots", "smartcrawler.yaml")},
    "goal": {"distance_m": 0.2},
    "start": {"settle_s": 0.2},
}


def write_yaml(path, d):
    with open(path, "w") as f:
        json.dump(d, f)  # JSON is YAML


def test_run_gives_summary_dict_and_structured_trajectory(tmp_path):
    r = inpipe.run(SHORT, seed=3, rescue="predictive", out=tmp_path / "run")
    s = r["summary"]
    assert s["outcome"] == "passed"
    assert s["seed"] == 3
    t = r["trajectory"]
    assert isinstance(t, np.ndarray) and t.dtype.names is not None
    assert t.dtype["phase"].kind == "U" and t.dtype["t_s"] == np.float64
    # The columns and rows are trajectory.csv's, which the same call wrote.
    with open(tmp_path / "run" / "trajectory.csv") as f:
        header = f.readline().strip().split(",")
        rows = [line.strip().split(",") for line in f if line.strip()]
    assert list(t.dtype.names) == header
    assert len(t) == len(rows)
    k = header.index("pitch_deg")
    assert np.array_equal(t["pitch_deg"], np.array([float(row[k]) for row in rows]))
    assert "seed: 3" in r["resolved_yaml"] and "mode: predictive" in r["resolved_yaml"]


def test_same_bytes_as_the_cli(tmp_path):
    path = tmp_path / "short.yaml"
    write_yaml(path, SHORT)
    inpipe.run(str(path), seed=5, out=tmp_path / "py")
    subprocess.run([CLI, "run", str(path), "--seed", "5", "--out", str(tmp_path / "cli"), "--quiet"], check=True)
    for name in ("trajectory.csv", "resolved.yaml"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name


def test_dict_and_file_give_the_same_run(tmp_path):
    path = tmp_path / "short.yaml"
    write_yaml(path, SHORT)
    a = inpipe.run(SHORT)["trajectory"]
    b = inpipe.run(str(path))["trajectory"]
    assert np.array_equal(a, b)


def test_bad_key_in_a_dict_names_it():
    bad = dict(SHORT, goal={"distnce_m": 0.2})
    with pytest.raises(inpipe.InputError) as e:
        inpipe.run(bad)
    assert isinstance(e.value, ValueError)
    assert e.value.key_path == "goal.distnce_m"
    assert e.value.file == "<dict>"
    assert "distnce_m" in str(e.value) and "distance_m" in str(e.value)  # names the key and what is allowed


def test_bad_values_raise_input_errors():
    with pytest.raises(inpipe.InputError) as e:
        inpipe.run(dict(SHORT, goal={"distance_m": -1}))
    assert e.value.key_path == "goal.distance_m"
    with pytest.raises(inpipe.InputError) as e:
        inpipe.run(SHORT, rescue="sometimes")
    assert e.value.key_path == "rescue"
    with pytest.raises(inpipe.InputError):
        inpipe.run(SHORT, seed=-1)
    with pytest.raises(inpipe.InputError) as e:
        inpipe.run("no_such_scenario.yaml")
    assert "no_such_scenario.yaml" in str(e.value)
    with pytest.raises(TypeError):
        inpipe.run(42)


TINY_MC = """name: py_tiny_mc
seed: 11
trials: 6
base_scenario:
  inline:
    name: tiny_base
    pipe: {inner_diameter_in: 14, length_m: 2}
    goal: {distance_m: 0.25, speed_mps: 0.2, acceleration_mps2: 0.2, timeout_s: 6}
    start: {axial_position_m: 0.5, settle_s: 0.5}
parameters:
  - {field: robot.wheel_friction, distribution: uniform, low: 0.5, high: 0.7, source: assumed, note: test}
  - {field: flow.speed_mps, distribution: normal, mean: 0.4, stddev: 0.1, low: 0.2, high: 0.6, source: assumed, note: test}
"""


def test_monte_carlo_from_python_with_progress_matches_the_bench(tmp_path):
    study = tmp_path / "study.yaml"
    study.write_text(TINY_MC)
    calls = []
    s = inpipe.run_monte_carlo(study, tmp_path / "py", trials=3, threads=2, progress=lambda d, n: calls.append((d, n)))
    assert s["ran"] == 3 and s["rows"] == 3
    assert calls and calls[-1] == (3, 3)
    assert all(a[0] <= b[0] for a, b in zip(calls, calls[1:])) and all(n == 3 for _, n in calls)
    subprocess.run([MC, str(study), "--trials", "3", "--out", str(tmp_path / "bench")], check=True, capture_output=True)
    assert (tmp_path / "py" / "trials.csv").read_bytes() == (tmp_path / "bench" / "trials.csv").read_bytes()
    rows = inpipe.read_trials(tmp_path / "py")
    assert [int(r["trial"]) for r in rows] == [0, 1, 2]
    # A rerun resumes: nothing left to run.
    again = inpipe.run_monte_carlo(study, tmp_path / "py", trials=3)
    assert again["ran"] == 0 and again["resumed"] == 3


def test_an_exception_in_the_progress_callback_is_raised_after_the_study(tmp_path):
    study = tmp_path / "study.yaml"
    study.write_text(TINY_MC)

    def boom(done, total):
        raise RuntimeError("stop")

    with pytest.raises(RuntimeError, match="stop"):
        inpipe.run_monte_carlo(study, tmp_path / "x", trials=2, progress=boom)
    # The trials themselves finished and are in the journal.
    assert inpipe.run_monte_carlo(study, tmp_path / "x", trials=2)["resumed"] == 2


def test_bad_study_arguments():
    with pytest.raises(inpipe.InputError) as e:
        inpipe.run_monte_carlo("no_such_study.yaml", "out_x")
    assert "no_such_study.yaml" in str(e.value)
    with pytest.raises(inpipe.InputError) as e:
        inpipe.run_sweep("out_x", threads=0)
    assert e.value.key_path == "threads"
