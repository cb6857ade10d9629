#!/usr/bin/env bash
# Installs every Debian 12 package tovsim needs (build, tests, benchmarks, renders, figures).
# Idempotent and quick when everything is already there.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev
  libmujoco-dev libmujoco-samples libqhull-dev   # MuJoCo 2.2.2; its CMake target names the qhull headers
  libosmesa6-dev ffmpeg                          # off-screen rendering, MP4 video
  libpng-dev                                     # PNG images of renders
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  liborocos-kdl-dev                              # benchmark baseline only
  clang libclang-rt-14-dev                       # libFuzzer harnesses (scripts/fuzz.sh)
  clang-format                                   # the format check (scripts/check_format.sh)
  python3 python3-matplotlib python3-numpy python3-scipy  # figures and the study statistics
  python3-dev pybind11-dev python3-pytest python3-pandas  # the Python module, its tests and DataFrames
  libglfw3-dev libx11-dev libspnav-dev           # tovsim live: the window, the SpaceMouse (spacenavd)
  xvfb xauth x11-apps imagemagick xdotool        # the live window headless (xvfb-run), screenshot, keys
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update -q
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
