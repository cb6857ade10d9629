#!/usr/bin/env bash
# The main job: installs the dependencies, builds Release, reproduces the paper into out/paper.
# Extra arguments go to `tovsim reproduce` (e.g. --no-video, --out DIR).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh release tovsim   # the main job needs only the program
./build/release/tovsim reproduce "$@"
