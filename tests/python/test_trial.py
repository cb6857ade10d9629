"""Trials with an operator written in Python, on the steppable haptic trial."""
import json

import numpy as np
import pytest

import tovsim
from conftest import cli, scenario

# Experiment 1 (a passive follower from a poor grasp), shortened to 3 s of following.
EXP1 = {"haptic.max_approach_time": 3.0, "haptic.passive.damping_translation": 4.0,
        "haptic.passive.damping_rotation": 0.02}


def passive(state):
    """The C++ PassiveFollower (operators/operator.hpp) in Python: viscous resistance only."""
    v = state["master_twist"]
    return np.r_[-4.0 * v[:3], -0.02 * v[3:]]


def test_a_python_passive_follower_is_the_cpp_one_bit_for_bit(tmp):
    sc = tovsim.load(scenario("exp1_follow_cues.yaml"), overrides=EXP1)
    cpp = sc.trial(None)
    cpp.run()
    py = sc.trial(passive)
    py.run()
    a, b = cpp.result(), py.result()
    assert a["approach_time"] == pytest.approx(3.0) and not a["operator_closed"]
    assert a == b  # every field of the record, to the last bit
    cpp.save(tmp / "cpp")
    py.save(tmp / "py")
    for f in ["trace_0_guided.csv", "trials.csv", "summary.json"]:
        assert (tmp / "cpp" / f).read_bytes() == (tmp / "py" / f).read_bytes(), f
    # The trace moved: the cue carried the handle (what experiment 1 shows).
    t = tovsim.read(tmp / "py", traces=True)[1]
    assert len(t["t_s"]) > 100 and np.ptp(t["H"]) > 0


def test_a_trial_is_recorded_like_a_batchs(tmp):
    """The scenario's own operator through Trial gives the record `tovsim run` writes."""
    sets = ["--set", "haptic.max_approach_time=3.0"]
    cli("run", scenario("exp1_follow_cues.yaml"), *sets, "--trials", "1", "--out", str(tmp / "run"))
    sc = tovsim.load(scenario("exp1_follow_cues.yaml"), overrides={"haptic.max_approach_time": 3.0})
    t = sc.trial()
    t.run()
    assert t.result() == json.loads((tmp / "run" / "jobs" / "0_guided.json").read_text())
    t.save(tmp / "trial")
    assert (tmp / "trial" / "trace_0_guided.csv").read_bytes() == (tmp / "run" / "trace_0_guided.csv").read_bytes()
    assert (tmp / "trial" / "trials.csv").read_bytes() == (tmp / "run" / "trials.csv").read_bytes()
    both = tovsim.read(tmp)
    assert [f.rsplit("/", 1)[-1] for f in both["folder"]] == ["run", "trial"] and list(both["scenario"]) == ["exp1_follow_cues"] * 2
    with pytest.raises(tovsim.ConfigError):
        t.save(tmp / "trial")  # the folder holds that trial already


def test_stepping_pressing_and_the_state_a_python_operator_sees():
    sc = tovsim.load(scenario("exp2_T1.yaml"))
    seen = []

    def reach(state):
        """Pushes the handle along -z for 0.3 s, then closes; records what it was given."""
        seen.append(state)
        w = np.zeros(6)
        w[2] = -2.0
        return (w, "close") if state["t"] >= 0.3 else w

    t = sc.trial(reach, condition="unguided")
    assert t.phase == "approach" and t.time == 0.0
    t.step(100)
    assert t.phase == "approach" and t.time == pytest.approx(0.1)
    t.run()
    assert t.done and t.phase == "done"
    r = t.result()
    assert r["operator_closed"] and r["approach_time"] == pytest.approx(0.3, abs=2e-3)
    s = seen[-1]
    assert set(s) == {"t", "dt", "phase", "master_pose", "master_twist", "cue_wrench", "grasp", "R_mo"}
    assert s["dt"] == 1e-3 and s["phase"] == "approach"
    assert s["master_pose"].shape == (7,) and s["master_twist"].shape == (6,) and s["R_mo"].shape == (3, 3)
    assert not s["cue_wrench"].any()  # unguided: no cue
    assert s["master_pose"][2] < seen[0]["master_pose"][2] - 0.01  # the push moved the handle down
    assert s["master_twist"][2] < 0
    assert np.isclose(np.linalg.norm(s["grasp"][3:]), 1.0)


def test_reset_and_quit():
    sc = tovsim.load(scenario("exp2_T1.yaml"))
    t = sc.trial(lambda s: np.zeros(6), condition="guided")
    t.step(50)
    assert t.press("reset") and t.phase == "waiting" and t.time == 0.0
    t.begin()
    t.step(20)
    assert t.phase == "approach" and t.time == pytest.approx(0.02)
    assert t.press("quit") and t.done
    r = t.result()
    # Abandoned: no grasp was chosen, none scored.
    assert r["status"] == "failed" and not r["operator_closed"] and not r["admissible"], r
    assert r["approach_time"] == 0.0 and ",not_checked," in r["csv_row"], r
    assert not t.press("close")


def test_a_reset_from_the_operator_begins_the_trial_again():
    sc = tovsim.load(scenario("exp2_T1.yaml"))
    calls = []

    def resets_once(state):
        calls.append(state["t"])
        if len(calls) == 50:
            return np.zeros(6), "reset"
        return (np.zeros(6), "close") if state["t"] >= 0.1 and len(calls) > 50 else np.zeros(6)

    t = sc.trial(resets_once, condition="unguided")
    t.run()  # returns: the reset trial begins again, and closes 0.1 s into its second approach
    assert t.done and t.result()["operator_closed"]
    assert calls[49] == pytest.approx(0.049) and calls[50] == 0.0
    assert t.result()["approach_time"] == pytest.approx(0.1, abs=2e-3)


def test_an_operators_error_is_raised_once_and_its_record_reads_back(tmp):
    sc = tovsim.load(scenario("exp1_follow_cues.yaml"), overrides={"haptic.max_approach_time": 0.5})

    def boom(state):
        if state["t"] >= 0.01:
            raise KeyError("lost the handle")
        return np.zeros(6)

    t = sc.trial(boom)
    with pytest.raises(KeyError):
        t.run()
    t.run()  # done: nothing to raise again, and the interpreter lives
    t.step(5)
    assert t.done
    r = t.result()
    assert r["status"] == "error" and r["reason"].startswith("error: ") and "lost the handle" in r["reason"]
    assert "\n" not in r["reason"]  # the traceback pybind11 appends, on one line
    t.save(tmp / "err")
    table = tovsim.read(tmp / "err")
    assert table["status"] == ["error"] and "lost the handle" in table["reason"][0]


def test_the_operator_cannot_step_its_own_trial():
    sc = tovsim.load(scenario("exp2_T1.yaml"))
    box = {}

    def meddles(state):
        box["trial"].press("reset")
        return np.zeros(6)

    box["trial"] = sc.trial(meddles, condition="unguided")
    with pytest.raises(RuntimeError) as e:
        box["trial"].step()
    assert "its operator cannot step, press or begin it" in str(e.value)
