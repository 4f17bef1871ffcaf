#!/usr/bin/env bash
# The main job on its built-in default: the paper's Table 1 reproduced
# cell by cell with small bounds (`ascat reproduce --quick`: searches,
# certificates re-checked by `ascat verify`, simulations, the theorems'
# schedulers, the complexity runs).  The report goes to build/demo/results;
# the table ends the output.
set -euo pipefail
build=${1:-build}
out="$build/demo/results"
mkdir -p "$build/demo"
ascat="$build/cli/ascat"

echo "== ascat reproduce --quick --out $out"
"$ascat" reproduce --quick --out "$out"
