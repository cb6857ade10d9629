#!/usr/bin/env bash
# Installs the dependencies, builds Release and the ASan+UBSan build, and runs every test:
# all tests on Release, the unit tests again under the sanitizers, then each libFuzzer harness
# for 15 s from its seed corpus.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh release
ctest --preset release -j "$(nproc)"
bash scripts/build.sh asan
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 ctest --preset asan -j "$(nproc)"
bash scripts/fuzz.sh 15
