#!/usr/bin/env bash
# The hard-sphere engine side by side with Smallenburg's single-event neighbour-list
# EDMD (the fastest public EDMD code we know; github.com/FSmallenburg/EDMD, folder
# Single/), on the same machine in the same run, at the four benchmark points:
# N = 500 and 32000, phi = 0.3 and 0.45, elastic spheres from an FCC start.
#
# That code is not part of enskog: clone it yourself and point SMALLENBURG_EDMD at the
# clone. For each point this script compiles a copy of Single/mdSingle.c with the
# repository's Makefile flags, changing only its settings at the top (FCC start, N,
# packing fraction, end time, no thermostat) and printing its collision counter at the
# end. Its rate is (collisions(T2) - collisions(T1)) / (wall(T2) - wall(T1)) over two
# runs, so start-up and the melting of the crystal (to T1, about 20 collisions per
# particle) are left out, as enskog_edmd_bench leaves them out. The two codes alternate,
# REPEATS times per point (default 3), because this machine's speed wanders by 10-30 %;
# the best of each and their ratio are reported, and the median ratio of the pairs.
# Both codes run on the same core (PIN_CPU, default the first this shell may use; empty:
# no pinning), since on this VM the two cores differed by up to 1.5x at the same time.
#
# usage: SMALLENBURG_EDMD=/path/to/EDMD [REPEATS=3] [COLLISIONS=4e6] [PIN_CPU=k] bench/edmd_vs_smallenburg.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
bench=${ENSKOG_EDMD_BENCH:-$root/build/release/bench/enskog_edmd_bench}
[[ -x $bench ]] || { echo "build first: cmake --preset release && cmake --build --preset release" >&2; exit 1; }
src=${SMALLENBURG_EDMD:?set SMALLENBURG_EDMD to a clone of github.com/FSmallenburg/EDMD}
[[ -f $src/Single/mdSingle.c ]] || { echo "no Single/mdSingle.c under $src" >&2; exit 1; }
twister=$src/Single/mt19937ar.c
[[ -f $twister ]] || twister=$src/Grow/mt19937ar.c
[[ -f $twister ]] || { echo "no mt19937ar.c under $src/Single or $src/Grow" >&2; exit 1; }
repeats=${REPEATS:-3}
collisions=${COLLISIONS:-4e6}
# shellcheck source=pin_cpu.sh
source "$here/pin_cpu.sh"
# shellcheck source=median.sh
source "$here/median.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# N phi T1 collisions-per-particle-per-time-unit (theirs: d = 1, m = 1, kT = 1). enskog
# runs at the skin `enskog run` takes by default (hard_default_skin); their shell stays at
# its default of 1.5 diameters, which was their fastest within 1 % at N = 32000 (shells
# 1.3 to 1.8 tried at phi = 0.3, and 1.3, 1.5, 1.7 at 0.45; AMD EPYC, 2026-12-22).
points=("500 0.3 4 5.05" "500 0.45 1.5 14.2" "32000 0.3 4 5.05" "32000 0.45 1.5 14.2")

# Compiles their code for one point and end time; prints the binary's path.
build_theirs() {
  local n=$1 phi=$2 end=$3 dir
  dir=$work/sm_${n}_${phi}_${end}
  mkdir -p "$dir"
  cp "$src/Single/mdSingle.c" "$src/Single/mdSingle.h" "$dir/"
  cp "$twister" "$dir/mt19937ar.c"
  sed -i -e "s/^double maxtime = [0-9.e+-]*;/double maxtime = $end;/" \
    -e "s/^int makesnapshots = [01];/int makesnapshots = 0;/" \
    -e "s/^int initialconfig = [01];/int initialconfig = 1;/" \
    -e "s/^double packfrac = [0-9.]*;/double packfrac = $phi;/" \
    -e "s/^int N = [0-9]*;/int N = $n;/" \
    -e "s/^const int usethermostat = [01];/const int usethermostat = 0;/" \
    -e 's/^    free(eventlists);/    free(eventlists);\n    printf("FINALCOLLISIONS %u\\n", colcounter);/' \
    "$dir/mdSingle.c"
  for setting in "maxtime = $end;" "initialconfig = 1;" "packfrac = $phi;" "N = $n;" "usethermostat = 0;" FINALCOLLISIONS; do
    grep -q "$setting" "$dir/mdSingle.c" || { echo "could not set '$setting' in their mdSingle.c" >&2; exit 1; }
  done
  (cd "$dir" && gcc -Wall -Ofast -funroll-loops -march=native mdSingle.c -o md -lm)
  echo "$dir/md"
}

# Runs one of their binaries in its own directory; prints "collisions wall_seconds".
run_theirs() {
  local binary=$1 t0 t1 count
  t0=$(date +%s.%N)
  count=$(cd "$(dirname "$binary")" && ${pin[@]+"${pin[@]}"} ./md | awk '/^FINALCOLLISIONS/ { print $2 }')
  t1=$(date +%s.%N)
  awk -v c="$count" -v a="$t0" -v b="$t1" 'BEGIN { printf "%s %.6f\n", c, b - a }'
}

printf "%6s %5s %14s %14s %7s %13s\n" N phi enskog/s smallenburg/s ratio median_ratio
for point in "${points[@]}"; do
  read -r n phi t1 per_time <<<"$point"
  t2=$(awk -v t1="$t1" -v c="$collisions" -v n="$n" -v r="$per_time" 'BEGIN { printf "%.6g", t1 + c / (n * r) }')
  short=$(build_theirs "$n" "$phi" "$t1")
  long=$(build_theirs "$n" "$phi" "$t2")
  best_ours=0 best_theirs=0 ratios=()
  for ((r = 0; r < repeats; r++)); do
    ours=$(${pin[@]+"${pin[@]}"} "$bench" "$n" "$phi" "$collisions" default | awk '{ print $6 }')
    read -r c1 w1 <<<"$(run_theirs "$short")"
    read -r c2 w2 <<<"$(run_theirs "$long")"
    theirs=$(awk -v c1="$c1" -v c2="$c2" -v w1="$w1" -v w2="$w2" 'BEGIN { printf "%.6g", (c2 - c1) / (w2 - w1) }')
    ratios+=("$(awk -v a="$ours" -v b="$theirs" 'BEGIN { print a / b }')")
    best_ours=$(larger "$best_ours" "$ours")
    best_theirs=$(larger "$best_theirs" "$theirs")
  done
  printf "%6d %5.2f %14.4g %14.4g %7.3f %13.3f\n" "$n" "$phi" "$best_ours" "$best_theirs" \
    "$(awk -v a="$best_ours" -v b="$best_theirs" 'BEGIN { print a / b }')" "$(median "${ratios[@]}")"
done
