// Google Benchmark cases for the soft-sphere time step and the Verlet-list build on
// the paper's system (phi = 0.54, e = 0.9, K = 7e4, rescaling). The side-by-side
// comparison with LAMMPS is bench/compare_lammps.sh; these are for working on the
// kernels. Reported as particle-steps per second (items_per_second).
#include <benchmark/benchmark.h>

#include <chrono>

#include "enskog/app/run_simulation.hpp"
#include "enskog/config/run_config.hpp"
#include "enskog/core/error.hpp"
#include "enskog/drive/random_acceleration_driver.hpp"
#include "enskog/drive/rescale_driver.hpp"
#include "enskog/init/initial_state.hpp"
#include "enskog/soft/soft_sphere_engine.hpp"

namespace {

using namespace enskog;

System paper_system(std::size_t n) {
  System s = make_positions("fcc", n, 0.54, 2.0, 1);
  assign_maxwell_velocities(s, 1.0, 1);
  return s;
}

// The settings `enskog run` gives the paper's system: its skin at phi = 0.54.
SoftEngineSettings paper_settings(int threads = 1) {
  SoftEngineSettings settings;
  settings.skin = soft_default_skin(0.54);
  settings.threads = threads;
  return settings;
}

NormalContactLaw paper_law(const System& s) {
  ContactSettings c;
  c.restitution = 0.9;
  return make_contact_law(c, s.mass, s.diameter);
}

void BM_Step(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  System s = paper_system(n);
  RescaleDriver rescale(1.0);
  SoftSphereEngine engine(s, paper_law(s), paper_settings(static_cast<int>(state.range(1))), rescale);
  engine.advance(2000);  // leave the lattice before timing
  for (auto _ : state) engine.advance(100);
  state.SetItemsProcessed(state.iterations() * 100 * static_cast<std::int64_t>(n));
}
BENCHMARK(BM_Step)->Args({500, 1})->Args({32000, 1})->Args({32000, 2})->Unit(benchmark::kMillisecond);

// The steps `enskog run examples/paper_dense_inelastic.toml` makes (its equilibration,
// then its measured steps timed, in pieces of run.sample_every as the run samples), from
// the same start with the same settings, on one thread with no observer: the same
// trajectory bit for bit, so that bench/run_overhead.sh compares the two on the same
// work. BM_Step times whatever stretch after the first 2000 steps fits its minimum time,
// which on a faster CPU is a later, less crowded state.
void BM_PaperRunSteps(benchmark::State& state) {
  RunConfig config;
  try {
    config = load_run_config(ENSKOG_SOURCE_DIR "/examples/paper_dense_inelastic.toml");
  } catch (const Error& e) {
    state.SkipWithError(e.what());
    return;
  }
  if (config.drive.kind != "rescale" || config.run.threads != 1) {
    state.SkipWithError("examples/paper_dense_inelastic.toml no longer rescales on one thread");
    return;
  }
  const auto equilibration = static_cast<std::uint64_t>(config.run.equilibration_steps);
  const auto measured = static_cast<std::uint64_t>(config.run.steps);
  const auto every = static_cast<std::uint64_t>(config.run.sample_every);
  // In the run's pieces (other pieces would round differently and leave the trajectory).
  const auto advance = [&](SoftSphereEngine& engine, std::uint64_t from, std::uint64_t to) {
    for (std::uint64_t step = from; step < to;) {
      const std::uint64_t next = next_soft_stop(step, every, equilibration, to);
      engine.advance(next - step);
      step = next;
    }
  };
  std::size_t n = 0;
  for (auto _ : state) {
    System s = initial_system(config);
    n = s.size();
    RescaleDriver rescale(config.drive.temperature);
    SoftEngineSettings settings;
    settings.dt = config.run.dt;
    settings.skin = config.run.skin;
    settings.max_overlap = config.run.max_overlap * s.diameter;
    SoftSphereEngine engine(s, make_contact_law(config.contact, s.mass, s.diameter), settings, rescale);
    advance(engine, 0, equilibration);
    const auto start = std::chrono::steady_clock::now();
    advance(engine, equilibration, equilibration + measured);
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    if (engine.instability().found) state.SkipWithError("the paper's system went unstable");
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(measured * n));
}
BENCHMARK(BM_PaperRunSteps)->Iterations(1)->UseManualTime()->Unit(benchmark::kMillisecond);

// The amplitude the random-acceleration driver tunes to on the paper's system at N = 500
// (bench/drive_speed.sh's run: summary.json's driver amplitude, 108.55, with T = 0.997),
// fixed here so that the benchmarks time the kicks and not the tuning.
constexpr double tuned_amplitude = 108.55;

// The random-acceleration driver's draw of one step's kicks (random words, R u, their
// sums), amplitude fixed: what the driver adds to a step, apart from the kicked drift.
void BM_RandomAccelerationKicks(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const System s = paper_system(n);
  RandomAccelerationSettings settings;
  settings.amplitude = tuned_amplitude;
  RandomAccelerationDriver driver(settings);
  for (auto _ : state) benchmark::DoNotOptimize(driver.velocity_kicks(s, 1e-4, 1.0));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
}
BENCHMARK(BM_RandomAccelerationKicks)->Arg(500)->Arg(32000);

void BM_StepRandomAcceleration(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  System s = paper_system(n);
  RandomAccelerationSettings driven;
  driven.amplitude = tuned_amplitude;
  RandomAccelerationDriver driver(driven);
  SoftSphereEngine engine(s, paper_law(s), paper_settings(), driver);
  engine.advance(2000);
  for (auto _ : state) engine.advance(100);
  state.SetItemsProcessed(state.iterations() * 100 * static_cast<std::int64_t>(n));
}
BENCHMARK(BM_StepRandomAcceleration)->Arg(500)->Arg(32000)->Unit(benchmark::kMillisecond);

void BM_VerletBuild(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  System s = paper_system(n);
  {
    // Melted first: the FCC start has no pair within the list range.
    RescaleDriver rescale(1.0);
    SoftSphereEngine engine(s, paper_law(s), paper_settings(), rescale);
    engine.advance(2000);
  }
  VerletList list(2.0, paper_settings().skin, true, static_cast<int>(state.range(1)));
  for (auto _ : state) list.build(s);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
}
BENCHMARK(BM_VerletBuild)->Args({32000, 1})->Args({32000, 2})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
