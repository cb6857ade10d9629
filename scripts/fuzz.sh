#!/usr/bin/env bash
# Builds the libFuzzer harnesses (preset asan: clang, ASan + UBSan, the unit tests' build) and
# runs each one from its seed corpus in fuzz/corpus/. A finding (crash, sanitizer report,
# unexpected exception) fails the script and leaves the input in build/asan/fuzz/findings/.
#   bash scripts/fuzz.sh [SECONDS]        each harness for SECONDS (default 15; CI)
#   bash scripts/fuzz.sh --runs N         each harness for N executions (the long run)
set -euo pipefail
cd "$(dirname "$0")/.."
limit=(-max_total_time="${1:-15}")
if [ "${1:-}" = "--runs" ]; then limit=(-runs="$2"); fi
bash scripts/build.sh asan fuzz_scenario fuzz_pose fuzz_record fuzz_live_packet >/dev/null
mkdir -p build/asan/fuzz/findings
for harness in scenario pose record live_packet; do
  work=$(mktemp -d)  # new inputs go here, not into the seed corpus
  log="build/asan/fuzz/fuzz_$harness.log"
  if ! ASAN_OPTIONS=detect_leaks=1 ./build/asan/fuzz_"$harness" "${limit[@]}" -timeout=10 -rss_limit_mb=2048 \
        -artifact_prefix=build/asan/fuzz/findings/"$harness"- "$work" fuzz/corpus/"$harness" >"$log" 2>&1; then
    tail -n 30 "$log" >&2
    echo "fuzz: $harness: a finding (input in build/asan/fuzz/findings/)" >&2
    rm -rf "$work"
    exit 1
  fi
  echo "fuzz: $harness: $(grep -oE 'Done [0-9]+ runs in [0-9]+ second' "$log" | tail -n 1), no finding"
  rm -rf "$work"
done
echo "fuzz: 4 passed, 0 failed"
