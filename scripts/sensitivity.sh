#!/usr/bin/env bash
# Which virtual person reproduces the paper? The exp2 study at the identified scene, swept over
# the person's response to the cue's force and torque and over their drift, into OUT (default
# out/sensitivity): one resumable batch per path and point, the collected table, and the figure,
# numbers and paragraph of renders/plot_sensitivity.py. The paper's numbers come from
# PAPER_SUMMARY (default out/paper/summary.json, what `scripts/reproduce.sh` writes).
#   scripts/sensitivity.sh [OUT] [TRIALS] [PAPER_SUMMARY]
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out/sensitivity}" trials="${2:-20}" paper="${3:-out/paper/summary.json}"
[ -f "$paper" ] || { echo "sensitivity: $paper: no reproduce summary (run scripts/reproduce.sh first)"; exit 2; }
mkdir -p "$out"
exe=build/release/tovsim
[ -x "$exe" ] || bash scripts/build.sh release tovsim
for path in T1 T2 T3; do
  "$exe" run "scenarios/exp2_$path.yaml" --trials "$trials" --no-traces \
    --sweep haptic.human.yield.rate_rotation=1,2,4 \
    --sweep haptic.human.yield.rate_translation=0.02,0.04 \
    --sweep haptic.human.noise.drift_std=0.002,0.004 \
    --out "$out/$path" 2> "$out.$path.log" || { tail -3 "$out.$path.log"; exit 1; }
done
"$exe" collect "$out" --out "$out/trials.csv"
/usr/bin/python3 renders/plot_sensitivity.py "$out/trials.csv" "$out/sensitivity" "$paper"
