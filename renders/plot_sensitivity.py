#!/usr/bin/env python3
"""Which virtual person reproduces the paper? The study's reductions against the person's
parameters, from a table `tovsim collect` made of key sweeps of the exp2 paths.

    python3 renders/plot_sensitivity.py TRIALS_CSV OUT_PREFIX PAPER_SUMMARY_JSON

For every path and point of the sweep (the values of the overridden keys), the H reduction and
the mean-joint-speed reduction, guided against unguided: 100 (1 - guided mean / unguided mean),
over the admissible, TOV-feasible trials for H and the executed ones for the joint speed, as
`tovsim run` computes them. The paper's numbers come from a reproduce summary.json
(exp2.T*.paper). A point reproduces the paper's three observations when its H reductions are at
least 80 % on T2, between 30 and 60 % on T1 and at most 5 % on T3 (the scene identification's
bounds). Writes OUT_PREFIX.json (every point, its reductions and whether it reproduces them),
OUT_PREFIX.png / .pdf (the reductions against each swept key, the others at their lowest value,
the paper's numbers as dashed lines) and OUT_PREFIX.md (a paragraph for the report).
"""
import csv
import json
import math
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

BOUNDS = {"T1": (30.0, 60.0), "T2": (80.0, math.inf), "T3": (-math.inf, 5.0)}


def number(v):
    try:
        x = float(v)
    except ValueError:
        return None
    return x if math.isfinite(x) else None


def reductions(rows, swept):
    """{(path, point): {'H': pct, 'speed': pct, 'n': guided H count}}."""
    acc = defaultdict(lambda: defaultdict(list))
    for r in rows:
        key = (r["path"], tuple(r[k] for k in swept))
        c = r["condition"]
        if r.get("feasible") == "1" and r.get("admissible") == "1" and number(r["H"]) is not None:
            acc[key][(c, "H")].append(number(r["H"]))
        if r.get("executed") == "1" and number(r["mean_joint_speed_rad_s"]) is not None:
            acc[key][(c, "speed")].append(number(r["mean_joint_speed_rad_s"]))
    out = {}
    for key, a in acc.items():
        entry = {}
        for q in ("H", "speed"):
            off, on = a.get(("unguided", q), []), a.get(("guided", q), [])
            entry[q] = 100.0 * (1.0 - (sum(on) / len(on)) / (sum(off) / len(off))) if off and on else None
        entry["n"] = len(a.get(("guided", "H"), []))
        out[key] = entry
    return out


def main(argv):
    if len(argv) != 4:
        print("usage: plot_sensitivity.py TRIALS_CSV OUT_PREFIX PAPER_SUMMARY_JSON", file=sys.stderr)
        return 2
    try:
        with open(argv[1], newline="") as f:
            reader = csv.DictReader(f)
            rows = list(reader)
            header = reader.fieldnames or []
        paper = {t: json.load(open(argv[3]))["exp2"][t]["paper"] for t in ("T1", "T2", "T3")}
        swept = header[header.index("overrides") + 1:header.index("trial")]
    except (OSError, ValueError, KeyError, json.JSONDecodeError) as e:
        print(f"plot_sensitivity: {e}", file=sys.stderr)
        return 2
    red = reductions(rows, swept)
    points = sorted({p for (_, p) in red})
    table = []
    for p in points:
        per = {t: red.get((t, p)) for t in ("T1", "T2", "T3")}
        ok = all(per[t] and per[t]["H"] is not None and BOUNDS[t][0] <= per[t]["H"] <= BOUNDS[t][1] for t in per)
        table.append({"point": dict(zip(swept, p)), "paths": per, "reproduces_all_three": ok})
    with open(argv[2] + ".json", "w") as f:
        json.dump({"swept": swept, "bounds": {t: list(b) for t, b in BOUNDS.items()}, "points": table}, f, indent=1,
                  default=lambda x: None)

    # One column per swept key; rows: the H and the joint-speed reductions.
    values = {k: sorted({p[i] for p in points}, key=float) for i, k in enumerate(swept)}
    # The other keys at their lowest swept value: scripts/sensitivity.sh starts each at the
    # default person's, so each panel moves one key away from the default person.
    base = {k: v[0] for k, v in values.items()}
    fig, axes = plt.subplots(2, len(swept), figsize=(4.6 * len(swept), 7), squeeze=False)
    colours = {"T1": "#4c72b0", "T2": "#dd8452", "T3": "#55a868"}
    for j, k in enumerate(swept):
        for i, (q, label, pk) in enumerate([("H", "H reduction (%)", "H_reduction_pct"),
                                            ("speed", "mean joint speed reduction (%)", "jointvel_reduction_pct")]):
            ax = axes[i][j]
            for t in ("T1", "T2", "T3"):
                xs, ys = [], []
                for v in values[k]:
                    p = tuple(v if kk == k else base[kk] for kk in swept)
                    e = red.get((t, p))
                    if e and e[q] is not None:
                        xs.append(float(v))
                        ys.append(e[q])
                ax.plot(xs, ys, "o-", color=colours[t], label=t)
                ax.axhline(paper[t][pk], color=colours[t], linestyle="--", linewidth=1)
            ax.set_xticks([float(v) for v in values[k]])
            ax.set_xticklabels(values[k])
            ax.set_xlabel(k.replace("haptic.human.", "") + ("" if len(swept) == 1 else "\n(others at their lowest value)"))
            ax.set_ylabel(label)
            ax.legend(fontsize=8, title="dashed: the paper", title_fontsize=7)
    fig.suptitle("Which virtual person reproduces the paper? Reductions guided against unguided")
    fig.tight_layout()
    for ext in ("png", "pdf"):
        fig.savefig(f"{argv[2]}.{ext}", dpi=110)

    hits = [t for t in table if t["reproduces_all_three"]]
    best = {t: max((e["paths"][t]["H"] for e in table if e["paths"][t] and e["paths"][t]["H"] is not None),
                   default=None) for t in ("T1", "T2", "T3")}
    lines = [f"**Which virtual person reproduces the paper?** {len(points)} people, a key sweep over "
             + ", ".join(f"`{k}` ({', '.join(values[k])})" for k in swept)
             + f", {max(e['n'] for e in red.values())} trials per path and condition at each point. "
             + f"The largest H reductions anywhere in the sweep: T1 {best['T1']:.1f} %, T2 {best['T2']:.1f} %, "
             + f"T3 {best['T3']:.1f} % (the paper: 40, 87 and about 0 %). "]
    if hits:
        lines.append(f"{len(hits)} of the {len(points)} points reproduce all three observations (T2 >= 80 %, "
                     "T1 30-60 %, T3 <= 5 %): " + "; ".join(
                         ", ".join(f"{k}={v}" for k, v in h["point"].items()) for h in hits) + ".")
    else:
        t2 = max(table, key=lambda e: (e["paths"]["T2"] or {}).get("H") or -1e9)
        lines.append("No point reproduces all three observations (T2 >= 80 %, T1 30-60 %, T3 <= 5 %). The point "
                     "with the largest T2 reduction is " + ", ".join(f"{k}={v}" for k, v in t2["point"].items())
                     + ": " + ", ".join(f"{t} {t2['paths'][t]['H']:.1f} %" for t in ("T1", "T2", "T3")
                                        if t2["paths"][t] and t2["paths"][t]["H"] is not None) + ".")
    with open(argv[2] + ".md", "w") as f:
        f.write("".join(lines) + "\n")
    print(f"plot_sensitivity: {len(points)} points, {len(hits)} reproduce all three -> {argv[2]}.json, .png, .md")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
