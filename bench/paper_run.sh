# shellcheck shell=bash disable=SC2034,SC2154  # sets neq, nprod; reads enskog, root, pin
# Sourced by the bench scripts that time `enskog run` on the paper's system
# (examples/paper_dense_inelastic.toml: phi = 0.54, e = 0.9, K = 7e4, dt = 1e-4, T = 1,
# rescaling, FCC start). Uses $enskog, $root and, where set, the array pin (pin_cpu.sh).

# paper_run_rate DIR [--set key=value ...]: one run with its output in DIR, without the
# velocity histograms and g(r) (the benchmarks time the engine and the sampling of y);
# prints its particle-steps/s (summary.json).
paper_run_rate() {
  local dir=$1
  shift
  ${pin[@]+"${pin[@]}"} "$enskog" run "$root/examples/paper_dense_inelastic.toml" --out "$dir" --force --quiet \
    --set measure.histogram_times=[] --set measure.rdf_every=0 "$@" >/dev/null
  python3 -c "import json, sys; print(json.load(open(sys.argv[1]))['performance']['particle_steps_per_second'])" \
    "$dir/summary.json"
}

# paper_run_lengths N: sets neq and nprod, the equilibration and timed steps at N. Timed
# after the FCC start has melted (the number of contacts saturates by t = 0.3, 3000
# steps, at every N; y by t = 1), and a few seconds a run at each size.
paper_run_lengths() {
  if (($1 <= 4000)); then
    neq=20000 nprod=100000
  elif (($1 <= 32000)); then
    neq=5000 nprod=5000
  else
    neq=5000 nprod=1000
  fi
}
