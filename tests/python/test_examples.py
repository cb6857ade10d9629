"""Every example of examples/ runs, small, and says what it should."""
import json
import os
import re
import subprocess
import sys

import pytest

from conftest import SOURCE


def run_example(name, *args):
    env = dict(os.environ, MPLBACKEND="Agg")
    p = subprocess.run([sys.executable, str(SOURCE / "examples" / name), *args], capture_output=True, text=True,
                       env=env)
    assert p.returncode == 0, p.stderr
    return p.stdout


def test_optimize_grasp(tmp):
    out = run_example("optimize_grasp.py", "--steps", "15", "--out", str(tmp))
    start, end = map(float, re.search(r"descent: H ([\d.]+) -> ([\d.]+)", out).groups())
    assert end < 0.9 * start, out
    assert (tmp / "optimize_grasp.png").stat().st_size > 10000


def test_sweep_cue_gain(tmp):
    out = run_example("sweep_cue_gain.py", "--trials", "4", "--values", "0.1", "0.4", "--out", str(tmp))
    found = re.findall(r"= ([\d.]+): H reduction (-?[\d.]+) %", out)
    assert [v for v, _ in found] == ["0.1", "0.4"], out
    for v, reduction in found:  # the example's reduction from the table is the batch summary's
        summary = json.loads((tmp / ("haptic.cue_gains.translation=" + v) / "summary.json").read_text())
        assert float(reduction) == pytest.approx(summary["H_reduction_pct"], abs=0.051)
    assert (tmp / "sweep_cue_gain.png").stat().st_size > 10000


def test_delayed_follower(tmp):
    out = run_example("delayed_follower.py", "--delays", "0", "0.1", "--out", str(tmp))
    lines = re.findall(r"H along the approach ([\d.]+) -> ([\d.]+)", out)
    assert len(lines) == 2, out
    for start, end in lines:
        assert float(end) < float(start), out  # following the cue, even late, lowers H
    assert (tmp / "delayed_follower.png").stat().st_size > 10000


def test_the_readmes_python_block_runs_as_shown(tmp):
    """The README's ```python block, in a folder that holds the source's scenarios and models."""
    text = (SOURCE / "README.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert len(blocks) == 1
    for name in ["scenarios", "models"]:
        os.symlink(SOURCE / name, tmp / name)
    p = subprocess.run([sys.executable, "-c", blocks[0] + "\nprint(len(frame), r['H'] > 0, many['H'].shape)"],
                       capture_output=True, text=True, cwd=tmp)
    assert p.returncode == 0, p.stderr
    assert p.stdout.split() == ["21", "True", "(1000,)"], p.stdout
