#!/usr/bin/env python3
"""Sweep a scenario key and plot the study's H reduction against it.

For each value of haptic.cue_gains.translation (the cue's force gain, N per unit of H per m), the
paper's experiment 2 on T1 as a batch of virtual people (tovsim.run, each value under its own
override), read back with tovsim.read_frame; the reduction is the guided people's mean H against
the unguided's, over the grasps they could carry out (admissible and feasible).

    PYTHONPATH=build/release/python python3 examples/sweep_cue_gain.py [--trials 20] [--out out/examples/sweep]
"""
import argparse
import os
from pathlib import Path

import tovsim

KEY = "haptic.cue_gains.translation"


def reduction(frame):
    """100 (1 - mean H guided / mean H unguided) over admissible, feasible grasps."""
    ok = frame[frame["admissible"].astype(bool) & frame["feasible"].astype(bool)]
    mean = ok.groupby("condition")["H"].mean()
    return 100.0 * (1.0 - mean["guided"] / mean["unguided"])


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--trials", type=int, default=20)
    p.add_argument("--values", type=float, nargs="+", default=[0.05, 0.1, 0.2, 0.4])
    p.add_argument("--out", default="out/examples/sweep")
    a = p.parse_args()
    scenario = Path(tovsim.data_folder()) / "scenarios" / "exp2_T1.yaml"
    rows = []
    for v in a.values:
        folder = Path(a.out) / ("%s=%g" % (KEY, v))
        tovsim.run(scenario, folder, trials=a.trials, overrides={KEY: v}, traces=False)
        rows.append((v, reduction(tovsim.read_frame(folder))))
        print("%s = %g: H reduction %.1f %%" % (KEY, v, rows[-1][1]))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5, 3.2))
    ax.plot([r[0] for r in rows], [r[1] for r in rows], "o-")
    ax.set_xscale("log")
    ax.set_xticks(a.values, ["%g" % v for v in a.values])
    ax.minorticks_off()
    ax.set_ylim(0, 1.2 * max(max(r[1] for r in rows), 1.0))
    ax.set_xlabel("cue force gain %s" % KEY.split(".")[-1])
    ax.set_ylabel("H reduction, guided vs unguided (%)")
    ax.set_title("Experiment 2, T1: %d people per value" % a.trials)
    fig.tight_layout()
    os.makedirs(a.out, exist_ok=True)
    fig.savefig(Path(a.out) / "sweep_cue_gain.png", dpi=120)
    print("wrote", Path(a.out) / "sweep_cue_gain.png")


if __name__ == "__main__":
    main()
