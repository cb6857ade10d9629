#!/usr/bin/env bash
# The machine's floor of missed 1 kHz deadlines: the bare loop of `tovsim live` with no work
# (clients/deadline_floor.cpp), in SCHED_FIFO where allowed. Prints one line:
#   floor: ticks N, missed M (P %) in S stalls, worst late L ms, scheduling SCHED_FIFO|normal (...)
#   scripts/deadline-floor.sh [SECONDS] [BUILD_DIR]     (defaults: 30, build/release)
set -euo pipefail
usage() { echo "usage: scripts/deadline-floor.sh [SECONDS] [BUILD_DIR]   (defaults: 30 build/release)" >&2; exit 2; }
[ "$#" -le 2 ] || usage
seconds="${1:-30}"
[[ "$seconds" =~ ^[0-9]+([.][0-9]+)?$ ]] || usage
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${2:-$root/build/release}"
exe="$build/clients/tovsim-deadline-floor"
[ -x "$exe" ] || { echo "deadline-floor: $exe not built (cmake --build $build --target tovsim-deadline-floor)" >&2; exit 1; }
"$exe" "$seconds"
