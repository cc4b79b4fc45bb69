#!/usr/bin/env bash
# The step loops make no system call: `enskog run` is counted under strace at two run
# lengths, and the longer run may make at most LIMIT system calls per extra step (or per
# extra unit of time of a hard-sphere run). A system call costs about 1 us on a VM with
# the Meltdown mitigation, as much as a step of 500 soft spheres, and no timed benchmark
# sees a cost that both sides of its ratio pay. Exits 77 (skipped) where strace is not
# installed (scripts/setup --test installs it) or cannot trace.
# usage: check_step_system_calls.sh ENSKOG CONFIG KEY SHORT LONG LIMIT [--set key=value ...]
#   KEY: run.steps (soft) or run.time (hard); SHORT, LONG: its two values
set -euo pipefail
enskog=$1 config=$2 key=$3 short=$4 long=$5 limit=$6
shift 6
command -v strace >/dev/null || { echo "skipped: strace is not installed (scripts/setup --test)"; exit 77; }
strace -f -qq -o /dev/null true 2>/dev/null || { echo "skipped: strace cannot trace here"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

extra=("$@")

# All system calls of one run of length $1, its threads' included (strace -c's total);
# checkpoints only at the end, so that none depends on the wall time. A failed run fails.
calls() {
  if ! strace -f -qq -c -o "$work/count.txt" "$enskog" run "$config" --out "$work/out" --force --quiet \
    --set run.checkpoint_seconds=0 --set "$key=$1" ${extra[@]+"${extra[@]}"} >"$work/log.txt" 2>&1; then
    cat "$work/log.txt"
    echo "FAIL: the run with $key = $1 failed"
    return 1
  fi
  awk '$NF == "total" { print $4 }' "$work/count.txt"
}
run_short=$(calls "$short") || { echo "$run_short"; exit 1; }
run_long=$(calls "$long") || { echo "$run_long"; exit 1; }
awk -v a="$run_short" -v b="$run_long" -v s="$short" -v l="$long" -v limit="$limit" -v key="$key" 'BEGIN {
  per = (b - a) / (l - s)
  printf "%s = %s: %d system calls; %s: %d; %.3g per extra unit of %s (limit %g)\n", key, s, a, l, b, per, key, limit
  if (!(a > 0 && b > 0)) { print "FAIL: strace counted nothing"; exit 1 }
  if (per > limit) {
    print "FAIL: the step loop makes system calls (strace -f -c on the longer run says which)"
    exit 1
  }
}'
