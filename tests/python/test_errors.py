"""Bad input raises one clear exception, with the command line's message; nothing crashes the
interpreter."""
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import tovsim
from conftest import cli, scenario


def cli_error(*args):
    code, _, err = cli(*args, check=False)
    assert code == 2, err
    assert err.startswith("tovsim: error: ") and err.count("\n") == 1, err
    return err[len("tovsim: error: "):].rstrip("\n")


def test_a_bad_scenario_raises_the_command_lines_message(tmp):
    bad = tmp / "bad.yaml"
    bad.write_text((open(scenario("exp2_T1.yaml")).read()).replace("grasp:", "grasp_typo:", 1))
    with pytest.raises(tovsim.ConfigError) as e:
        tovsim.load(bad)
    assert str(e.value) == cli_error("eval", str(bad))
    assert str(bad) in str(e.value)


def test_a_bad_override_raises_the_command_lines_message():
    with pytest.raises(tovsim.ConfigError) as e:
        tovsim.load(scenario("exp2_T1.yaml"), overrides={"tov.samples": -3})
    assert str(e.value) == cli_error("eval", scenario("exp2_T1.yaml"), "--set", "tov.samples=-3")
    with pytest.raises(tovsim.ConfigError) as e:
        tovsim.load(scenario("exp2_T1.yaml"), overrides={"tov.no_such_key": 1})
    assert str(e.value) == cli_error("eval", scenario("exp2_T1.yaml"), "--set", "tov.no_such_key=1")


def test_a_missing_file_and_a_bad_model_raise(tmp):
    with pytest.raises(tovsim.ConfigError) as e:
        tovsim.load(tmp / "none.yaml")
    assert str(e.value) == cli_error("eval", str(tmp / "none.yaml"))
    (tmp / "broken.xml").write_text("<mujoco><worldbody><body></mujoco>")
    with pytest.raises(tovsim.ModelError) as e:
        tovsim.load(scenario("exp2_T1.yaml"), overrides={"robot.model": str(tmp / "broken.xml")})
    assert str(e.value) == cli_error("eval", scenario("exp2_T1.yaml"), "--set", "robot.model=" + str(tmp / "broken.xml"))


@pytest.mark.parametrize("grasp, words", [
    ([0, 0, 0, 1, 0, 0], "shape (6,)"),
    (np.zeros((2, 7)), "shape (2, 7)"),
    ([0, 0, 0, 2, 0, 0, 0], "unit norm"),
    ([0, 0, float("nan"), 1, 0, 0, 0], "not finite"),
    ("seven", "7 numbers"),
])
def test_a_bad_grasp_raises_naming_its_fault(grasp, words):
    sc = tovsim.load(scenario("exp2_T1.yaml"))
    with pytest.raises(ValueError) as e:
        sc.evaluate(grasp)
    assert words in str(e.value)


@pytest.mark.parametrize("grasps, words", [
    (np.zeros((4, 6)), "got shape (4, 6)"),
    (np.zeros(7), "got shape (7,)"),
    (np.zeros((2, 7, 1)), "got shape (2, 7, 1)"),
    (np.tile([0, 0, 0, 0, 0, 3, 0], (3, 1)), "grasps[0]: quaternion must have unit norm"),
])
def test_a_bad_array_raises_naming_its_shape_or_row(grasps, words):
    sc = tovsim.load(scenario("exp2_T1.yaml"))
    with pytest.raises(ValueError) as e:
        sc.evaluate_many(grasps)
    assert words in str(e.value)
    with pytest.raises(ValueError):
        sc.evaluate_many(np.tile(sc.grasp, (2, 1)), threads=-1)
    with pytest.raises(ValueError):
        sc.evaluate_many(np.tile(sc.grasp, (2, 1)), seeding="hot")


def test_an_operators_faults_raise_from_the_trial():
    sc = tovsim.load(scenario("exp1_follow_cues.yaml"), overrides={"haptic.max_approach_time": 0.2})
    with pytest.raises(ValueError) as e:
        sc.trial(lambda s: np.zeros(3)).run()
    assert "shape (6,)" in str(e.value) and "got shape (3,)" in str(e.value)

    class Boom(Exception):
        pass

    def boom(state):
        raise Boom("the operator's own error")

    with pytest.raises(Boom):
        sc.trial(boom).run()
    with pytest.raises(ValueError) as e:
        sc.trial(lambda s: (np.zeros(6), "jump")).run()
    assert "'jump' is not one of close, execute, reset, quit" in str(e.value)
    with pytest.raises(ValueError):
        sc.trial(None, condition="sideways")
    with pytest.raises(TypeError):
        sc.trial(42)
    with pytest.raises(tovsim.ConfigError):
        tovsim.load(scenario("exp2_T1.yaml"), overrides={"haptic.operator": "nobody"})


def test_nothing_crashes_the_interpreter():
    """The faults above and a few more in a fresh interpreter: it exits 0, having caught them all."""
    code = textwrap.dedent("""
        import numpy as np, tovsim
        sc = tovsim.load(%r)
        for bad in [None, [], [[]], np.zeros((0, 7)), np.full((3, 7), np.nan), "x", object()]:
            try:
                sc.evaluate_many(bad)
            except (ValueError, TypeError):
                pass
        print(sc.evaluate_many(np.zeros((0, 7)).reshape(0, 7))["H"].shape)
        for bad in [None, 3, {}, np.eye(7)]:
            try:
                sc.evaluate(bad) if bad is not None else sc.evaluate()
            except (ValueError, TypeError):
                pass
        print("alive")
    """) % scenario("exp2_T1.yaml")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert p.stdout.split() == ["(0,)", "alive"]
