"""tovsim from Python: grasps scored by the task-oriented velocity manipulability cost (TOV).

    import tovsim
    sc = tovsim.load("scenarios/exp2_T2.yaml", overrides={"tov.samples": 51})
    r = sc.evaluate()                  # H, its gradient, sigma_min, feasibility, the costs
    many = sc.evaluate_many(grasps)    # (N, 7) in, arrays out, on all cores without the GIL
    best = sc.optimize()               # as `tovsim optimize --json`
    trial = sc.trial(my_operator)      # a haptic trial with an operator written in Python
    trial.run(); trial.save("out/py")
    tovsim.run("scenarios/exp2_T1.yaml", "out/run", trials=10)
    table = tovsim.read("out/run")     # dict of columns; tovsim.read_frame: a pandas DataFrame

Frames and units as everywhere in tovsim: grasps are x y z qw qx qy qz, the gripper's pose in the
object frame at the start of the path (m); gradients per m (3) and per rad (3) in the object frame;
wrenches N and N m in the master frame. docs/python.md has the whole API.
"""
import csv
import io
import json
import os
from pathlib import Path

from ._tovsim import ConfigError, Interrupted, ModelError, Scenario, Trial, perturb_grasp
from . import _tovsim

__all__ = ["ConfigError", "ModelError", "Interrupted", "Scenario", "Trial", "load", "run", "read", "read_frame",
           "data_folder", "perturb_grasp"]


def _sets(overrides):
    """{key: value} as the command line's --set key=value, the value in YAML (JSON is YAML)."""
    if overrides is None:
        return []
    if not isinstance(overrides, dict):
        raise TypeError("overrides: expected a dict {key: value}, got %s" % type(overrides).__name__)
    return ["%s=%s" % (k, json.dumps(v)) for k, v in overrides.items()]


def load(scenario_path, overrides=None):
    """The scenario file `scenario_path` with `overrides` ({key: value}, as --set key=value; a dotted
    key names a nested one, e.g. {"haptic.cue_gains.rotation": 0.05}), by the command line's strict
    loader. A bad file or key raises ConfigError (ModelError for a bad model) with the message the
    command line prints: file:line:column and what is wrong."""
    return Scenario(os.fspath(scenario_path), _sets(overrides))


def run(scenario_path, out, trials=1, seed=1, threads=0, overrides=None, traces=True, quiet=True):
    """The scenario's haptic batch into the folder `out`, as `tovsim run`: every trial in each of its
    conditions, operator k seeded from (seed, k), on `threads` threads (0: all cores) with the GIL
    released. A rerun into the same folder resumes it. Returns {folder, ran, resumed, wall_seconds};
    read the trials back with read(out)."""
    return _tovsim._run(os.fspath(scenario_path), os.fspath(out), trials, seed, threads, _sets(overrides), traces,
                        quiet)


def _integer(cell):
    try:
        return int(cell)
    except ValueError:
        return None


def _number(cell):
    try:
        return float(cell) if cell != "" else float("nan")
    except ValueError:
        return None


def _columns(text):
    rows = list(csv.reader(io.StringIO(text)))
    if not rows:
        return {}
    header, body = rows[0], rows[1:]
    import numpy as np
    out = {}
    for i, name in enumerate(header):
        cells = [r[i] for r in body]
        integers = [_integer(c) for c in cells]
        numbers = [_number(c) for c in cells]
        if cells and all(n is not None for n in integers):  # trial numbers, counts, seeds: exact
            out[name] = np.array(integers, dtype=np.uint64 if max(integers) >= 2**63 else np.int64)
        elif cells and all(n is not None for n in numbers) and any(c != "" for c in cells):
            out[name] = np.array(numbers, dtype=float)  # empty cells (values that do not exist) are NaN
        else:
            out[name] = cells
    return out


def _collected(folders, traces, table):
    """`tovsim collect` of the folders, each CSV made a table by `table`."""
    t = _tovsim._collect([os.fspath(f) for f in folders], traces)
    return (table(t["csv"]), table(t["traces_csv"])) if traces else table(t["csv"])


def read(*folders, traces=False):
    """Every trial of the batches below `folders` (a run, a sweep's points, a reproduce, shards, live
    sessions, saved Python trials) as one table, as `tovsim collect`: a dict of columns, numeric ones
    as int64 arrays where every cell is an integer, else float arrays (NaN for an empty cell), the
    others as lists of str. With traces=True, a pair (trials, trace rows)."""
    return _collected(folders, traces, _columns)


def read_frame(*folders, traces=False):
    """read() as a pandas DataFrame (Debian's python3-pandas), or a pair of them with traces=True."""
    import pandas as pd
    return _collected(folders, traces, lambda text: pd.read_csv(io.StringIO(text), keep_default_na=False,
                                                               na_values=[""]))


def data_folder():
    """The folder of tovsim's scenarios/ and models/: <prefix>/share/tovsim beside an installed
    module, else the source tree it was built from."""
    here = Path(__file__).resolve().parents  # <prefix>/lib/python3.X/dist-packages/tovsim/__init__.py
    installed = here[4] / "share" / "tovsim" if len(here) > 4 else None
    return str(installed) if installed and (installed / "scenarios").is_dir() else _tovsim._data_folder()
