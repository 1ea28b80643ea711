"""inpipe from Python: run the in-pipe robot testbed's scenarios and studies.

    import inpipe
    r = inpipe.run("benches/scenarios/default.yaml", seed=3, rescue="predictive")
    r["summary"]["outcome"]            # summary.json as a dict
    r["trajectory"]["pitch_deg"]       # trajectory.csv as a NumPy structured array

A scenario is a file path, a dict (checked by the same strict schema as a file: a bad key raises
inpipe.InputError naming it), or None for the embedded default. docs/python.md has more.
"""
import csv
import json
import os

def _import_numpy():
    """NumPy, also for an interpreter of the build's Python version that lacks it (a pyenv python3
    ahead of Debian's on PATH): the build's interpreter's NumPy is then added to sys.path."""
    import sys
    try:
        import numpy
        return numpy
    except ImportError:
        from . import _build_python
        if sys.version_info[:2] != _build_python.version or not _build_python.numpy_dir \
                or not os.path.isdir(os.path.join(_build_python.numpy_dir, "numpy")):
            raise
        sys.path.append(_build_python.numpy_dir)
        import numpy
        return numpy


try:
    np = _import_numpy()
except ImportError as e:  # say which interpreter lacks it: Debian's python3-numpy is for /usr/bin/python3
    import sys
    raise ImportError("inpipe needs NumPy, which %s (Python %s) cannot import: use Debian's /usr/bin/python3 with "
                      "python3-numpy (scripts/install-deps.sh installs it)" % (sys.executable, sys.version.split()[0])) from e

from . import _inpipe
from ._inpipe import InputError, __version__

__all__ = ["run", "run_sweep", "run_monte_carlo", "read_trials", "InputError", "default_scenario_yaml", "__version__"]


def _trajectory(t):
    """The trajectory dict of the extension as a structured array, columns in trajectory.csv's order."""
    values = t["values"]
    numeric = {name: values[:, k] for k, name in enumerate(t["numeric_columns"])}
    width = max([len(p) for p in t["phase"]] + [1])
    fields, arrays = [], []
    for name in t["header"]:
        if name == "phase":
            fields.append((name, "U%d" % width))
            arrays.append(np.array(t["phase"], dtype="U%d" % width))
        else:
            fields.append((name, "f8"))
            arrays.append(numeric[name])
    out = np.empty(len(t["phase"]), dtype=fields)
    for (name, _), a in zip(fields, arrays):
        out[name] = a
    return out


def run(scenario=None, seed=None, rescue=None, out=None, base_dir=None):
    """Runs one scenario and returns {"summary": dict, "trajectory": structured array, "resolved_yaml": str}.

    scenario: a path to a scenario file, a dict of the scenario's sections (as the YAML file would
        hold them), or None for the embedded default (benches/scenarios/default.yaml).
    seed, rescue: override sim.seed and rescue.mode ("off", "reactive", "predictive"), as the CLI's
        --seed and --rescue do; the resolved scenario records the values used.
    out: a directory to write summary.json, trajectory.csv and resolved.yaml into (as inpipe run --out).
    base_dir: where a dict's relative paths (robot.file, network.file, ...) are resolved; default the
        current directory. A file's are resolved against the file's own directory.
    Bad input raises InputError (a ValueError) with .file and .key_path; the same scenario and seed
    give the same trajectory, bit for bit.
    """
    if scenario is None:
        kind, text, name = "default", "", "<embedded default>"
    elif isinstance(scenario, (str, os.PathLike)):
        kind, text, name = "file", os.fspath(scenario), os.fspath(scenario)
    elif isinstance(scenario, dict):
        # JSON is YAML: the dict goes through the same loader as a file (config::load_scenario_text).
        kind, text, name = "text", json.dumps(scenario), "<dict>"
    else:
        raise TypeError("scenario: expected a path, a dict or None, got %s" % type(scenario).__name__)
    if seed is not None and (not isinstance(seed, int) or isinstance(seed, bool) or seed < 0 or seed >= 2 ** 64):
        raise InputError("<python>: seed: expected an integer in [0, 2^64 - 1], got %r" % (seed,))
    raw = _inpipe.run_scenario(kind, text, name, os.fspath(base_dir) if base_dir else os.getcwd(), seed, rescue,
                               os.fspath(out) if out is not None else None)
    return {
        "summary": json.loads(raw["summary_json"]),
        "trajectory": _trajectory(raw["trajectory"]),
        "resolved_yaml": raw["resolved_yaml"],
    }


def _shard(shard):
    if shard is None:
        return 0, 1
    i, n = shard
    return int(i), int(n)


def run_sweep(out, study=None, quick=False, threads=1, shard=None, progress=None):
    """Runs an obstacle sweep (benches/obstacle_sweep's study runner) into the directory out.

    study: a study file (benches/studies/*.yaml) or None for the compiled-in default study.
    quick: the study's quick heights and seeds. threads: worker threads. shard: (i, N) to run the
    trials k with k mod N == i. progress: called as progress(done, total) on this thread about four
    times a second and once at the end. A rerun into the same out resumes. Returns how it ran
    ({"out", "ran", "resumed", "threads", "wall_s", "rows", "complete", "sweep_csv"}).
    """
    i, n = _shard(shard)
    return _inpipe.run_sweep(os.fspath(study) if study else "", bool(quick), os.fspath(out), int(threads), i, n, progress)


def run_monte_carlo(study, out, trials=0, threads=1, shard=None, progress=None):
    """Runs a Monte Carlo study (benches/monte_carlo's runner) into out: trials=0 takes the study's
    own count, a number overrides it without editing the file. Other arguments as run_sweep."""
    i, n = _shard(shard)
    return _inpipe.run_monte_carlo(os.fspath(study), int(trials), os.fspath(out), int(threads), i, n, progress)


def read_trials(out):
    """A study directory's trials.csv as a list of dicts (one per trial, values as strings)."""
    with open(os.path.join(os.fspath(out), "trials.csv"), newline="") as f:
        return list(csv.DictReader(f))


def default_scenario_yaml():
    """The embedded default scenario with every key spelled out (a starting point for a dict)."""
    return _inpipe.default_scenario_yaml()
