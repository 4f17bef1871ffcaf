#!/usr/bin/env bash
# The main job on its built-in default: the paper's non-sufficiency example
# (Section 4: Algorithm 1 with the alternating u sequence).  Searches for a
# non-scattering end component, writes its certificate and re-checks it.
set -euo pipefail
build=${1:-build}
out="$build/demo"
mkdir -p "$out"
ascat="$build/cli/ascat"

echo "== ascat search --algorithm alg1 --u alternating --robots 3 --witness $out/witness.json"
"$ascat" search --algorithm alg1 --u alternating --robots 3 --witness "$out/witness.json" --quiet
echo
echo "== ascat verify $out/witness.json"
"$ascat" verify "$out/witness.json"
echo
echo "== the same with 2 robots (the engine needs 3)"
"$ascat" search --algorithm alg1 --u alternating --robots 2 --quiet | head -1
