#!/usr/bin/env bash
# `tovsim sweep --optimum needed` against `--optimum all` on a 3 x 3 grid around the identified
# scene: renders/plot_sweep.py, which states the criterion on its own, ranks both sweeps the same
# (identify.csv and identify.json byte for byte), the two CSVs differ only in the rows the cheap one
# left without the optimum, and the figures are drawn from both.
set -euo pipefail
exe="$1" src="$2"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
for mode in all needed; do
  "$exe" sweep "$src"/scenarios/exp2_T{1,2,3}.yaml --both-signs T2 --x 0.5:0.7:3 --y -0.3:-0.1:3 --threads 2 \
    --optimum "$mode" --out "$tmp/$mode" 2> "$tmp/$mode.err" || { cat "$tmp/$mode.err"; exit 1; }
  /usr/bin/python3 "$src/renders/plot_sweep.py" "$tmp/$mode" > /dev/null
  ls "$tmp/$mode/figures/sweep_T1.png" "$tmp/$mode/figures/sweep_T2m90.png" "$tmp/$mode/figures/sweep_score.png" \
    > /dev/null
done
cmp "$tmp/all/identify.csv" "$tmp/needed/identify.csv"
cmp "$tmp/all/identify.json" "$tmp/needed/identify.json"
/usr/bin/python3 - "$tmp" <<'PY'
import csv, os, sys
tmp = sys.argv[1]
lines = {m: open(os.path.join(tmp, m, "sweep.csv")).read().splitlines() for m in ("all", "needed")}
rows = {m: list(csv.DictReader(lines[m])) for m in lines}
assert len(rows["all"]) == len(rows["needed"]) == 36
skipped = 0
for full, line_full, cheap, line_cheap in zip(rows["all"], lines["all"][1:], rows["needed"], lines["needed"][1:]):
    if cheap["optimum_found"] != "":
        assert line_cheap == line_full, (line_full, line_cheap)
        continue
    skipped += 1
    optimum = {"optimum_found", "optimum_feasible", "optimum_H", "optimum_jvi", "optimum_sigma_min", "optimum_grasp",
               "reduction_H_pct", "reduction_jvi_pct", "evaluations"}
    for k in full:
        assert cheap[k] == ("" if k in optimum else full[k]), (k, full[k], cheap[k])
assert 0 < skipped < 36, skipped
scored = [l for l in open(os.path.join(tmp, "needed", "identify.csv")).read().splitlines()[1:] if l.split(",")[4]]
assert scored, "no placement scored: the comparison would be empty"
print(f"plot_sweep: the same identification; {skipped} of 36 rows without the optimum, {len(scored)} placements scored")
PY
