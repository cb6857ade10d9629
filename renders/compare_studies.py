#!/usr/bin/env python3
"""Two `tovsim reproduce` folders side by side: the study's outcomes per path and condition
(summary.json study.*), and per trial (same seeds, so trial k is the same person in both) how
far H, arrival and the executed mean joint speed moved.

    python3 renders/compare_studies.py BEFORE_DIR AFTER_DIR [--part study|exp2]

Prints a Markdown table; exits 2 on unreadable input.
"""
import csv
import json
import statistics
import sys
from pathlib import Path


def load_trials(folder):
    with open(folder / "trials.csv", newline="") as f:
        return {(int(r["trial"]), r["condition"]): r for r in csv.DictReader(f)}


def number(row, key):
    v = row.get(key, "")
    return float(v) if v not in ("", None) else None


def fmt(stat):
    return "-" if not stat or stat.get("n", 0) == 0 else f"{stat['mean']:.3f} ± {stat['ci95']:.3f}"


def main(argv):
    if len(argv) < 3:
        print("usage: compare_studies.py BEFORE_DIR AFTER_DIR [--part study|exp2]", file=sys.stderr)
        return 2
    before, after = Path(argv[1]), Path(argv[2])
    part = argv[argv.index("--part") + 1] if "--part" in argv else "study"
    try:
        sb = json.loads((before / "summary.json").read_text())[part]
        sa = json.loads((after / "summary.json").read_text())[part]
    except (OSError, KeyError, json.JSONDecodeError) as e:
        print(f"compare_studies: cannot read the summaries: {e}", file=sys.stderr)
        return 2
    print("| path | condition | executed (before / after) | arrived | H before | H after | joint speed before (rad/s) | joint speed after |")
    print("|---|---|---|---|---|---|---|---|")
    for path in sorted(sb):
        for cond in ("unguided", "guided"):
            b = sb[path]["conditions"].get(cond, {})
            a = sa.get(path, {}).get("conditions", {}).get(cond, {})
            print(f"| {path} | {cond} | {b.get('executed')} / {a.get('executed')} | {b.get('arrived')} / {a.get('arrived')} "
                  f"| {fmt(b.get('H'))} | {fmt(a.get('H'))} | {fmt(b.get('mean_joint_speed'))} | {fmt(a.get('mean_joint_speed'))} |")
    print()
    print("| path | condition | trials | same executed/arrived | median abs dH/H | max abs dH/H | median abs d(joint speed) rad/s | max |")
    print("|---|---|---|---|---|---|---|---|")
    for path in sorted(sb):
        tb, ta = load_trials(before / part / path), load_trials(after / part / path)
        for cond in ("unguided", "guided"):
            keys = sorted(k for k in tb if k[1] == cond and k in ta)
            same = sum(tb[k]["executed"] == ta[k]["executed"] and tb[k]["arrived"] == ta[k]["arrived"] for k in keys)
            dh, dv = [], []
            for k in keys:
                hb, ha = number(tb[k], "H"), number(ta[k], "H")
                if hb and ha:
                    dh.append(abs(ha - hb) / hb)
                vb, va = number(tb[k], "mean_joint_speed_rad_s"), number(ta[k], "mean_joint_speed_rad_s")
                if tb[k]["executed"] == "1" and ta[k]["executed"] == "1" and vb is not None and va is not None:
                    dv.append(abs(va - vb))
            med = lambda xs: f"{statistics.median(xs):.4f}" if xs else "-"
            mx = lambda xs: f"{max(xs):.4f}" if xs else "-"
            print(f"| {path} | {cond} | {len(keys)} | {same} | {med(dh)} | {mx(dh)} | {med(dv)} | {mx(dv)} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
