# shellcheck shell=bash disable=SC2034  # pin is read by the scripts that source this file
# Sourced by the bench scripts: sets the array `pin` to the command prefix that runs a
# program on one core, PIN_CPU (default: the first core this shell may run on; set it
# empty for no pinning, or where taskset is missing, pin is empty).
pin=()
if command -v taskset >/dev/null 2>&1; then
  if [[ -z ${PIN_CPU+set} ]]; then
    PIN_CPU=$(taskset -cp $$ | sed -e 's/.*: *//' -e 's/[,-].*//')
  fi
  if [[ -n $PIN_CPU ]]; then pin=(taskset -c "$PIN_CPU"); fi
fi
