#!/usr/bin/env bash
# renders/plot_batch.py on the table `tovsim collect` makes of a small key sweep: every group's
# mean H and joint speed, their 95 % CIs and counts agree with the batch's own summary.json
# (computed in C++ from the trials in memory, not from the CSV), and the figure is written.
set -euo pipefail
exe="$1" src="$2"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
"$exe" run "$src/scenarios/exp2_T3.yaml" --trials 3 --no-traces --threads 1 \
  --sweep haptic.cue_gains.rotation=0.01,0.04 --out "$tmp/sweep" 2> "$tmp/run.err" || { cat "$tmp/run.err"; exit 1; }
"$exe" collect "$tmp/sweep" --out "$tmp/trials.csv" 2> /dev/null
/usr/bin/python3 "$src/renders/plot_batch.py" "$tmp/trials.csv" "$tmp/figure"
/usr/bin/python3 - "$tmp" <<'PY'
import json, os, sys
tmp = sys.argv[1]
groups = json.load(open(os.path.join(tmp, "figure.json")))["groups"]
assert len(groups) == 4, len(groups)  # 2 values x 2 conditions
checked = 0
for g in groups:
    folder = os.path.join(tmp, "sweep", "haptic.cue_gains.rotation=" + g["swept"]["haptic.cue_gains.rotation"])
    summary = json.load(open(os.path.join(folder, "summary.json")))["conditions"][g["condition"]]
    for mine, theirs in (("H", "H"), ("mean_joint_speed", "mean_joint_speed")):
        a, b = g[mine], summary[theirs]
        assert a["n"] == b["n"], (mine, a, b)
        # The means to the CSV's 10 digits; the CIs to 1e-4, the C++ Student-t table's rounding
        # (t975 to four digits, against scipy's).
        assert abs(a["mean"] - b["mean"]) <= 1e-8 * max(1.0, abs(b["mean"])), (g["condition"], mine, a, b)
        assert abs(a["ci95"] - b["ci95"]) <= 1e-4 * abs(b["ci95"]), (g["condition"], mine, a, b)
        checked += 1
    if g["condition"] != "unguided":
        assert g["paired_vs_unguided"]["H"]["n"] == g["H"]["n"], g
assert os.path.getsize(os.path.join(tmp, "figure.png")) > 20000
print(f"plot_batch: {checked} group statistics agree with the batches' summary.json")
PY
