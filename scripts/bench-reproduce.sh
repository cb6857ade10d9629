#!/usr/bin/env bash
# Wall time of `tovsim reproduce --no-video` and of the full run (with the six videos), each over
# three runs into fresh folders, with the median. Builds Release first. Quote the medians, and say
# what else was running on the machine.
#   bash scripts/bench-reproduce.sh [RUNS]
set -euo pipefail
cd "$(dirname "$0")/.."
runs="${1:-3}"
bash scripts/build.sh release tovsim >/dev/null
exe=./build/release/tovsim
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

measure() {  # label, then the reproduce arguments
  local label="$1"; shift
  local times=()
  for k in $(seq 1 "$runs"); do
    local start end
    start=$(date +%s.%N)
    "$exe" reproduce --out "$work/$label-$k" "$@" >"$work/$label-$k.log" 2>&1 || {
      echo "bench-reproduce: $label run $k failed (log: $work/$label-$k.log)" >&2; cat "$work/$label-$k.log" >&2; exit 1; }
    end=$(date +%s.%N)
    times+=("$(awk -v a="$start" -v b="$end" 'BEGIN {print b - a}')")
    rm -rf "${work:?}/$label-$k"
  done
  printf '%s' "$label:"
  printf ' %.1f' "${times[@]}"
  printf ' s; median %.1f s\n' "$(printf '%s\n' "${times[@]}" | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}')"
}

echo "bench-reproduce: $(nproc) cores, $runs runs each, $(date -u +%FT%TZ)"
measure no-video --no-video
measure full
