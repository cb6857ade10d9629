#!/usr/bin/env python3
"""The torque effort predicted by inverse dynamics against the effort measured in MuJoCo
executions: a scatter of the pairs tests/test_effort_measured.cpp writes, one colour per path.

    python3 renders/plot_effort.py effort_predicted_measured.csv OUT.png

Exits 2 on unreadable input.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        with open(argv[1], newline="") as f:
            rows = list(csv.DictReader(f))
        pairs = {}
        for r in rows:
            pairs.setdefault(r["path"], []).append(
                (float(r["effort_predicted_s"]), float(r["effort_measured_s"])))
    except (OSError, KeyError, ValueError) as e:
        print(f"plot_effort.py: {argv[1]}: {e}", file=sys.stderr)
        return 2
    fig, ax = plt.subplots(figsize=(6, 5), dpi=120)
    lo, hi = float("inf"), 0.0
    for path, pts in sorted(pairs.items()):
        x = [p for p, _ in pts]
        y = [m for _, m in pts]
        lo, hi = min(lo, *x, *y), max(hi, *x, *y)
        ax.scatter(x, y, label=f"{path} ({len(pts)} grasps)", s=28)
    ax.plot([lo, hi], [lo, hi], "k--", lw=0.8, label="measured = predicted")
    ax.set_xlabel("E predicted (mj_inverse, s; W = 1/(N m)^2)")
    ax.set_ylabel("E measured (qfrc_actuator over the path phase, s)")
    ax.set_title("Torque effort: predicted vs measured (exp2 scene)")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(argv[2])
    print(f"wrote {argv[2]}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
