#!/usr/bin/env bash
# scripts/check-layers must fail on a copy of the tree with one include that goes up
# (core/ including app/) and on one with a cycle inside a module, and pass on the copy
# as it is. usage: check_layers_fails.sh SOURCE_DIR SCRATCH_DIR
set -euo pipefail
src=$1
scratch=$2
rm -rf "$scratch"
mkdir -p "$scratch"
cp "$src/ARCHITECTURE.md" "$scratch/"
cp -r "$src/src" "$scratch/src"
check() { python3 "$src/scripts/check-layers" "$scratch"; }
check > "$scratch/clean.log" || { cat "$scratch/clean.log"; echo "FAIL: the unchanged copy does not pass"; exit 1; }
echo '#include "enskog/app/run_simulation.hpp"' >> "$scratch/src/enskog/core/vec3.hpp"
if check > "$scratch/up.log"; then echo "FAIL: an upward include (core/ -> app/) passed"; exit 1; fi
grep -q 'core/vec3.hpp.*includes app/run_simulation.hpp' "$scratch/up.log" || { cat "$scratch/up.log"; exit 1; }
cp "$src/src/enskog/core/vec3.hpp" "$scratch/src/enskog/core/vec3.hpp"
echo '#include "enskog/core/box.hpp"' >> "$scratch/src/enskog/core/system.hpp"
echo '#include "enskog/core/system.hpp"' >> "$scratch/src/enskog/core/box.hpp"
if check > "$scratch/cycle.log"; then echo "FAIL: an include cycle passed"; exit 1; fi
grep -q 'include cycle' "$scratch/cycle.log" || { cat "$scratch/cycle.log"; exit 1; }
rm -rf "$scratch"
echo "check-layers fails on an upward include and on a cycle, and passes the tree as it is"
