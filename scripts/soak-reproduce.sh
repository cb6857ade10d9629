#!/usr/bin/env bash
# Runs the main job, the default `tovsim reproduce` (videos included), N times in a row, each in a
# fresh folder, and prints the number of crashes, the wall time (min / median / max) and the peak
# resident memory. A run killed by a signal keeps its folder, its log and its core dump (the kernel
# writes `core` into the working folder, which is the run's folder, never the repository's core/),
# and gdb prints the crashing thread's backtrace. Not part of CI (about 3 minutes a run on 2 cores).
#   bash scripts/soak-reproduce.sh [N] [-- REPRODUCE_ARGS...]
set -euo pipefail
cd "$(dirname "$0")/.."
runs="${1:-20}"
shift || true
[ "${1:-}" = "--" ] && shift
case "$runs" in '' | *[!0-9]* | 0) echo "soak-reproduce: N must be a positive whole number" >&2; exit 2 ;; esac
bash scripts/build.sh release tovsim >/dev/null
exe="$(pwd)/build/release/tovsim"
work=$(mktemp -d /tmp/tovsim-soak.XXXXXX)
ulimit -c unlimited 2>/dev/null || echo "soak-reproduce: core dumps not allowed here (ulimit -c)" >&2

echo "soak-reproduce: $runs runs of 'tovsim reproduce $*' on $(nproc) cores into $work, $(date -u +%FT%TZ)"
crashes=0 failures=0
walls=() rss=()
for k in $(seq 1 "$runs"); do
  dir="$work/run-$k"
  mkdir -p "$dir"
  set +e
  (cd "$dir" && exec /usr/bin/time -f '%e %M' -o "$dir/time" "$exe" reproduce --out "$dir/out" "$@" >"$dir/log" 2>&1)
  rc=$?
  set -e
  # GNU time reports a signalled child as "Command terminated by signal N" before its figures.
  read -r wall kb < <(tail -n 1 "$dir/time")
  walls+=("$wall")
  rss+=("$kb")
  signal=$(sed -n 's/^Command terminated by signal \([0-9]*\).*/\1/p' "$dir/time")
  if [ -n "$signal" ]; then
    crashes=$((crashes + 1))
    echo "run $k: killed by signal $signal after $wall s (kept: $dir)"
    if [ -f "$dir/core" ] && command -v gdb >/dev/null; then
      gdb -batch -ex 'thread apply all bt 12' "$exe" "$dir/core" >"$dir/backtrace.txt" 2>&1 || true
      grep -m1 -A14 'received signal\|^Thread 1 ' "$dir/backtrace.txt" || true
    fi
  elif [ "$rc" -ne 0 ]; then
    failures=$((failures + 1))
    echo "run $k: exit $rc after $wall s (kept: $dir): $(tail -n 1 "$dir/log")"
  else
    echo "run $k: ok in $wall s, peak RSS $((kb / 1024)) MiB"
    rm -rf "$dir"
  fi
done

stat3() { printf '%s\n' "$@" | sort -g | awk '{a[NR] = $1} END {
  m = (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2; printf "%.1f / %.1f / %.1f", a[1], m, a[NR]}'; }
echo "soak-reproduce: crashes: $crashes of $runs runs; other failures: $failures"
echo "soak-reproduce: wall s (min / median / max): $(stat3 "${walls[@]}")"
echo "soak-reproduce: peak RSS MiB (min / median / max): $(stat3 $(printf '%s\n' "${rss[@]}" | awk '{print $1 / 1024}'))"
[ "$crashes" -eq 0 ] && [ "$failures" -eq 0 ] && rmdir "$work" 2>/dev/null || true
[ "$crashes" -eq 0 ] && [ "$failures" -eq 0 ]
