#!/usr/bin/env bash
# Collisions per second of the hard-sphere engine on one core, at the four benchmark
# points: N = 500 and 32000, phi = 0.3 and 0.45, elastic spheres from an FCC start,
# timed after melting (bench/bench_edmd.cpp). This machine's speed wanders by 10-30 %
# from minute to minute, so each point runs REPEATS times (default 3) and the best rate
# is reported, beside the target (twice the rate once measured for the fastest public
# EDMD code). bench/edmd_vs_smallenburg.sh runs that code beside this one, which
# is the fairer test on a machine whose speed wanders. Runs are pinned to one core
# (PIN_CPU, as there).
# usage: [REPEATS=3] [COLLISIONS=5e6] [PIN_CPU=k] bench/edmd_speed.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
bench=${ENSKOG_EDMD_BENCH:-$root/build/release/bench/enskog_edmd_bench}
[[ -x $bench ]] || { echo "build first: cmake --preset release && cmake --build --preset release" >&2; exit 1; }
source "$here/pin_cpu.sh"
repeats=${REPEATS:-3}
collisions=${COLLISIONS:-5e6}
# N phi target (collisions/s). enskog runs at the skin `enskog run` takes by default
# (hard_default_skin: 2.0 at phi = 0.3, 1.4 at 0.45), which bench_edmd prints.
points=("500 0.3 1.2e6" "500 0.45 1.94e6" "32000 0.3 7.4e5" "32000 0.45 1.18e6")
printf "%6s %5s %5s %14s %12s %7s %10s %9s\n" N phi skin collisions/s target ratio neighbours rebuilds
for point in "${points[@]}"; do
  read -r n phi target <<<"$point"
  best=0 line=""
  for ((r = 0; r < repeats; r++)); do
    out=$(${pin[@]+"${pin[@]}"} "$bench" "$n" "$phi" "$collisions" default)
    rate=$(awk '{print $6}' <<<"$out")
    if awk -v a="$rate" -v b="$best" 'BEGIN { exit !(a > b) }'; then best=$rate line=$out; fi
  done
  read -r _ _ skin _ _ _ neighbours rebuilds _ <<<"$line"
  awk -v n="$n" -v phi="$phi" -v skin="$skin" -v rate="$best" -v target="$target" -v nb="$neighbours" -v rb="$rebuilds" \
    'BEGIN { printf "%6d %5.2f %5.1f %14.4g %12.4g %7.2f %10.1f %9.3f\n", n, phi, skin, rate, target, rate / target, nb, rb }'
done
