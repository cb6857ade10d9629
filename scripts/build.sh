#!/usr/bin/env bash
# Configures and builds one CMake preset (release by default), all targets or the ones named:
#   scripts/build.sh [release|asan] [TARGET ...]
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
shift || true
cmake --preset "$preset" >/dev/null
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build --preset "$preset" -j "$(nproc)" "${targets[@]}"
