#!/usr/bin/env python3
"""Optimise the grasp of the paper's path T2 and plot H along the way.

A projected descent on H with its exact gradient (Scenario.evaluate), in the grasp's own coordinates
x = (dt, dtheta): t_og += dt, R_og <- exp([dtheta]x) R_og (object frame), each step projected onto
the admissible grasps (Scenario.project: fingers across the box, clear of the table) and accepted if
H falls (a backtracking line search); beside it, tovsim's own admissible optimum from the start and
its spread of starts (Scenario.optimize, as `tovsim optimize`).

    PYTHONPATH=build/release/python python3 examples/optimize_grasp.py [--steps 40] [--out out/examples]
"""
import argparse
import os
from pathlib import Path

import numpy as np

import tovsim


def descend(sc, grasp, steps):
    """H at each step of a projected gradient descent from `grasp`; the last grasp."""
    r = sc.evaluate(grasp)
    history = [r["H"]]
    step = 1e-3  # m per unit of gradient, to start
    for _ in range(steps):
        g = r["grad"]
        while step > 1e-9:
            trial = sc.project(tovsim.perturb_grasp(grasp, -step * g))
            t = sc.evaluate(trial)
            if t["feasible"] and t["H"] < r["H"]:
                grasp, r = trial, t
                step *= 1.5
                break
            step *= 0.5
        history.append(r["H"])
    return np.array(history), grasp


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--steps", type=int, default=40)
    p.add_argument("--out", default="out/examples")
    a = p.parse_args()
    scenario = Path(tovsim.data_folder()) / "scenarios" / "exp2_T2.yaml"
    sc = tovsim.load(scenario)
    history, grasp = descend(sc, sc.grasp, a.steps)
    best = sc.optimize()
    print("descent: H %.4f -> %.4f in %d steps; grasp %s, %s" %
          (history[0], history[-1], a.steps, np.round(grasp, 4), sc.check(grasp)["fault"]))
    print("tovsim optimize: H %.4f -> %.4f (admissible)" % (best["start"]["H"], best["optimum"]["H"]))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5, 3.2))
    ax.plot(history, "o-", ms=3, label="projected descent (evaluate, project)")
    ax.axhline(best["optimum"]["H"], color="k", ls="--", lw=1, label="optimize (9 starts)")
    ax.set_xlabel("step")
    ax.set_ylabel("H (TOV over path T2)")
    ax.set_title("Optimising the grasp of T2")
    ax.legend()
    fig.tight_layout()
    os.makedirs(a.out, exist_ok=True)
    fig.savefig(Path(a.out) / "optimize_grasp.png", dpi=120)
    print("wrote", Path(a.out) / "optimize_grasp.png")


if __name__ == "__main__":
    main()
