"""optimize is `tovsim optimize --json`."""
import pytest

import tovsim
from conftest import cli, grasp_text, scenario
import json


@pytest.mark.parametrize("name, local", [("exp2_T2.yaml", True), ("exp2_T3.yaml", False)])
def test_optimize_is_the_command_lines(name, local):
    sc = tovsim.load(scenario(name))
    start = sc.grasp.copy()
    start[0] += 0.01
    got = sc.optimize(start, local=local)
    args = ["optimize", scenario(name), "--grasp", grasp_text(start), "--json"] + (["--local"] if local else [])
    code, out, err = cli(*args, check=False)
    assert code in (0, 1), err
    assert got == json.loads(out)
    assert got["optimum"] is not None and got["optimum"]["admissible"]
    assert got["optimum"]["H"] < got["start"]["H"]
    # evaluate agrees on the optimum's H (the optimizer seeds the IK along its own descent).
    r = sc.evaluate(got["optimum"]["grasp"])
    assert r["H"] == pytest.approx(got["optimum"]["H"], rel=1e-9)
