#!/usr/bin/env bash
# cmake --install into a temporary prefix: the installed program finds its data under
# <prefix>/share/tovsim, not in the source tree, and from another folder gives the build tree's
# answers (eval) and runs a batch.
set -euo pipefail
build="$1" src="$2"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" > /dev/null
exe="$tmp/prefix/bin/tovsim" data="$tmp/prefix/share/tovsim"
mkdir "$tmp/elsewhere" && cd "$tmp/elsewhere"
"$exe" --version | grep -qF "data folder $data" || { echo "the installed program's data folder: $("$exe" --version)"; exit 1; }
[ -x "$tmp/prefix/bin/tovsim-client" ] || { echo "not installed: bin/tovsim-client"; exit 1; }
for f in scenarios/exp2_T1.yaml scenarios/schedules/exp2_within.yaml scenarios/devices/touch.yaml models/viper_s850.xml \
  renders/plot_figures.py scripts/live_client.py; do
  [ -f "$data/$f" ] || { echo "not installed: $f"; exit 1; }
done
"$exe" eval "$data/scenarios/exp2_T1.yaml" --json > installed.json
"$build/tovsim" eval "$src/scenarios/exp2_T1.yaml" --json > built.json
# The same answers; only the model's path names the folder it was read from.
diff <(grep -v '"model":' installed.json) <(grep -v '"model":' built.json) ||
  { echo "eval differs between the installed and the built program"; exit 1; }
grep -qF "\"model\": \"$data/models/viper_s850.xml\"" installed.json || { echo "the installed eval read another model"; exit 1; }
"$exe" run "$data/scenarios/exp2_T3.yaml" --trials 1 --no-traces --threads 1 --out run 2> run.err || { cat run.err; exit 1; }
[ -f run/trials.csv ] || { echo "no trials.csv"; exit 1; }
# The Python module, installed beside the program: it imports from the installed package, finds
# the installed data, and gives eval's H.
py=/usr/bin/python3
site="$tmp/prefix/lib/python$($py -c 'import sys; print("%d.%d" % sys.version_info[:2])')/dist-packages"
[ -f "$site/tovsim/__init__.py" ] || { echo "the Python package is not installed under $site"; exit 1; }
PYTHONPATH="$site" $py -c "
import json, tovsim
assert tovsim.__file__.startswith('$site'), tovsim.__file__
assert tovsim.data_folder() == '$data', tovsim.data_folder()
h = tovsim.load('$data/scenarios/exp2_T1.yaml').evaluate()['H']
assert h == json.load(open('installed.json'))['H'], h
" || { echo "the installed Python module failed"; exit 1; }
echo "installed into $tmp/prefix: --version, eval (same as the build tree's), a batch run from $PWD, and the Python module"
