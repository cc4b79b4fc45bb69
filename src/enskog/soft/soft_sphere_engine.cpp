#include "enskog/soft/soft_sphere_engine.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <optional>

#include "enskog/core/parallel.hpp"
#include "enskog/core/vector_kernels.hpp"

namespace enskog {

namespace {

// The per-particle loops as plain functions over restrict pointers with scalar
// arguments: inside a closure capturing by reference the compiler must assume that
// every store may alias a captured double, and the loops would not vectorise.
struct VelocityArrays {
  double* __restrict vx;
  double* __restrict vy;
  double* __restrict vz;
};
struct ForceArrays {
  double* __restrict fx;
  double* __restrict fy;
  double* __restrict fz;
};

// A driver's kicks scale dv - mean (VelocityKicks).
struct KickArrays {
  const std::int32_t* __restrict dvx;
  const std::int32_t* __restrict dvy;
  const std::int32_t* __restrict dvz;
  double scale, mean_x, mean_y, mean_z;
};

KickArrays kick_arrays(const VelocityKicks& k) {
  return {k.dvx.data(), k.dvy.data(), k.dvz.data(), k.scale, k.mean_x, k.mean_y, k.mean_z};
}

// Scalars of a drift: v = s (v + hp F) + kicks + h F, x += dt v.
struct DriftStep {
  double hp, scale, h, dt;
};

// v = s (v + hp F) + scale dv - mean + h F;  x += dt v (a driver's kicks, only where Kicked)
// over [begin, end), whose length must be a multiple of drift_lanes in the vector loop.
// Returns the largest squared distance of a particle from its position at the last list
// build. Where Kicked, *work gets the sum of v . (dv - mean) with v before the kicks (for
// the driver's energy account), in drift_lanes partial sums added in a fixed order.
inline constexpr std::size_t drift_lanes = 8;

template <bool Kicked, bool ZeroForces, bool Vector>
[[gnu::always_inline]] inline double kick_drift_loop(std::size_t begin, std::size_t end, VelocityArrays v,
                                                     ForceArrays f, KickArrays kick, double* __restrict x,
                                                     double* __restrict y, double* __restrict z,
                                                     const double* __restrict x0, const double* __restrict y0,
                                                     const double* __restrict z0, DriftStep step, double& dot) {
  double* __restrict vx = v.vx;
  double* __restrict vy = v.vy;
  double* __restrict vz = v.vz;
  double* __restrict fx = f.fx;
  double* __restrict fy = f.fy;
  double* __restrict fz = f.fz;
  const std::int32_t* __restrict dvx = kick.dvx;
  const std::int32_t* __restrict dvy = kick.dvy;
  const std::int32_t* __restrict dvz = kick.dvz;
  const auto body = [&](std::size_t i, double& moved2, double& sum) {
    double vxi = vx[i] + step.hp * fx[i];
    double vyi = vy[i] + step.hp * fy[i];
    double vzi = vz[i] + step.hp * fz[i];
    if constexpr (!Kicked) {  // a driver gives kicks or a factor, never both: kicked, s = 1
      vxi *= step.scale;
      vyi *= step.scale;
      vzi *= step.scale;
    } else {
      const double kx = kick.scale * dvx[i] - kick.mean_x;
      const double ky = kick.scale * dvy[i] - kick.mean_y;
      const double kz = kick.scale * dvz[i] - kick.mean_z;
      sum += vxi * kx + vyi * ky + vzi * kz;
      vxi += kx;
      vyi += ky;
      vzi += kz;
    }
    vxi += step.h * fx[i];
    vyi += step.h * fy[i];
    vzi += step.h * fz[i];
    if constexpr (ZeroForces) {  // read for the last time: zeroed for the pair loop (drift_zeroes_forces)
      fx[i] = 0.0;
      fy[i] = 0.0;
      fz[i] = 0.0;
    }
    vx[i] = vxi;
    vy[i] = vyi;
    vz[i] = vzi;
    const double xi = x[i] + step.dt * vxi;
    const double yi = y[i] + step.dt * vyi;
    const double zi = z[i] + step.dt * vzi;
    x[i] = xi;
    y[i] = yi;
    z[i] = zi;
    const double dx = xi - x0[i];
    const double dy = yi - y0[i];
    const double dz = zi - z0[i];
    moved2 = std::max(moved2, dx * dx + dy * dy + dz * dz);
  };
  double moved2 = 0.0;
  double sum = 0.0;
  if constexpr (Vector) {
    // Eight lanes in every build: the sum of each lane, and their final tree, are the
    // same at AVX2's width and AVX-512's. simdlen is a request, which GCC 12 keeps (the
    // unit test compares the builds); eight explicit partial sums cost 10 % of a
    // random-acceleration step.
#pragma omp simd simdlen(8) reduction(max : moved2) reduction(+ : sum)
    for (std::size_t i = begin; i < end; ++i) body(i, moved2, sum);
  } else {
    for (std::size_t i = begin; i < end; ++i) body(i, moved2, sum);
  }
  dot += sum;
  return moved2;
}

// The drift of [begin, end): whole rounds of drift_lanes particles in the vector loop,
// the rest in order after them.
template <bool Kicked, bool ZeroForces>
[[gnu::always_inline]] inline double kick_drift_range(std::size_t begin, std::size_t end, VelocityArrays v,
                                                      ForceArrays f, KickArrays kick, double* x, double* y, double* z,
                                                      const double* x0, const double* y0, const double* z0,
                                                      DriftStep step, double* work) {
  const std::size_t split = begin + (end - begin) / drift_lanes * drift_lanes;
  double dot = 0.0;
  const double vector_moved2 =
      kick_drift_loop<Kicked, ZeroForces, true>(begin, split, v, f, kick, x, y, z, x0, y0, z0, step, dot);
  const double tail_moved2 =
      kick_drift_loop<Kicked, ZeroForces, false>(split, end, v, f, kick, x, y, z, x0, y0, z0, step, dot);
  if constexpr (Kicked) *work = dot;
  return std::max(vector_moved2, tail_moved2);
}

template <bool Kicked, bool ZeroForces>
[[gnu::noinline]] double kick_drift_baseline(std::size_t begin, std::size_t end, VelocityArrays v, ForceArrays f,
                                             KickArrays kick, double* x, double* y, double* z, const double* x0,
                                             const double* y0, const double* z0, DriftStep step, double* work) {
  return kick_drift_range<Kicked, ZeroForces>(begin, end, v, f, kick, x, y, z, x0, y0, z0, step, work);
}

#if ENSKOG_AVX512_KERNELS
// Eight doubles a round fill two 256-bit vectors: AVX-512 gains its 32 registers here,
// not its width, for both AVX-512 choices.
template <bool Kicked, bool ZeroForces>
[[gnu::noinline]] ENSKOG_AVX512_256_KERNEL double kick_drift_avx512(std::size_t begin, std::size_t end,
                                                                    VelocityArrays v, ForceArrays f, KickArrays kick,
                                                                    double* x, double* y, double* z, const double* x0,
                                                                    const double* y0, const double* z0, DriftStep step,
                                                                    double* work) {
  return kick_drift_range<Kicked, ZeroForces>(begin, end, v, f, kick, x, y, z, x0, y0, z0, step, work);
}
#endif

template <bool Kicked, bool ZeroForces>
double kick_drift(std::size_t begin, std::size_t end, VelocityArrays v, ForceArrays f, KickArrays kick, double* x,
                  double* y, double* z, const double* x0, const double* y0, const double* z0, DriftStep step,
                  double* work) {
#if ENSKOG_AVX512_KERNELS
  // Not the plain drift: its 512-bit build, a pure stream through memory, made two threads
  // at N = 32 000 12 % slower (AMD EPYC, Zen 5).
  if (Kicked && vector_kernels() != VectorKernels::baseline)
    return kick_drift_avx512<Kicked, ZeroForces>(begin, end, v, f, kick, x, y, z, x0, y0, z0, step, work);
#endif
  return kick_drift_baseline<Kicked, ZeroForces>(begin, end, v, f, kick, x, y, z, x0, y0, z0, step, work);
}

// v = s (v + h F) + scale dv - mean; returns the sum of v . (dv - mean) with v before the kicks.
[[gnu::noinline]] double kick_scale_kick(std::size_t begin, std::size_t end, VelocityArrays v, ForceArrays f,
                                         KickArrays kick, double h, double scale) {
  double dot = 0.0;
#pragma omp simd reduction(+ : dot)
  for (std::size_t i = begin; i < end; ++i) {
    const double vxi = (v.vx[i] + h * f.fx[i]) * scale;
    const double vyi = (v.vy[i] + h * f.fy[i]) * scale;
    const double vzi = (v.vz[i] + h * f.fz[i]) * scale;
    const double kx = kick.scale * kick.dvx[i] - kick.mean_x;
    const double ky = kick.scale * kick.dvy[i] - kick.mean_y;
    const double kz = kick.scale * kick.dvz[i] - kick.mean_z;
    dot += vxi * kx + vyi * ky + vzi * kz;
    v.vx[i] = vxi + kx;
    v.vy[i] = vyi + ky;
    v.vz[i] = vzi + kz;
  }
  return dot;
}

// v = s (v + h F).
[[gnu::noinline]] void kick_scale(std::size_t begin, std::size_t end, VelocityArrays v, ForceArrays f, double h,
                                  double scale) {
  for (std::size_t i = begin; i < end; ++i) {
    v.vx[i] = (v.vx[i] + h * f.fx[i]) * scale;
    v.vy[i] = (v.vy[i] + h * f.fy[i]) * scale;
    v.vz[i] = (v.vz[i] + h * f.fz[i]) * scale;
  }
}

}  // namespace

SoftSphereEngine::SoftSphereEngine(System& system, const NormalContactLaw& law, const SoftEngineSettings& settings,
                                   Driver& driver)
    : system_(system),
      law_(law),
      settings_(settings),
      driver_(driver),
      neighbors_(law.range(), settings.skin, settings.sort_by_cell, settings.threads),
      forces_(settings.threads),
      chunks_(std::max(settings.threads, 1)),
      chunk_moved2_(static_cast<std::size_t>(chunks_), 0.0),
      chunk_work_(chunk_moved2_.size(), 0.0),
      drift_zeroes_forces_(  // the largest chunk's particles
          (system.particles.size() + static_cast<std::size_t>(chunks_) - 1) / static_cast<std::size_t>(chunks_) <=
          settings.drift_zeroes_forces_up_to) {
  vector_kernels();  // ENSKOG_SIMD is read (and a bad value thrown) here, not inside a threaded loop
  neighbors_.build(system_);
  compute_forces(true, false);
}

void SoftSphereEngine::advance(std::uint64_t k) {
  // Only the last step's pair sums are seen (by the observers): the others skip the
  // stress tensors.
  for (std::uint64_t n = 0; n < k;) {
    if (team_usable()) {
      TeamStop stop = TeamStop::finished;
      n += team_steps(k - n, stop);
      if (stop == TeamStop::finished || stop == TeamStop::unstable) break;
      if (stop == TeamStop::driver) continue;  // the driver acts on synchronised velocities
      // The team stopped after the drift of a step that needs a list build: the rest of
      // that step here, where the build has the threads to itself.
      ++n;
      if (after_drift(n == k)) break;
    } else {
      half_kick_and_drift();
      ++n;
      if (after_drift(n == k)) break;
    }
  }
  synchronize();
}

bool SoftSphereEngine::team_usable() const {
#ifdef _OPENMP
  // Threads that spin need a core each; a driver that acts on synchronised velocities
  // needs the threads for its pass, and so do sheared runs, whose drivers always do.
  // Asked every step on the ordinary path: omp_get_num_procs is a system call, so last.
  if (!settings_.team || chunks_ <= 1 || !driver_folds_ || system_.box.sheared()) return false;
  return !settings_.team_needs_a_core_each || chunks_ <= omp_get_num_procs();
#else
  return false;
#endif
}

bool SoftSphereEngine::after_drift(bool with_stress) {
  update_neighbors_if_needed();
  compute_forces(with_stress, drift_zeroes_forces_);
  return end_step();
}

bool SoftSphereEngine::end_step() {
  measure_half_kicked_energy();
  drive();
  system_.time += settings_.dt;
  ++steps_;
  // Each step's overlap and kinetic energy are at hand from the pair loop: checking them
  // costs two comparisons a step.
  if (pair_sums_.max_overlap > settings_.max_overlap || !std::isfinite(kinetic_energy_)) {
    instability_ = {true, system_.time, pair_sums_.max_overlap, !std::isfinite(kinetic_energy_)};
    return true;
  }
  return false;
}

std::uint64_t SoftSphereEngine::team_steps(std::uint64_t k, TeamStop& stop) {
  // The steps of one list's life in one parallel region: the threads meet at spin
  // barriers, three a step, in place of starting two regions (a fork and a join each) and
  // one libgomp barrier. The chunks, and so every bit of the result, are those of the
  // ordinary path; thread 0 does what that path does between its regions.
  const double kick = 0.5 * settings_.dt / system_.mass;
  std::uint64_t done = 0;
  bool go_on = true;  // thread 0's word, read by the others once they have awaited its arrival
  stop = TeamStop::list_build;
  std::exception_ptr failure;
  std::optional<SpinBarrier> barrier;
  prepare_drift();
  forces_.prepare(system_, neighbors_, law_, kick, k == 1, drift_zeroes_forces_);
  // A driver's next kicks drawn by the threads whose drift adds them, beside the deferred
  // forces: drawn by thread 0 alone at the end of the step, they were written into lines
  // the other core's drift had read (at N = 32 000, a serial 15 us became 37 us).
  const std::size_t kick_parts = driver_.plan_kick_parts(system_.size(), chunks_);
#pragma omp parallel num_threads(chunks_)
  {
    const auto [team, me] = team_place();
#pragma omp single
    barrier.emplace(team);
    for (;;) {
      for (int c = me; c < chunks_; c += team) drift_chunk(c);
      barrier->wait(me);
      double farthest2 = 0.0;
      if (rebuild_due(farthest2)) break;  // the same answer on every thread
      const std::size_t bands = neighbors_.bands_in_reach(std::sqrt(farthest2), system_.box);
      for (int c = me; c < chunks_; c += team) forces_.pairs(c, bands);
      // A block's deferred forces come from the earlier blocks: with a thread a block,
      // each waits for the threads before it only.
      barrier->arrive(me);
      barrier->await(0, team == chunks_ ? me : team, me, barrier->arrivals(me));
      for (int c = me; c < chunks_; c += team) forces_.deferred(c);
      for (auto part = static_cast<std::size_t>(me); part < kick_parts; part += static_cast<std::size_t>(team)) {
        driver_.draw_kick_part(part);  // the last drift has added the kicks before
      }
      // Thread 0 ends the step once all have arrived, and the others go on when it has.
      if (me != 0) {
        barrier->arrive(me);
        barrier->await(0, 1, me, barrier->arrivals(me));
      } else {
        barrier->await(1, team, 0, barrier->arrivals(0) + 1);
        try {
          finish_drift();
          pair_sums_ = forces_.sum();
          const bool unstable = end_step();
          ++done;
          stop = unstable         ? TeamStop::unstable
                 : !driver_folds_ ? TeamStop::driver
                 : done == k      ? TeamStop::finished
                                  : TeamStop::list_build;
          go_on = stop == TeamStop::list_build;
          if (go_on) {
            prepare_drift();
            forces_.prepare(system_, neighbors_, law_, kick, done + 1 == k, drift_zeroes_forces_);
          }
        } catch (...) {
          failure = std::current_exception();
          go_on = false;
        }
        barrier->arrive(0);
      }
      if (!go_on) break;
    }
  }
  if (failure) std::rethrow_exception(failure);
  // Left at the list check: the step is the caller's to finish. (The driver then hears of
  // its kicks after the pair loop rather than before the build; it reads no force.)
  if (go_on) finish_drift();
  return done;
}

void SoftSphereEngine::half_kick_and_drift() {
  prepare_drift();
  for_each_chunk(system_.particles.size(), chunks_,
                 [&](std::size_t /*begin*/, std::size_t /*end*/, int k) { drift_chunk(k); });
  finish_drift();
}

void SoftSphereEngine::prepare_drift() {
  const double dt = settings_.dt;
  const double h = 0.5 * dt / system_.mass;
  // A pending second half kick and scale of the last step come first: v = s (v + hF).
  drift_hp_ = kick_pending_ ? h : 0.0;
  drift_scale_ = kick_pending_ ? pending_scale_ : 1.0;
  drift_kicks_ = pending_kicks_;
  // The largest displacement since the list was built says whether to rebuild it
  // (beyond skin/2) and, if not, which of its bands the pair loop must read. A sheared
  // box's offset moves with the positions; its change since the list was built counts
  // against the skin (VerletList::move_limit).
  system_.box.advance_shear(dt);
  drift_limit_ = neighbors_.move_limit(system_.box);
}

void SoftSphereEngine::drift_chunk(int chunk) {
  auto& p = system_.particles;
  const std::size_t begin = chunk_edge(p.size(), chunks_, chunk);
  const std::size_t end = chunk_edge(p.size(), chunks_, chunk + 1);
  const double h = 0.5 * settings_.dt / system_.mass;
  const VelocityArrays v{p.vx.data(), p.vy.data(), p.vz.data()};
  const ForceArrays f{p.fx.data(), p.fy.data(), p.fz.data()};
  const double* x0 = neighbors_.reference_x().data();
  const double* y0 = neighbors_.reference_y().data();
  const double* z0 = neighbors_.reference_z().data();
  const DriftStep step{drift_hp_, drift_scale_, h, settings_.dt};
  const auto c = static_cast<std::size_t>(chunk);
  const auto drift = [&]<bool Kicked, bool ZeroForces>() {
    // Without kicks they are not read.
    const KickArrays kick = Kicked ? kick_arrays(*drift_kicks_) : KickArrays{};
    return kick_drift<Kicked, ZeroForces>(begin, end, v, f, kick, p.x.data(), p.y.data(), p.z.data(), x0, y0, z0, step,
                                          Kicked ? &chunk_work_[c] : nullptr);
  };
  const bool kicked = drift_kicks_ != nullptr;
  chunk_moved2_[c] = drift_zeroes_forces_
                         ? (kicked ? drift.operator()<true, true>() : drift.operator()<false, true>())
                         : (kicked ? drift.operator()<true, false>() : drift.operator()<false, false>());
}

bool SoftSphereEngine::rebuild_due(double& farthest2) const {
  farthest2 = *std::max_element(chunk_moved2_.begin(), chunk_moved2_.end());
  return !(drift_limit_ > 0.0) || farthest2 > drift_limit_ * drift_limit_;
}

void SoftSphereEngine::finish_drift() {
  if (drift_kicks_ != nullptr) report_kick_work();
  pending_kicks_ = nullptr;
  kick_pending_ = false;
  pending_scale_ = 1.0;
  double farthest2 = 0.0;
  needs_rebuild_ = rebuild_due(farthest2);
  max_displacement_ = std::sqrt(farthest2);
}

void SoftSphereEngine::update_neighbors_if_needed() {
  if (!needs_rebuild_) return;
  neighbors_.build(system_);
  max_displacement_ = 0.0;
}

void SoftSphereEngine::compute_forces(bool with_stress, bool forces_zeroed) {
  const std::size_t bands = neighbors_.bands_in_reach(max_displacement_, system_.box);
  pair_sums_ =
      forces_.compute(system_, neighbors_, law_, 0.5 * settings_.dt / system_.mass, with_stress, bands, forces_zeroed);
}

void SoftSphereEngine::measure_half_kicked_energy() {
  // Summed by the pair loop while each particle's new force was at hand.
  kinetic_energy_ = 0.5 * system_.mass * pair_sums_.kicked_speed2;
  kick_pending_ = true;
}

void SoftSphereEngine::drive() {
  if (system_.box.sheared()) {
    // Drivers act on the peculiar velocities v - u(y).
    synchronize();
    const double peculiar = kinetic_energy(system_);
    add_streaming_velocity(system_, -1.0);
    driver_.apply(system_, settings_.dt, peculiar);
    add_streaming_velocity(system_, 1.0);
    return;
  }
  if (const auto scale = driver_.velocity_scale(system_.size(), kinetic_energy_)) {
    pending_scale_ = *scale;
    return;
  }
  if (const VelocityKicks* kicks = driver_.velocity_kicks(system_, settings_.dt, kinetic_energy_)) {
    pending_kicks_ = kicks;
    return;
  }
  synchronize();
  driver_.apply(system_, settings_.dt, kinetic_energy_);
  driver_folds_ = false;
}

void SoftSphereEngine::synchronize() {
  if (!kick_pending_) return;
  auto& p = system_.particles;
  const double h = 0.5 * settings_.dt / system_.mass;
  const double scale = pending_scale_;
  const VelocityArrays v{p.vx.data(), p.vy.data(), p.vz.data()};
  const ForceArrays f{p.fx.data(), p.fy.data(), p.fz.data()};
  if (pending_kicks_ != nullptr) {
    const KickArrays kick = kick_arrays(*pending_kicks_);
    for_each_chunk(p.size(), chunks_, [&](std::size_t begin, std::size_t end, int k) {
      chunk_work_[static_cast<std::size_t>(k)] = kick_scale_kick(begin, end, v, f, kick, h, scale);
    });
    report_kick_work();
  } else {
    for_each_chunk(p.size(), chunks_,
                   [&](std::size_t begin, std::size_t end, int /*k*/) { kick_scale(begin, end, v, f, h, scale); });
  }
  pending_kicks_ = nullptr;
  kick_pending_ = false;
  pending_scale_ = 1.0;
}

void SoftSphereEngine::report_kick_work() {
  double sum = 0.0;
  for (const double w : chunk_work_) sum += w;  // in chunk order: deterministic
  driver_.kicks_applied(system_, sum);
}

void SoftSphereEngine::save_state(CheckpointWriter& out) const {
  out.tag("soft_engine");
  neighbors_.save_state(out);
  out.put(pair_sums_);
  out.put(kinetic_energy_);
  out.put(needs_rebuild_);
  out.put(steps_);
}

void SoftSphereEngine::restore_state(CheckpointReader& in) {
  in.expect_tag("soft_engine");
  neighbors_.restore_state(in, system_.size(), system_.box);
  max_displacement_ = std::numeric_limits<double>::infinity();  // unknown until the next drift: every band
  in.get(pair_sums_);
  in.get(kinetic_energy_);
  in.get(needs_rebuild_);
  in.get(steps_);
  kick_pending_ = false;  // advance() always ends synchronised
  pending_scale_ = 1.0;
  pending_kicks_ = nullptr;
}

}  // namespace enskog
