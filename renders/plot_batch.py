#!/usr/bin/env python3
"""Figures and statistics of any table `tovsim collect` writes.

    python3 renders/plot_batch.py TRIALS_CSV OUT_PREFIX

Groups the trials by path, by the value of each overridden key (the columns between `overrides`
and `trial`) and by condition, and writes:

- OUT_PREFIX.json: per group the mean H over the admissible, TOV-feasible trials and the mean
  joint speed over the executed ones, each with its 95 % t-interval and n. Per path and swept
  value, the paired tests of each guided condition against `unguided`, on the same people (same
  folder and trial index): the Wilcoxon signed-rank test on H and on the joint speed;
- OUT_PREFIX.png / .pdf: H and joint speed against the swept value (the first swept key; with
  none, one point per path), one line per condition, with the CIs; and the chosen grasps seen
  from above, per path, in the style of the paper's Fig. 6.

Exits 2, with one line, on unreadable input.
"""
import csv
import json
import math
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from scipy import stats as sstats  # noqa: E402

COLOURS = {"unguided": "#4c72b0", "guided": "#dd8452", "guided_raw": "#dd8452", "guided_admissible": "#55a868",
           "guided_effort": "#c44e52"}


def number(row, key):
    v = row.get(key, "")
    try:
        x = float(v)
    except ValueError:
        return None
    return x if math.isfinite(x) else None


def interval(values):
    """Mean, 95 % t half-width and n (None for no values; half-width 0 for one)."""
    n = len(values)
    if n == 0:
        return {"mean": None, "ci95": None, "n": 0}
    mean = sum(values) / n
    if n == 1:
        return {"mean": mean, "ci95": 0.0, "n": 1}
    sd = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1))
    return {"mean": mean, "ci95": float(sstats.t.ppf(0.975, n - 1) * sd / math.sqrt(n)), "n": n}


def paired(a, b):
    """Wilcoxon signed-rank of b against a on the keys both have."""
    keys = sorted(set(a) & set(b))
    if len(keys) < 2 or all(a[k] == b[k] for k in keys):
        return {"n": len(keys), "p": None}
    return {"n": len(keys), "p": float(sstats.wilcoxon([a[k] for k in keys], [b[k] for k in keys]).pvalue)}


def read(path):
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        rows = list(reader)
        header = reader.fieldnames or []
    if "overrides" not in header or "trial" not in header:
        raise ValueError(f"{path}: not a table of tovsim collect (no 'overrides' or 'trial' column)")
    swept = header[header.index("overrides") + 1:header.index("trial")]
    return rows, swept


def summarise(rows, swept):
    groups = defaultdict(lambda: {"H": {}, "speed": {}, "grasps": []})
    for r in rows:
        key = (r["path"], tuple(r[k] for k in swept), r["condition"])
        g = groups[key]
        person = (r["folder"], r["trial"])
        if r.get("feasible") == "1" and r.get("admissible") == "1" and number(r, "H") is not None:
            g["H"][person] = number(r, "H")
            g["grasps"].append((number(r, "grasp_x_m"), number(r, "grasp_y_m")))
        if r.get("executed") == "1" and number(r, "mean_joint_speed_rad_s") is not None:
            g["speed"][person] = number(r, "mean_joint_speed_rad_s")
    out = []
    for (path, values, condition), g in sorted(groups.items()):
        entry = {"path": path, "condition": condition, "swept": dict(zip(swept, values)),
                 "H": interval(list(g["H"].values())), "mean_joint_speed": interval(list(g["speed"].values()))}
        base = groups.get((path, values, "unguided"))
        if condition != "unguided" and base is not None:
            entry["paired_vs_unguided"] = {"H": paired(base["H"], g["H"]),
                                           "mean_joint_speed": paired(base["speed"], g["speed"])}
        out.append(entry)
    return out, groups


def draw(summary, groups, swept, prefix):
    paths = sorted({s["path"] for s in summary})
    conditions = sorted({s["condition"] for s in summary}, key=lambda c: (c != "unguided", c))
    fig, axes = plt.subplots(len(paths), 3, figsize=(13, 3.4 * len(paths)), squeeze=False)
    x_key = swept[0] if swept else None
    for i, path in enumerate(paths):
        for j, (quantity, label) in enumerate([("H", "H"), ("mean_joint_speed", "mean joint speed (rad/s)")]):
            ax = axes[i][j]
            # One line per condition and value of the other swept keys, against the first.
            series = defaultdict(list)
            for s in summary:
                if s["path"] == path and s[quantity]["n"] > 0:
                    rest = ", ".join(f"{k}={s['swept'][k]}" for k in swept[1:])
                    series[(s["condition"], rest)].append(s)
            for (c, rest), pts in sorted(series.items(), key=lambda kv: (kv[0][0] != "unguided", kv[0])):
                xs = [float(s["swept"][x_key]) if x_key else 0.0 for s in pts]
                order = sorted(range(len(xs)), key=lambda k: xs[k])
                ax.errorbar([xs[k] for k in order], [pts[k][quantity]["mean"] for k in order],
                            yerr=[pts[k][quantity]["ci95"] for k in order], marker="o", capsize=3,
                            label=c + (f" ({rest})" if rest else ""), color=COLOURS.get(c) if not rest else None,
                            linestyle="-" if c == "unguided" else "--")
            ax.set_title(f"{path}: {label}")
            ax.set_xlabel(x_key or "")
            ax.set_ylabel(label)
            ax.legend(fontsize=7)
        ax = axes[i][2]
        for c in conditions:
            xy = [p for (pa, _, cc), g in groups.items() if pa == path and cc == c for p in g["grasps"]]
            xy = [p for p in xy if p[0] is not None and p[1] is not None]
            if xy:
                ax.scatter([p[0] for p in xy], [p[1] for p in xy], s=10, alpha=0.6, label=c, color=COLOURS.get(c))
        ax.set_title(f"{path}: chosen grasps from above")
        ax.set_xlabel("x along the box, object frame (m)")
        ax.set_ylabel("y (m)")
        ax.set_aspect("equal", adjustable="datalim")
        ax.legend(fontsize=7)
    fig.tight_layout()
    for ext in ("png", "pdf"):
        fig.savefig(f"{prefix}.{ext}", dpi=120)


def main(argv):
    if len(argv) != 3:
        print("usage: plot_batch.py TRIALS_CSV OUT_PREFIX", file=sys.stderr)
        return 2
    try:
        rows, swept = read(argv[1])
    except (OSError, ValueError, csv.Error) as e:
        print(f"plot_batch: {e}", file=sys.stderr)
        return 2
    if not rows:
        print(f"plot_batch: {argv[1]}: no trials", file=sys.stderr)
        return 2
    summary, groups = summarise(rows, swept)
    os.makedirs(os.path.dirname(os.path.abspath(argv[2])), exist_ok=True)
    with open(argv[2] + ".json", "w") as f:
        json.dump({"swept": swept, "groups": summary}, f, indent=1)
    draw(summary, groups, swept, argv[2])
    print(f"plot_batch: {len(rows)} trials in {len(summary)} groups -> {argv[2]}.json, .png, .pdf")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
