# shellcheck shell=bash
# Sourced by the bench scripts: median X... prints the median of its numbers (the mean of
# the middle two for an even count), for the paired ratios of alternating runs; larger X
# Y the larger of two, for the best of the runs.
median() {
  printf "%s\n" "$@" | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}
larger() { awk -v a="$1" -v b="$2" 'BEGIN { print (b + 0 > a + 0) ? b : a }'; }
