"""What the Python tests share: the module built by CMake (its folder on PYTHONPATH, set by ctest),
the tovsim program beside it, and the source tree's scenarios."""
import json
import os
import subprocess
from pathlib import Path

import pytest

SOURCE = Path(os.environ.get("TOV_SOURCE_DIR", Path(__file__).resolve().parents[2]))
TOVSIM = os.environ.get("TOVSIM_EXE", str(SOURCE / "build" / "release" / "tovsim"))


def scenario(name):
    return str(SOURCE / "scenarios" / name)


def cli(*args, check=True):
    """tovsim ARGS: (exit code, stdout, stderr)."""
    p = subprocess.run([TOVSIM, *args], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError("tovsim %s: exit %d: %s" % (" ".join(args), p.returncode, p.stderr))
    return p.returncode, p.stdout, p.stderr


def cli_json(*args):
    return json.loads(cli(*args)[1])


def grasp_text(g):
    """A grasp as --grasp takes it, every float to its last bit."""
    return " ".join(repr(float(x)) for x in g)


@pytest.fixture
def tmp(tmp_path):
    return tmp_path
