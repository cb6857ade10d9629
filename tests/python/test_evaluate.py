"""evaluate and evaluate_many against `tovsim eval --json`, bit for bit, and against each other
across seedings and thread counts."""
import numpy as np
import pytest

import tovsim
from conftest import cli_json, grasp_text, scenario

EXP2 = ["exp2_T1.yaml", "exp2_T2.yaml", "exp2_T3.yaml"]


def turned(base, axis, angle, shift):
    """`base` moved by `shift` (m) and turned by `angle` (rad) about `axis` (object frame)."""
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    return tovsim.perturb_grasp(base, np.r_[shift, angle * axis])


def random_grasps(base, n, seed):
    """n grasps about `base`: up to 3 cm and 0.3 rad away."""
    rng = np.random.default_rng(seed)
    return np.array([turned(base, rng.normal(size=3), rng.uniform(0.0, 0.3), rng.uniform(-0.03, 0.03, 3))
                     for _ in range(n)])


@pytest.mark.parametrize("name", EXP2)
def test_evaluate_is_eval_json_bit_for_bit(name):
    sc = tovsim.load(scenario(name))
    grasps = random_grasps(sc.grasp, 20, seed=len(name) + ord(name[-6]))
    feasible = 0
    for g in grasps:
        r = sc.evaluate(g)
        j = cli_json("eval", scenario(name), "--grasp", grasp_text(g), "--json")
        assert r["feasible"] == j["feasible"] and r["reason"] == j["reason"]
        assert r["reason_detail"] == j["reason_detail"]
        if not j["feasible"]:
            assert r["H"] is None and r["grad"] is None
            continue
        feasible += 1
        assert r["H"] == j["H"]  # bit for bit: JSON doubles round-trip
        assert r["grad"].tolist() == j["grad"]
        assert r["min_singular_value"] == j["min_singular_value"]
        assert r["joint_velocity_integral"] == j["joint_velocity_integral"]
        for c in sc.costs:
            assert r[c] == j[c] and (r[c + "_grad"] is None) == (j[c + "_grad"] is None)
            if r[c + "_grad"] is not None:
                assert r[c + "_grad"].tolist() == j[c + "_grad"]
        assert r["q"].tolist() == [s["q"] for s in j["samples"]]
    assert feasible >= 5, "too few feasible grasps to compare"


def test_evaluate_many_is_evaluate_and_threads_do_not_change_it():
    sc = tovsim.load(scenario("exp2_T1.yaml"))
    grasps = random_grasps(sc.grasp, 150, seed=3)
    one = sc.evaluate_many(grasps, threads=1)
    two = sc.evaluate_many(grasps, threads=2)
    for k in one:
        np.testing.assert_array_equal(one[k], two[k], err_msg=k)
    for i in [0, 1, 63, 64, 149]:
        r = sc.evaluate(grasps[i])
        assert one["feasible"][i] == r["feasible"] and one["reason"][i] == r["reason"]
        if r["feasible"]:
            assert one["H"][i] == r["H"] and one["grad"][i].tolist() == r["grad"].tolist()
            assert one["min_singular_value"][i] == r["min_singular_value"]
            assert one["effort"][i] == r["effort"]
        else:
            assert np.isnan(one["H"][i]) and np.isnan(one["grad"][i]).all()
    assert one["feasible"].sum() > 50


def test_warm_seeding_is_the_same_numbers_to_the_ik_tolerance_whatever_the_threads():
    sc = tovsim.load(scenario("exp2_T1.yaml"))
    # A sequence of nearby grasps, as the haptic loop sees them: 0.05 mm and 0.001 rad a step.
    grasps = np.array([turned(sc.grasp, [0, 0, 1], 1e-3 * k, [5e-5 * k, 0, 0]) for k in range(200)])
    cold = sc.evaluate_many(grasps, threads=1)
    warm1 = sc.evaluate_many(grasps, threads=1, seeding="warm")
    warm2 = sc.evaluate_many(grasps, threads=2, seeding="warm")
    for k in warm1:
        np.testing.assert_array_equal(warm1[k], warm2[k], err_msg=k)
    assert cold["feasible"].all() and warm1["feasible"].all()
    np.testing.assert_allclose(warm1["H"], cold["H"], rtol=1e-8)
    np.testing.assert_allclose(warm1["grad"], cold["grad"], rtol=1e-6, atol=1e-8 * np.abs(cold["grad"]).max())
    assert warm1["ik_iterations"].sum() < 0.8 * cold["ik_iterations"].sum()


def test_perturb_grasp_is_the_gradients_coordinates():
    """H along x against the gradient: a central difference in perturb_grasp's x is grad . x."""
    sc = tovsim.load(scenario("exp2_T1.yaml"), overrides={"costs": []})
    r = sc.evaluate()
    for k in range(6):
        x = np.zeros(6)
        x[k] = 1e-6
        fd = (sc.evaluate(tovsim.perturb_grasp(sc.grasp, x))["H"] -
              sc.evaluate(tovsim.perturb_grasp(sc.grasp, -x))["H"]) / 2e-6
        assert fd == pytest.approx(r["grad"][k], rel=1e-5, abs=1e-6 * np.abs(r["grad"]).max())
    g = tovsim.perturb_grasp(sc.grasp, [0.01, 0, 0, 0, 0, np.pi / 2])
    np.testing.assert_allclose(g[:3], sc.grasp[:3] + [0.01, 0, 0], atol=1e-15)
    with pytest.raises(ValueError) as e:
        tovsim.perturb_grasp(sc.grasp, [1, 2, 3])
    assert "got shape (3,)" in str(e.value)


def test_what_does_not_exist_is_none_and_nan():
    sc = tovsim.load(scenario("exp2_T1.yaml"), overrides={"tov.gradient": "none", "costs": []})
    r = sc.evaluate()
    assert r["feasible"] and r["H"] > 0 and r["grad"] is None
    m = sc.evaluate_many(np.tile(sc.grasp, (2, 1)))
    assert np.isnan(m["grad"]).all() and (m["H"] == r["H"]).all()
    empty = sc.evaluate_many(np.zeros((0, 7)))
    assert empty["H"].shape == (0,) and empty["grad"].shape == (0, 6) and empty["reason"].dtype.kind == "U"


def test_overrides_are_the_command_lines_set():
    sc = tovsim.load(scenario("exp2_T1.yaml"), overrides={"tov.samples": 51, "tov.max_joint_step": 0.4})
    r = sc.evaluate()
    j = cli_json("eval", scenario("exp2_T1.yaml"), "--set", "tov.samples=51", "--set", "tov.max_joint_step=0.4",
                 "--json")
    assert len(sc.s) == 51 and r["H"] == j["H"] and r["grad"].tolist() == j["grad"]
    assert sc.overrides == ["tov.samples=51", "tov.max_joint_step=0.4"]
