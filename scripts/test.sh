#!/usr/bin/env bash
# Installs the dependencies, builds and runs every test, timing each phase:
#   - Release: all targets, all tests but the ThreadSanitizer-only one, by label (unit, cli, lint);
#   - ASan + UBSan (clang): the unit-test binaries and the libFuzzer harnesses, one build; the
#     unit tests;
#   - ThreadSanitizer: the multi-threaded tests (the job pool, the thread-count determinism tests,
#     the sweep's threads, two renderers at once, reproduce with its videos on two threads); any
#     report fails, and the reports are counted;
#   - each libFuzzer harness for 15 s from its seed corpus.
# At the end (also after a failure) a table of the phases' wall times.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"
phases=()
started=$(date +%s)

report() {
  local status=$?
  echo "test.sh: phase times on $(nproc) cores (wall s):"
  for p in "${phases[@]}"; do echo "  $p"; done
  echo "  total $(($(date +%s) - started))"
  return $status
}
trap report EXIT

phase() {  # NAME COMMAND...: runs the command and records its wall time
  local name="$1" t0 status=0
  shift
  t0=$(date +%s)
  "$@" || status=$?
  phases+=("$(printf '%-22s %5d%s' "$name" $(($(date +%s) - t0)) "$([ $status -eq 0 ] || echo "  FAILED ($status)")")")
  return $status
}

phase install bash scripts/install-deps.sh

phase release-build bash scripts/build.sh release
phase release-tests-unit ctest --preset release -j "$jobs" -L '^unit$'
phase release-tests-cli ctest --preset release -j "$jobs" -L '^cli$'
phase release-tests-other ctest --preset release -j "$jobs" -LE '^(unit|cli)$'  # lint, and any unlabelled

# The unit tests are all that runs under ASan, with the fuzzers (scripts/fuzz.sh builds those
# in the same tree, on the libraries built here): their binaries only.
unit_binaries=(tov_core_tests tov_operators_tests tov_sim_tests tov_config_tests tov_render_tests tov_study_tests
  tov_live_tests tov_panda_tests tov_alloc_tests tov_client_tests)
phase asan-build bash scripts/build.sh asan "${unit_binaries[@]}"
phase asan-tests env ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --preset asan -j "$jobs"

# What the multi-threaded tests need: tovsim for the command-line ones.
rm -f build/tsan/tsan-report.*
phase tsan-build bash scripts/build.sh tsan tovsim tov_cli_tests tov_study_tests tov_render_tests osmesa_fence_race
tsan_tests() {
  local status=0
  ctest --preset tsan -j "$jobs" || status=$?
  local reports
  reports=$(cat build/tsan/tsan-report.* 2>/dev/null | grep -c '^WARNING: ThreadSanitizer' || true)
  echo "tsan: $reports reports (suppressions: tests/tsan.supp)"
  if [ "$reports" -ne 0 ]; then
    cat build/tsan/tsan-report.* >&2
    status=1
  fi
  return $status
}
phase tsan-tests tsan_tests

phase fuzz bash scripts/fuzz.sh 15
