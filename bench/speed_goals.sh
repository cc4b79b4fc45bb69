#!/usr/bin/env bash
# The project's speed targets in one command: runs the side-by-side benchmarks that
# measure them on this machine and prints each ratio against its target, with the CPU
# (lscpu model name), the date and the commit, as the performance table in
# docs/performance.md wants them.
#
#   random acceleration / rescaling   >= 0.8    N = 500 and 32 000    bench/drive_speed.sh
#   enskog run / the bare engine      >= 0.9    soft and hard         bench/run_overhead.sh
#   event engine / Smallenburg EDMD   >= 2      the four points       bench/edmd_vs_smallenburg.sh
#   two threads / one                 >= 1.8    N = 32 000, 256 000   bench/compare_lammps.sh
#   the quick ye2005 reproduction     <= 600 s  on two cores          enskog reproduce ye2005 --quick
#
# A target holds where both the best ratio and the median of the paired ratios hold it
# (the reproduction: its one wall time), compared with the three decimals the scripts
# print: 0.799 does not hold 0.8. Random acceleration / rescaling on two threads at
# N = 32 000 and compare_lammps.sh's enskog / LAMMPS on one core are shown without a
# target. Beside two threads / one come rows about the two CPUs, which that speed-up
# follows: a cache line's round trip between them (BM_CoreRoundTrip, just before and just
# after it: the VM may move the vCPUs in between), the slower one's one-thread rate over
# the faster one's (BM_Step/32000/1 pinned to each in turn) and what both give at once
# (that step on each CPU at the same time, the two rates added, over the faster's alone).
# A benchmark whose other code is missing (LAMMPS from `scripts/setup --bench`; a clone of
# github.com/FSmallenburg/EDMD in SMALLENBURG_EDMD) is skipped, and said so. The
# benchmarks' own output is kept in OUT.
# About 10 minutes on an AMD EPYC, 2 vCPUs, with the reproduction (QUICK=1, 2 minutes
# there).
#
# usage: [REPEATS=3] [SMALLENBURG_EDMD=clone] [QUICK=1] [OUT=dir] bench/speed_goals.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
enskog=${ENSKOG:-$root/build/release/enskog}
# shellcheck source=median.sh
source "$here/median.sh"
[[ -x $enskog ]] || { echo "build enskog first: cmake --preset release && cmake --build --preset release" >&2; exit 1; }
export REPEATS=${REPEATS:-3}
out=${OUT:-$(mktemp -d)}
mkdir -p "$out"

cpu=$(lscpu | sed -n 's/^Model name: *//p' | head -n 1)
# Two vCPUs that are one core's two hardware threads share its execution units, which
# bounds what a second thread can add.
threads_per_core=$(lscpu | sed -n 's/^Thread(s) per core: *//p' | head -n 1)
commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)
echo "CPU: $cpu ($(nproc) cores, ${threads_per_core:-?} threads per core); $(date -u '+%Y-%m-%d %H:%M UTC'); commit $commit; REPEATS=$REPEATS; output in $out"

rows=()  # target|case|best|median|limit|direction (min: at least, max: at most, none)
skipped=()

run_bench() {  # name, command...: runs it, keeps its output, echoes it as it comes
  local name=$1
  shift
  echo "== $name: $*"
  "$@" 2>&1 | tee "$out/$name.txt"
}

run_bench drive_speed "$here/drive_speed.sh" 500 32000
while read -r n _ _ ratio median _; do
  rows+=("random acceleration / rescaling|N = $n|$ratio|$median|0.8|min")
done < <(awk '$1 ~ /^[0-9]+$/' "$out/drive_speed.txt")
run_bench drive_speed_two_threads env THREADS=2 "$here/drive_speed.sh" 32000
while read -r n _ _ ratio median _; do
  rows+=("random acceleration / rescaling|N = $n, two threads|$ratio|$median|-|none")
done < <(awk '$1 ~ /^[0-9]+$/' "$out/drive_speed_two_threads.txt")

run_bench run_overhead "$here/run_overhead.sh"
while read -r model _ _ ratio median; do
  rows+=("enskog run / bare engine|$model|$ratio|$median|0.9|min")
done < <(awk '$1 == "soft" || $1 == "hard"' "$out/run_overhead.txt")

if [[ -n ${SMALLENBURG_EDMD:-} ]]; then
  run_bench edmd_vs_smallenburg "$here/edmd_vs_smallenburg.sh"
  while read -r n phi _ _ ratio median; do
    rows+=("event engine / Smallenburg|N = $n, phi = $phi|$ratio|$median|2|min")
  done < <(awk '$1 ~ /^[0-9]+$/' "$out/edmd_vs_smallenburg.txt")
else
  skipped+=("event engine / Smallenburg: set SMALLENBURG_EDMD to a clone of github.com/FSmallenburg/EDMD")
fi

# The row of the cores' round trips taken `when` (before or after two threads / one).
add_round_trip_row() {
  local when=$1
  local round_trips=()
  for ((k = 0; k < REPEATS; k++)); do
    round_trips+=("$("$root/build/release/bench/enskog_bench" --benchmark_filter=BM_CoreRoundTrip 2>/dev/null |
      awk '/^BM_CoreRoundTrip/ { print $2 }')")
  done
  echo "== core round trip (ns), $when two threads / one: ${round_trips[*]}"
  local best_trip
  best_trip=$(printf "%s\n" "${round_trips[@]}" | sort -g | head -n 1)
  rows+=("CPU 0 - CPU 1 round trip (ns)|$when two threads / one|$best_trip|$(median "${round_trips[@]}")|-|none")
}

# What two threads' speed-up follows on a VM: the cores' round trip (bench_machine.cpp),
# which can move between two placements within minutes, so taken on both sides of it.
add_round_trip_row before
if command -v lmp >/dev/null; then
  run_bench compare_lammps "$here/compare_lammps.sh" 32000 256000
  while read -r n _ _ ratio _ speedup median; do
    rows+=("enskog / LAMMPS, one core|N = $n|$ratio|-|-|none")
    rows+=("two threads / one|N = $n|$speedup|$median|1.8|min")
  done < <(awk '$1 ~ /^[0-9]+$/' "$out/compare_lammps.txt")
else
  skipped+=("two threads / one and enskog / LAMMPS: LAMMPS (lmp) not found; scripts/setup --bench installs it")
fi
add_round_trip_row after

# And whether the two CPUs are equally fast: one thread's step pinned to each in turn.
# Two threads split the work statically (the bits must not depend on timing), so a team
# moves at its slower CPU's pace.
if command -v taskset >/dev/null; then
  one_cpu_rate() {
    taskset -c "$1" "$root/build/release/bench/enskog_bench" --benchmark_filter='BM_Step/32000/1$' 2>/dev/null |
      awk '/^BM_Step/ { for (i = 1; i <= NF; i++) if ($i ~ /^items_per_second=/) { sub(/.*=/, "", $i); print $i } }' |
      sed -e 's/M\/s$/e6/' -e 's/G\/s$/e9/'
  }
  cpu_ratios=() fast=0 slow=0
  for ((k = 0; k < REPEATS; k++)); do
    a=$(one_cpu_rate 0) b=$(one_cpu_rate 1)
    cpu_ratios+=("$(awk -v a="$a" -v b="$b" 'BEGIN { printf "%.3f", (a < b ? a / b : b / a) }')")
    read -r slow fast < <(awk -v a="$a" -v b="$b" -v s="$slow" -v f="$fast" 'BEGIN {
      lo = a < b ? a : b; hi = a < b ? b : a; print (lo > s ? lo : s), (hi > f ? hi : f) }')
  done
  echo "== one thread on CPU 0 / CPU 1, slower / faster: ${cpu_ratios[*]}"
  rows+=("slower CPU / faster, one thread|N = 32000|$(awk -v s="$slow" -v f="$fast" 'BEGIN { printf "%.3f", s / f }')|$(median "${cpu_ratios[@]}")|-|none")
  # And what the two CPUs give together: the same step on both at once, one process
  # each, their rates added, over the faster CPU's alone. Two vCPUs that are one core's
  # two hardware threads share its units and give about 1.2, whatever lscpu in the VM
  # says; two threads / one does not get far beyond this ratio.
  together=()
  for ((k = 0; k < REPEATS; k++)); do
    one_cpu_rate 0 >"$out/cpu0_together.txt" &
    b=$(one_cpu_rate 1)
    wait
    a=$(<"$out/cpu0_together.txt")
    together+=("$(awk -v a="$a" -v b="$b" -v f="$fast" 'BEGIN { printf "%.3f", (a + b) / f }')")
  done
  echo "== one thread on CPU 0 and one on CPU 1 at once, their sum / the faster alone: ${together[*]}"
  rows+=("both CPUs at once / one alone|N = 32000, a thread each|$(printf "%s\n" "${together[@]}" | sort -g | tail -n 1)|$(median "${together[@]}")|-|none")
fi

if [[ ${QUICK:-0} == 1 ]]; then
  echo "== the quick reproduction: $enskog reproduce ye2005 --quick"
  start=$(date +%s.%N)
  "$enskog" reproduce ye2005 --quick --quiet --force --out "$out/ye2005-quick" >"$out/ye2005_quick.txt" 2>&1
  wall=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.0f", b - a }')
  echo "wall $wall s"
  rows+=("quick reproduction (s)|$(nproc) cores|$wall|-|600|max")
else
  skipped+=("the quick reproduction: QUICK=1 runs it")
fi

echo
echo "CPU: $cpu, ${threads_per_core:-?} threads per core; commit $commit"
printf "%-33s %-24s %6s %7s %6s  %s\n" target case best median limit holds
failed=0
for row in "${rows[@]}"; do
  IFS='|' read -r target case best median limit direction <<<"$row"
  verdict=$(awk -v b="$best" -v m="$median" -v l="$limit" -v d="$direction" 'BEGIN {
    if (d == "none") { print "-"; exit }
    ok = (d == "min") ? (b >= l) : (b <= l)
    if (m != "-") ok = ok && ((d == "min") ? (m >= l) : (m <= l))
    print ok ? "yes" : "NO" }')
  [[ $verdict == NO ]] && failed=$((failed + 1))
  printf "%-33s %-24s %6s %7s %6s  %s\n" "$target" "$case" "$best" "$median" "$limit" "$verdict"
done
for s in "${skipped[@]}"; do echo "skipped: $s"; done
echo "$failed of the measured targets not held"
