#!/usr/bin/env bash
# What `enskog run` costs beyond its engine: the same system run with the default
# sampling and measurements against the bare engine's benchmark, side by side on one
# core, alternating.
#   soft: the paper's system (examples/paper_dense_inelastic.toml: N = 500, phi = 0.54,
#         e = 0.9, rescaling, 5e4 + 3.5e5 steps) against enskog_bench's BM_PaperRunSteps
#         (the same steps of the same trajectory, bit for bit, without observers);
#   hard: examples/hard_spheres.toml from an FCC start for 5000 time units (N = 500,
#         phi = 0.3, e = 1, no driver) against enskog_edmd_bench 500 0.3 5e6 2.0.
# Prints the best of REPEATS (default 3) runs of each, their ratio and the median of
# the paired ratios.
# usage: [REPEATS=3] [PIN_CPU=k] bench/run_overhead.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
build=${ENSKOG_BUILD:-$root/build/release}
for exe in enskog bench/enskog_bench bench/enskog_edmd_bench; do
  [[ -x $build/$exe ]] || { echo "build first: cmake --preset release && cmake --build --preset release" >&2; exit 1; }
done
# shellcheck source=pin_cpu.sh
source "$here/pin_cpu.sh"
# shellcheck source=median.sh
source "$here/median.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
field() { python3 -c "import json, sys; print(json.load(open(sys.argv[1]))['performance'][sys.argv[2]])" "$@"; }
soft_run() {
  ${pin[@]+"${pin[@]}"} "$build/enskog" run "$root/examples/paper_dense_inelastic.toml" --out "$work/soft" --force --quiet >/dev/null
  field "$work/soft/summary.json" particle_steps_per_second
}
soft_bare() {
  ${pin[@]+"${pin[@]}"} "$build/bench/enskog_bench" --benchmark_filter='BM_PaperRunSteps' --benchmark_format=json \
    | python3 -c "import json, sys; print(json.load(sys.stdin)['benchmarks'][0]['items_per_second'])"
}
hard_run() {
  ${pin[@]+"${pin[@]}"} "$build/enskog" run "$root/examples/hard_spheres.toml" --out "$work/hard" --force --quiet \
    --set 'system.init="fcc"' --set run.time=5000 >/dev/null
  field "$work/hard/summary.json" collisions_per_second
}
hard_bare() { ${pin[@]+"${pin[@]}"} "$build/bench/enskog_edmd_bench" 500 0.3 5e6 2.0 | awk '{print $6}'; }
printf "%5s %14s %14s %7s %13s\n" model "enskog run" "bare engine" ratio median_ratio
for model in soft hard; do
  best_run=0 best_bare=0 ratios=()
  for ((k = 0; k < ${REPEATS:-3}; k++)); do
    r=$("${model}_run")
    b=$("${model}_bare")
    ratios+=("$(awk -v r="$r" -v b="$b" 'BEGIN { print r / b }')")
    best_run=$(larger "$best_run" "$r")
    best_bare=$(larger "$best_bare" "$b")
  done
  median=$(median "${ratios[@]}")
  printf "%5s %14.4g %14.4g %7.3f %13.3f\n" "$model" "$best_run" "$best_bare" \
    "$(awk -v r="$best_run" -v b="$best_bare" 'BEGIN { print r / b }')" "$median"
done
