#include "enskog/hard/hard_sphere_engine.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "enskog/core/error.hpp"
#include "enskog/hard/collision_rule.hpp"
#include "enskog/hard/simd.hpp"

namespace enskog {

namespace {

// Spreads the low 10 bits of v to every third bit (for a 30-bit Morton key).
std::uint32_t spread_bits(std::uint32_t v) {
  v &= 0x3FFU;
  v = (v | (v << 16U)) & 0x030000FFU;
  v = (v | (v << 8U)) & 0x0300F00FU;
  v = (v | (v << 4U)) & 0x030C30C3U;
  v = (v | (v << 2U)) & 0x09249249U;
  return v;
}

// Sorts the particle store along a Morton curve over cells of about one diameter, so
// that spheres near in space are near in memory (the events touch a particle's
// neighbours at random otherwise).
void sort_by_position(System& system) {
  const double length = system.box.length();
  const int m = std::clamp(static_cast<int>(length / std::max(system.diameter, 1e-12)), 1, 1024);
  const double per_cell = m / length;
  const auto& p = system.particles;
  std::vector<std::uint64_t> keyed(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto coord = [&](double u) {
      const double folded = u - length * std::floor(u / length);
      return static_cast<std::uint32_t>(std::clamp(static_cast<int>(folded * per_cell), 0, m - 1));
    };
    const std::uint64_t key =
        spread_bits(coord(p.x[i])) | (spread_bits(coord(p.y[i])) << 1U) | (spread_bits(coord(p.z[i])) << 2U);
    keyed[i] = (key << 32U) | i;
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::uint32_t> order(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) order[k] = static_cast<std::uint32_t>(keyed[k] & 0xFFFFFFFFU);
  reorder_particles(system.particles, order);
}

}  // namespace

HardSphereEngine::HardSphereEngine(System& system, const HardEngineSettings& settings)
    : system_(system),
      settings_(settings),
      length_(system.box.length()),
      inv_length_(1.0 / system.box.length()),
      diameter0_(system.diameter),
      growth_(settings.growth_rate),
      list_radius2_(std::pow(std::max(system.diameter, settings.list_diameter) + settings.skin, 2)),
      half_skin2_(0.25 * settings.skin * settings.skin),
      now_(system.time),
      t0_(system.time),
      n_(system.size()) {
  const std::size_t n = n_;
  const double list_diameter = std::max(system.diameter, settings.list_diameter);
  if (!(settings.skin > 0.0) || length_ < 2.0 * (list_diameter + settings.skin)) {
    throw Error("run.skin", fmt::format("{}", settings.skin),
                fmt::format("must be > 0 with d + skin <= L/2 = {}", 0.5 * length_));
  }
  if (settings.sort_by_position) sort_by_position(system);
  const auto& p = system.particles;
  // One more body, never reached (NaN position, at rest): the padding of a pack of neighbours.
  bodies_.resize(n + 1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  bodies_[n] = Body{nan, nan, nan, nan, 0.0, 0.0, 0.0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    bodies_[i] = Body{p.x[i], p.y[i], p.z[i], now_, p.vx[i], p.vy[i], p.vz[i], 0, 0};
    kinetic_ += 0.5 * system.mass * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]);
  }
  calendar_.reset(n);
  mark_.assign(n, 0);
  prefetching_ = n >= prefetch_from;
  // List room: the expected neighbour count (the list sphere at the mean density, plus
  // half again for fluctuations) and a pack of padding; lists grow when one fills.
  {
    const double volume = 4.0 / 3.0 * 3.14159265358979 * std::pow(list_diameter + settings.skin, 3);
    const double expected = volume * static_cast<double>(n) / system.box.volume();
    const auto room = static_cast<std::uint32_t>(1.5 * expected) + simd::width;
    if (n <= std::numeric_limits<std::uint16_t>::max() && !settings.wide_lists) {  // entry n is the padding
      lists_ = NeighborLists<std::uint16_t>(n, room, simd::width);
    } else {
      lists_ = NeighborLists<std::uint32_t>(n, room, simd::width);
    }
  }
  centres_.resize(n);
  if (system.box.sheared()) {
    if (growth_ != 0.0) throw Error("hard-sphere engine: a growing diameter cannot be combined with shear");
    rate_ = system.box.shear_rate();
    jump_ = system.box.shear_velocity_jump();
    offset0_ = system.box.shear_offset();
    shear_t0_ = now_;
    shear_margin_ = settings.shear_margin > 0.0 ? settings.shear_margin : settings.skin;
    next_shear_rebuild_ = now_ + shear_margin_ / std::abs(jump_);
    if (length_ < 2.0 * (list_diameter + settings.skin + shear_margin_)) {
      throw Error("run.skin", fmt::format("{}", settings.skin),
                  fmt::format("must leave d + skin + shear margin ({}) <= L/2 = {} in a sheared box", shear_margin_,
                              0.5 * length_));
    }
  }
  reach_ = settings.cell_reach;
  if (reach_ < 1 || reach_ > most_cell_reach) {
    throw Error(fmt::format("hard-sphere engine: cell reach {} must be 1 to {}", reach_, most_cell_reach));
  }
  cells_per_side_ = static_cast<int>(std::floor(length_ * reach_ / (list_diameter + settings.skin)));
  if (cells_per_side_ < 2 * reach_ + 1) cells_per_side_ = 1;  // the stencil would visit cells twice
  // Through a sliding boundary the scan covers 2 (d + skin + margin) along x at any offset.
  if (jump_ != 0.0 && cells_per_side_ > 1 &&
      std::floor(2.0 * (list_diameter + settings.skin + shear_margin_) / (length_ / cells_per_side_)) + 2 >
          cells_per_side_) {
    cells_per_side_ = 1;
  }
  cell_size_ = length_ / cells_per_side_;
  const auto cells = static_cast<std::size_t>(cells_per_side_) * cells_per_side_ * cells_per_side_;
  // Room for twice the mean occupancy, a whole number of packs (grown if a cell fills).
  cell_capacity_ = std::max<std::uint32_t>(8, static_cast<std::uint32_t>(2 * n / cells + 7) & ~3U);
  cell_count_.assign(cells, 0);
  cell_packs_.assign(cells * cell_capacity_ / 4, CentrePack{});
  // The scan works out centre differences in single precision: the shifted difference
  // (up to 1.5 L) rounded, the sum with a centre rounded, and r^2 and the radius rounded;
  // each is at most L 2^-23 in distance, and 8 L 2^-23 more radius covers them all.
  scan_radius2_ = std::pow(std::sqrt(list_radius2_) + 8.0 * length_ * std::ldexp(1.0, -23), 2);
  shear_band_ = std::sqrt(scan_radius2_);
  build_all_lists();
  if (jump_ != 0.0) recount_peculiar();
  last_event_time_ = now_;
  collapse_check_time_ = now_;
  for (std::uint32_t i = 0; i < n; ++i) predict(i);
  calendar_.set_all(n, [&](std::size_t i) { return calendar_.time(i); });  // buckets sized from the events
}

void HardSphereEngine::collide_pair(std::uint32_t i, std::uint32_t j) {
  Body& a = bodies_[i];
  Body& b = bodies_[j];
  move_to_now(a);
  move_to_now(b);
  integrate_kinetic_to_now();
  double periods = 0.0;  // of b's nearest image from a, through a sliding boundary
  const Vec3 r_ij = separation(a, b, periods) * -1.0;
  const double image_vx = periods * jump_;
  Vec3 va{a.vx, a.vy, a.vz};
  Vec3 vb{b.vx - image_vx, b.vy, b.vz};
  if (jump_ != 0.0) {
    add_peculiar(a, -1.0);
    add_peculiar(b, -1.0);
  }
  const CollisionOutcome out =
      collide(r_ij, va, vb, system_.mass, settings_.restitution, settings_.elastic_below, growth_);
  a.vx = va.x;
  a.vy = va.y;
  a.vz = va.z;
  b.vx = vb.x + image_vx;
  b.vy = vb.y;
  b.vz = vb.z;
  ++a.count;
  ++b.count;
  if (jump_ != 0.0) {
    add_peculiar(a, 1.0);
    add_peculiar(b, 1.0);
  } else {
    kinetic_ += out.kinetic_change;
  }
  sums_.virial += out.virial;
  // dp_i = s r_ij, so r_ij (x) dp_i = (virial / r^2) r_ij (x) r_ij.
  sums_.stress.add_outer(out.virial / dot(r_ij, r_ij), r_ij.x, r_ij.y, r_ij.z);
  sums_.energy_lost -= out.kinetic_change;
  ++sums_.collisions;
  ++collisions_;
  if (++collapse_check_collisions_ >= 100 * n_) check_collapse();
}

void HardSphereEngine::check_collapse() {
  // 100 N collisions normally take tens of mean free times; inelastic collapse packs
  // them into a vanishing time. Compare with the time a thermal particle needs to
  // cross one diameter.
  const double elapsed = now_ - collapse_check_time_;
  const double thermal_speed = std::sqrt(2.0 * kinetic_ / (3.0 * static_cast<double>(n_) * system_.mass));
  if (elapsed * thermal_speed < 1e-6 * system_.diameter) {
    throw Error(
        fmt::format("inelastic collapse at t = {:.6g}: {} collisions in {:.3g} time units; raise contact.restitution, "
                    "or set contact.elastic_below (a normal speed below which collisions are elastic, e.g. {:.3g})",
                    now_, collapse_check_collisions_, elapsed, 1e-3 * thermal_speed));
  }
  collapse_check_collisions_ = 0;
  collapse_check_time_ = now_;
}

// Three events ahead, the particle's calendar slot; two ahead, whose slot the call before
// started loading, the lines of the particle and its partner (body, shell centre, list
// row); one ahead, whose rows were loaded the event before, the bodies of both lists.
void HardSphereEngine::prefetch_ahead() const {
  const auto partner_of = [&](std::size_t i) { return calendar_.payload(i).partner; };
  if (const std::size_t third = calendar_.probable(3); third < n_) calendar_.prefetch_slot(third);
  if (const std::size_t second = calendar_.probable(2); second < n_) {
    prefetch_own_data(static_cast<std::uint32_t>(second));
    if (const std::int32_t partner = partner_of(second); partner >= 0)
      prefetch_own_data(static_cast<std::uint32_t>(partner));
  }
  const std::size_t first = calendar_.probable(1);
  if (first >= n_) return;
  with_lists([&](const auto& lists) {
    const auto bodies_of = [&](std::uint32_t i) {
      const auto* row = lists.row(i);
      for (std::uint32_t k = 0; k < lists.count(i); ++k) __builtin_prefetch(&bodies_[row[k]]);
    };
    bodies_of(static_cast<std::uint32_t>(first));
    if (const std::int32_t partner = partner_of(first); partner >= 0) bodies_of(static_cast<std::uint32_t>(partner));
  });
}

bool HardSphereEngine::advance_to(double t, std::uint64_t collision_limit) {
  if (!(t >= now_)) throw Error(fmt::format("hard-sphere engine: cannot advance to t = {} before now ({})", t, now_));
  bool reached = true;
  for (;;) {
    const auto next = calendar_.upcoming();
    if (jump_ != 0.0 && next_shear_rebuild_ < t && next_shear_rebuild_ <= next.time) {
      now_ = next_shear_rebuild_;
      shear_rebuild();
      continue;
    }
    if (!(next.time < t)) break;
    if (collisions_ >= collision_limit) {
      t = now_;
      reached = false;
      break;
    }
    now_ = next.time;
    const auto i = static_cast<std::uint32_t>(next.particle);
    const Event ev = calendar_.payload(i);
    prefetch_own_data(i);
    if (ev.partner != shell_exit) prefetch_own_data(static_cast<std::uint32_t>(ev.partner));
    if (prefetching_) prefetch_ahead();
    if (ev.partner == shell_exit) {
      rebuild_list(i);
      predict(i);
    } else if (const auto j = static_cast<std::uint32_t>(ev.partner); bodies_[j].count != ev.partner_count) {
      ++stale_;
      predict(i);
    } else {
      collide_pair(i, j);
      predict_pair(i, j);
    }
    if (hook_ != nullptr) hook_(hook_context_, *this);
  }
  now_ = t;
  integrate_kinetic_to_now();
  sums_.duration += now_ - system_.time;
  // Everyone to time t, into the System (folded into the box there, not here: the
  // working copy stays within skin/2 of its shell centre).
  auto& p = system_.particles;
  double kinetic = 0.0;
  const double offset = jump_ != 0.0 ? shear_offset() : 0.0;
  for (std::size_t i = 0; i < n_; ++i) {
    Body& b = bodies_[i];
    move_to_now(b);
    const double periods = std::floor(b.y * inv_length_);
    p.y[i] = b.y - length_ * periods;
    const double x = b.x - periods * offset;
    p.x[i] = x - length_ * std::floor(x * inv_length_);
    p.z[i] = b.z - length_ * std::floor(b.z * inv_length_);
    p.vx[i] = b.vx - periods * jump_;
    p.vy[i] = b.vy;
    p.vz[i] = b.vz;
    kinetic += b.vx * b.vx + b.vy * b.vy + b.vz * b.vz;
  }
  // Drop the round-off of the running sums.
  if (jump_ != 0.0) {
    recount_peculiar();
    system_.box.set_shear_offset(offset);
  } else {
    kinetic_ = 0.5 * system_.mass * kinetic;
  }
  system_.time = t;
  system_.diameter = diameter();
  return reached;
}

void HardSphereEngine::reload_velocities() {
  const auto& p = system_.particles;
  double kinetic = 0.0;
  for (std::size_t i = 0; i < n_; ++i) {
    Body& b = bodies_[i];
    move_to_now(b);
    // The System's velocity is that of the particle folded into the box.
    b.vx = p.vx[i] + std::floor(b.y * inv_length_) * jump_;
    b.vy = p.vy[i];
    b.vz = p.vz[i];
    ++b.count;  // every pending event is stale now
    kinetic += b.vx * b.vx + b.vy * b.vy + b.vz * b.vz;
  }
  kinetic_ = 0.5 * system_.mass * kinetic;
  if (jump_ != 0.0) recount_peculiar();
  for (std::uint32_t i = 0; i < n_; ++i) predict(i);
}

void HardSphereEngine::scale_velocities(double s) {
  if (!(s > 0.0 && std::isfinite(s))) throw Error(fmt::format("hard-sphere engine: velocity scale {} must be > 0", s));
  if (jump_ != 0.0) throw Error("hard-sphere engine: velocities cannot be scaled in a sheared box");
  auto& p = system_.particles;
  if (growth_ != 0.0) {
    // Growing spheres: faster flights are not the same flights (the growth does not
    // scale), so every event is predicted again.
    for (std::size_t i = 0; i < n_; ++i) {
      p.vx[i] *= s;
      p.vy[i] *= s;
      p.vz[i] *= s;
    }
    reload_velocities();
    return;
  }
  for (std::size_t i = 0; i < n_; ++i) {
    Body& b = bodies_[i];
    move_to_now(b);
    b.vx *= s;
    b.vy *= s;
    b.vz *= s;
    p.vx[i] = b.vx;
    p.vy[i] = b.vy;
    p.vz[i] = b.vz;
  }
  kinetic_ *= s * s;
  const double inv = 1.0 / s;
  calendar_.set_all(n_, [&](std::size_t i) { return now_ + (calendar_.time(i) - now_) * inv; });
}

double HardSphereEngine::mean_neighbors() const {
  double sum = 0.0;
  with_lists([&](const auto& lists) {
    for (const auto c : lists.counts()) sum += c;
  });
  return bodies_.empty() ? 0.0 : sum / static_cast<double>(n_);
}

double HardSphereEngine::smallest_gap() const {
  double smallest = never;
  for (std::size_t i = 0; i < n_; ++i) {
    Body a = bodies_[i];
    move_to_now(a);
    for (std::size_t j = i + 1; j < n_; ++j) {
      Body b = bodies_[j];
      move_to_now(b);
      double periods = 0.0;
      const Vec3 d = separation(a, b, periods);
      smallest = std::min(smallest, std::sqrt(dot(d, d)) - diameter());
    }
  }
  return smallest;
}

void HardSphereEngine::save_state(CheckpointWriter& out) const {
  out.tag("hard_engine");
  out.put(now_);
  out.put(t0_);
  out.put(bodies_);
  std::vector<Event> events(n_);
  std::vector<double> event_times(n_);
  for (std::size_t i = 0; i < n_; ++i) {
    events[i] = calendar_.payload(i);
    event_times[i] = calendar_.time(i);
  }
  out.put(events);
  out.put(event_times);
  with_lists([&](const auto& lists) { lists.save(out); });
  out.put(centres_);
  out.put(cell_capacity_);
  out.put(cell_packs_);
  out.put(cell_count_);
  out.put(kinetic_);
  out.put(last_event_time_);
  out.put(sums_);
  out.put(collisions_);
  out.put(rebuilds_);
  out.put(stale_);
  out.put(collapse_check_collisions_);
  out.put(collapse_check_time_);
  for (const double v : {offset0_, shear_t0_, next_shear_rebuild_, wx_vy_, vy_vy_}) out.put(v);
  out.put(shear_rebuilds_);
}

void HardSphereEngine::restore_state(CheckpointReader& in) {
  in.expect_tag("hard_engine");
  in.get(now_);
  in.get(t0_);
  in.get_sized(bodies_, n_ + 1, "the hard-sphere bodies");
  std::vector<Event> events;
  in.get_sized(events, n_, "the pending events");
  std::vector<double> event_times;
  in.get_sized(event_times, n_, "the event times");
  for (const Event& e : events) {
    if (e.partner != shell_exit && (e.partner < 0 || static_cast<std::size_t>(e.partner) >= n_)) {
      in.fail("an event partner is out of range");
    }
  }
  calendar_.set_all(
      n_, [&](std::size_t i) { return event_times[i]; }, [&](std::size_t i) { return events[i]; });
  with_lists([&](auto& lists) { lists.restore(in, n_); });
  in.get_sized(centres_, n_, "the shell centres");
  const std::size_t cells = cell_count_.size();
  in.get(cell_capacity_);
  if (cell_capacity_ % 4 != 0) in.fail("the cell room is not a whole number of packs");
  in.get_sized(cell_packs_, cells * cell_capacity_ / 4, "the cell grid");
  in.get_sized(cell_count_, cells, "the cell grid");
  std::size_t filed = 0;
  for (const auto c : cell_count_) {
    if (c > cell_capacity_) in.fail("a cell count exceeds the cell room");
    filed += c;
  }
  // Every particle in the slot it names, and no other slot in use: the grid then holds
  // each particle once and nothing else.
  if (filed != n_) in.fail("the cell grid does not hold every particle once");
  for (std::uint32_t i = 0; i < n_; ++i) {
    const std::uint32_t cell = bodies_[i].cell, slot = centres_[i].slot;
    if (cell >= cells || slot >= cell_count_[cell] || pack_of(cell, slot).index[slot % 4] != i) {
      in.fail("a particle's cell slot does not hold it");
    }
  }
  in.get(kinetic_);
  in.get(last_event_time_);
  in.get(sums_);
  in.get(collisions_);
  in.get(rebuilds_);
  in.get(stale_);
  in.get(collapse_check_collisions_);
  in.get(collapse_check_time_);
  for (double* v : {&offset0_, &shear_t0_, &next_shear_rebuild_, &wx_vy_, &vy_vy_}) in.get(*v);
  in.get(shear_rebuilds_);
}

}  // namespace enskog
