#!/usr/bin/env python3
"""A virtual operator written in Python: a hand that follows the cue with a delay of its own.

At each haptic tick the hand pushes the handle with the cue it felt `delay` seconds ago, scaled by
`gain` (a person who yields to the cue late), against a viscous resistance of its own; once the
handle has moved slower than 2 cm/s for half a second it closes the gripper. Run in experiment 1's
scene (a poor start near the object, the cue guiding), for a few delays: H along each trial and at
the close. A long delay shows as a bump: the hand pushes on where the cue has already eased.

    PYTHONPATH=build/release/python python3 examples/delayed_follower.py [--delays 0 0.2 0.4] [--out out/examples]
"""
import argparse
import collections
import os
import shutil
from pathlib import Path

import numpy as np

import tovsim


class DelayedFollower:
    """The operator: a callable of the trial's state returning the hand's wrench and buttons."""

    def __init__(self, delay, gain=1.0, damping=(4.0, 0.02), still_speed=0.02, still_time=0.5):
        self.delay, self.gain, self.damping = delay, gain, damping
        self.still_speed, self.still_time = still_speed, still_time
        self.felt = collections.deque()  # (t, cue wrench) of the last `delay` seconds
        self.still_since = None

    def __call__(self, state):
        t = state["t"]
        self.felt.append((t, state["cue_wrench"]))
        while self.felt[0][0] < t - self.delay - 1e-12:
            self.felt.popleft()
        late_cue = self.felt[0][1]
        v = state["master_twist"]
        wrench = self.gain * late_cue - np.r_[self.damping[0] * v[:3], self.damping[1] * v[3:]]
        # Settled: the handle slower than still_speed (m/s) for still_time, after a first second.
        if np.linalg.norm(v[:3]) > self.still_speed or t < 1.0:
            self.still_since = None
        elif self.still_since is None:
            self.still_since = t
        settled = self.still_since is not None and t - self.still_since >= self.still_time
        return (wrench, "close") if settled else wrench


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--delays", type=float, nargs="+", default=[0.0, 0.2, 0.4])
    p.add_argument("--out", default="out/examples")
    a = p.parse_args()
    scenario = Path(tovsim.data_folder()) / "scenarios" / "exp1_follow_cues.yaml"
    sc = tovsim.load(scenario)
    curves = []
    for d in a.delays:
        trial = sc.trial(DelayedFollower(d))
        trial.run()
        folder = Path(a.out) / ("delayed_follower_%gms" % (1e3 * d))
        shutil.rmtree(folder, ignore_errors=True)  # a saved trial is never overwritten: a new folder
        trial.save(folder)
        trace = tovsim.read(folder, traces=True)[1]
        r = trial.result()
        curves.append((d, trace["t_s"], trace["H"]))
        print("delay %.3f s: closed %s at %.2f s, H at the close %.3f (H along the approach %.3f -> %.3f)" %
              (d, r["operator_closed"], r["approach_time"], r["H"], trace["H"][0], trace["H"][-1]))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5, 3.2))
    for d, t, H in curves:
        ax.plot(t, H, label="delay %g ms" % (1e3 * d))
    ax.set_xlabel("t (s)")
    ax.set_ylabel("H of the current grasp (cue's TOV)")
    ax.set_title("A follower of the cue, late")
    ax.legend()
    fig.tight_layout()
    os.makedirs(a.out, exist_ok=True)
    fig.savefig(Path(a.out) / "delayed_follower.png", dpi=120)
    print("wrote", Path(a.out) / "delayed_follower.png")


if __name__ == "__main__":
    main()
