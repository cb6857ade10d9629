#!/usr/bin/env bash
# A soak: about 10^4 haptic trials in one process (tovsim reproduce --no-video with a large study:
# T1-T3, unguided and guided, every person a new seed), then two checks:
#   - no NaN or infinity in any CSV or JSON written;
#   - the resident memory at the end within 10 % of its value after the first 100 trials.
# Not part of CI (about 10 minutes on 2 cores).   bash scripts/soak.sh [PEOPLE_PER_PATH] [OUT]
set -euo pipefail
cd "$(dirname "$0")/.."
people="${1:-1667}"   # 3 paths x 2 conditions x 1667 = 10002 study trials (+ experiment 2)
out="${2:-$(mktemp -d)/soak}"
bash scripts/build.sh release tovsim >/dev/null
rm -rf "$out"
start=$(date +%s)
./build/release/tovsim reproduce --no-video --study-trials "$people" --seed 7 --out "$out" >"$out.log" 2>&1 &
pid=$!
rss_first="" rss_last=""
count() { find "$out" -path '*/jobs/*.json' 2>/dev/null | wc -l; }
while kill -0 "$pid" 2>/dev/null; do
  rss=$(awk '/^VmRSS/ {print $2}' "/proc/$pid/status" 2>/dev/null || true)
  if [ -n "$rss" ]; then
    rss_last=$rss
    [ -z "$rss_first" ] && [ "$(count)" -ge 100 ] && rss_first=$rss
  fi
  sleep 1
done
wait "$pid" || { echo "soak: tovsim failed (log: $out.log)" >&2; tail -5 "$out.log" >&2; exit 1; }
wall=$(( $(date +%s) - start ))
trials=$(count)
nonfinite=$( (grep -rliE '(^|[^a-z])(-?nan|-?inf|infinity)([^a-z]|$)' --include='*.csv' --include='*.json' "$out" || true) | wc -l)
echo "soak: $trials trials in ${wall} s; files with NaN or inf: $nonfinite; RSS after 100 trials ${rss_first} kB, at the end ${rss_last} kB"
growth=$(awk -v a="$rss_first" -v b="$rss_last" 'BEGIN {printf "%.1f", 100 * (b - a) / a}')
echo "soak: RSS growth ${growth} %"
[ "$nonfinite" -eq 0 ] || { echo "soak: non-finite values in the outputs" >&2; exit 1; }
awk -v g="$growth" 'BEGIN {exit !(g <= 10 && g >= -10)}' || { echo "soak: resident memory grew by more than 10 %" >&2; exit 1; }
echo "soak: 2 passed, 0 failed"
