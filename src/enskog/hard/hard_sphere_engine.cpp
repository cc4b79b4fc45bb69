#include "enskog/hard/hard_sphere_engine.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <cmath>

#include "enskog/core/error.hpp"
#include "enskog/hard/collision_rule.hpp"

namespace enskog {

namespace {

// Time until a particle at p from its shell centre, moving at v, is `radius2` away from
// it (p inside: exactly one positive root).
double shell_exit_time(const Vec3& p, const Vec3& v, double radius2) {
  const double a = dot(v, v);
  if (a <= 0.0) return never;
  const double b = dot(p, v);
  const double c = dot(p, p) - radius2;  // <= 0
  const double root = std::sqrt(std::max(0.0, b * b - a * c));
  return b >= 0.0 ? -c / (b + root) : (root - b) / a;
}

}  // namespace

HardSphereEngine::HardSphereEngine(System& system, const HardEngineSettings& settings)
    : system_(system),
      settings_(settings),
      length_(system.box.length()),
      inv_length_(1.0 / system.box.length()),
      diameter2_(system.diameter * system.diameter),
      list_radius2_((system.diameter + settings.skin) * (system.diameter + settings.skin)),
      half_skin2_(0.25 * settings.skin * settings.skin),
      now_(system.time) {
  const std::size_t n = system.size();
  if (!(settings.skin > 0.0) || length_ < 2.0 * (system.diameter + settings.skin)) {
    throw Error("run.skin", fmt::format("{}", settings.skin),
                fmt::format("must be > 0 with d + skin <= L/2 = {}", 0.5 * length_));
  }
  const auto& p = system.particles;
  bodies_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    bodies_[i] = Body{p.x[i], p.y[i], p.z[i], now_, p.vx[i], p.vy[i], p.vz[i], 0, 0};
    kinetic_ += 0.5 * system.mass * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]);
  }
  events_.assign(n, Event{shell_exit, 0});
  tree_.reset(n);
  neighbor_count_.assign(n, 0);
  neighbors_.assign(n * capacity_, 0);
  cx_.resize(n);
  cy_.resize(n);
  cz_.resize(n);
  reach_ = settings.cell_reach;
  cells_per_side_ = static_cast<int>(std::floor(length_ * reach_ / (system.diameter + settings.skin)));
  if (cells_per_side_ < 2 * reach_ + 1) cells_per_side_ = 1;  // the stencil would visit cells twice
  cell_size_ = length_ / cells_per_side_;
  const auto cells = static_cast<std::size_t>(cells_per_side_) * cells_per_side_ * cells_per_side_;
  cell_capacity_ = std::max<std::uint32_t>(16, static_cast<std::uint32_t>(4 * n / cells));
  cell_count_.assign(cells, 0);
  cell_members_.resize(cells * cell_capacity_);
  slot_.assign(n, 0);
  build_all_lists();
  last_event_time_ = now_;
  collapse_check_time_ = now_;
  for (std::uint32_t i = 0; i < n; ++i) predict(i);
}

double HardSphereEngine::min_image(double d) const { return d - length_ * std::rint(d * inv_length_); }

void HardSphereEngine::move_to_now(Body& b) const {
  const double dt = now_ - b.t;
  b.x += b.vx * dt;
  b.y += b.vy * dt;
  b.z += b.vz * dt;
  b.t = now_;
}

std::uint32_t HardSphereEngine::cell_of(double x, double y, double z) const {
  const auto coord = [&](double u) {
    const int c = static_cast<int>(u / cell_size_);
    return std::clamp(c, 0, cells_per_side_ - 1);
  };
  return static_cast<std::uint32_t>((coord(x) * cells_per_side_ + coord(y)) * cells_per_side_ + coord(z));
}

void HardSphereEngine::grow_cells() {
  const std::uint32_t grown = 2 * cell_capacity_;
  std::vector<Center> members(cell_count_.size() * grown);
  for (std::size_t c = 0; c < cell_count_.size(); ++c) {
    std::copy_n(&cell_members_[c * cell_capacity_], cell_count_[c], &members[c * grown]);
  }
  cell_members_ = std::move(members);
  cell_capacity_ = grown;
}

void HardSphereEngine::insert_in_cell(std::uint32_t i) {
  const std::uint32_t cell = cell_of(cx_[i], cy_[i], cz_[i]);
  if (cell_count_[cell] == cell_capacity_) grow_cells();
  bodies_[i].cell = cell;
  slot_[i] = cell_count_[cell]++;
  cell_members_[std::size_t{cell} * cell_capacity_ + slot_[i]] = Center{cx_[i], cy_[i], cz_[i], i};
}

void HardSphereEngine::remove_from_cell(std::uint32_t i) {
  const std::uint32_t cell = bodies_[i].cell;
  Center* members = &cell_members_[std::size_t{cell} * cell_capacity_];
  const std::uint32_t last = --cell_count_[cell];
  members[slot_[i]] = members[last];
  slot_[members[last].index] = slot_[i];
}

// Calls visit(j, dx, dy, dz) for every centre j != i in the stencil around i's cell, with
// (dx, dy, dz) the minimum-image vector c_j - c_i.
template <class Visit>
void HardSphereEngine::for_each_center_near(std::uint32_t i, Visit visit) const {
  const double xi = cx_[i], yi = cy_[i], zi = cz_[i];
  if (cells_per_side_ == 1) {
    for (std::uint32_t k = 0; k < cell_count_[0]; ++k) {
      const Center& c = cell_members_[k];
      if (c.index != i) visit(c.index, min_image(c.x - xi), min_image(c.y - yi), min_image(c.z - zi));
    }
    return;
  }
  const int m = cells_per_side_;
  const auto cell = static_cast<int>(bodies_[i].cell);
  const int ix = cell / (m * m), iy = (cell / m) % m, iz = cell % m;
  // A neighbouring cell index and the shift that brings its centres next to i.
  const auto wrap = [&](int c, double& shift) {
    shift = c < 0 ? -length_ : (c >= m ? length_ : 0.0);
    return c < 0 ? c + m : (c >= m ? c - m : c);
  };
  for (int ox = -reach_; ox <= reach_; ++ox) {
    double sx = 0.0;
    const int cx = wrap(ix + ox, sx);
    for (int oy = -reach_; oy <= reach_; ++oy) {
      double sy = 0.0;
      const int cy = wrap(iy + oy, sy);
      for (int oz = -reach_; oz <= reach_; ++oz) {
        double sz = 0.0;
        const int cz = wrap(iz + oz, sz);
        const std::size_t c = static_cast<std::size_t>((cx * m + cy) * m + cz);
        const Center* members = &cell_members_[c * cell_capacity_];
        const double bx = sx - xi, by = sy - yi, bz = sz - zi;
        for (std::uint32_t k = 0; k < cell_count_[c]; ++k) {
          const Center& cj = members[k];
          if (cj.index != i) visit(cj.index, cj.x + bx, cj.y + by, cj.z + bz);
        }
      }
    }
  }
}

void HardSphereEngine::grow_lists() {
  const std::uint32_t grown = 2 * capacity_;
  std::vector<std::uint32_t> lists(bodies_.size() * grown, 0);
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    std::copy_n(&neighbors_[i * capacity_], neighbor_count_[i], &lists[i * grown]);
  }
  neighbors_ = std::move(lists);
  capacity_ = grown;
}

void HardSphereEngine::add_neighbor(std::uint32_t i, std::uint32_t j) {
  if (neighbor_count_[i] == capacity_) grow_lists();
  neighbors_[std::size_t{i} * capacity_ + neighbor_count_[i]++] = j;
}

void HardSphereEngine::remove_neighbor(std::uint32_t i, std::uint32_t j) {
  std::uint32_t* list = &neighbors_[std::size_t{i} * capacity_];
  const std::uint32_t count = neighbor_count_[i];
  for (std::uint32_t k = 0; k < count; ++k) {
    if (list[k] == j) {
      list[k] = list[count - 1];
      --neighbor_count_[i];
      return;
    }
  }
  assert(false && "neighbour lists are symmetric");
}

void HardSphereEngine::build_all_lists() {
  const std::size_t n = bodies_.size();
  for (std::uint32_t i = 0; i < n; ++i) {
    Body& b = bodies_[i];
    b.x -= length_ * std::floor(b.x * inv_length_);
    b.y -= length_ * std::floor(b.y * inv_length_);
    b.z -= length_ * std::floor(b.z * inv_length_);
    cx_[i] = b.x;
    cy_[i] = b.y;
    cz_[i] = b.z;
    insert_in_cell(i);
  }
  // Each pair once (j > i). Overlaps are refused here, where the state enters.
  for (std::uint32_t i = 0; i < n; ++i) {
    for_each_center_near(i, [&](std::uint32_t j, double dx, double dy, double dz) {
      if (j < i) return;
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 < diameter2_ * (1.0 - 1e-12)) {
        throw Error(fmt::format("hard spheres {} and {} overlap in the initial state (distance {:.9g} < d = {})",
                                system_.particles.id[i], system_.particles.id[j], std::sqrt(r2), system_.diameter));
      }
      if (r2 < list_radius2_) {
        add_neighbor(i, j);
        add_neighbor(j, i);
      }
    });
  }
}

void HardSphereEngine::rebuild_list(std::uint32_t i) {
  Body& b = bodies_[i];
  move_to_now(b);
  // Fold into the box; the particle is at most skin/2 outside it.
  for (double* u : {&b.x, &b.y, &b.z}) {
    if (*u < 0.0) {
      *u += length_;
    } else if (*u >= length_) {
      *u -= length_;
    }
  }
  const std::uint32_t* list = &neighbors_[std::size_t{i} * capacity_];
  for (std::uint32_t k = 0; k < neighbor_count_[i]; ++k) remove_neighbor(list[k], i);
  neighbor_count_[i] = 0;
  remove_from_cell(i);
  cx_[i] = b.x;
  cy_[i] = b.y;
  cz_[i] = b.z;
  insert_in_cell(i);
  for_each_center_near(i, [&](std::uint32_t j, double dx, double dy, double dz) {
    if (dx * dx + dy * dy + dz * dz < list_radius2_) {
      add_neighbor(i, j);
      add_neighbor(j, i);
    }
  });
  ++rebuilds_;
}

void HardSphereEngine::predict(std::uint32_t i) {
  Body& bi = bodies_[i];
  move_to_now(bi);
  const Vec3 vi{bi.vx, bi.vy, bi.vz};
  double best = shell_exit_time({bi.x - cx_[i], bi.y - cy_[i], bi.z - cz_[i]}, vi, half_skin2_);
  std::int32_t partner = shell_exit;
  const std::uint32_t* list = &neighbors_[std::size_t{i} * capacity_];
  const std::uint32_t count = neighbor_count_[i];
  for (std::uint32_t k = 0; k < count; ++k) {
    const Body& bj = bodies_[list[k]];
    const double dt = now_ - bj.t;
    const Vec3 dr{min_image(bj.x + bj.vx * dt - bi.x), min_image(bj.y + bj.vy * dt - bi.y),
                  min_image(bj.z + bj.vz * dt - bi.z)};
    const double t = contact_time(dr, Vec3{bj.vx, bj.vy, bj.vz} - vi, diameter2_);
    if (t < best) {
      best = t;
      partner = static_cast<std::int32_t>(list[k]);
    }
  }
  events_[i] = Event{partner, partner >= 0 ? bodies_[static_cast<std::size_t>(partner)].count : 0U};
  tree_.set(i, now_ + best);
}

void HardSphereEngine::collide_pair(std::uint32_t i, std::uint32_t j) {
  Body& a = bodies_[i];
  Body& b = bodies_[j];
  move_to_now(a);
  move_to_now(b);
  const Vec3 r_ij{min_image(a.x - b.x), min_image(a.y - b.y), min_image(a.z - b.z)};
  Vec3 va{a.vx, a.vy, a.vz};
  Vec3 vb{b.vx, b.vy, b.vz};
  const CollisionOutcome out = collide(r_ij, va, vb, system_.mass, settings_.restitution, settings_.elastic_below);
  a.vx = va.x;
  a.vy = va.y;
  a.vz = va.z;
  b.vx = vb.x;
  b.vy = vb.y;
  b.vz = vb.z;
  ++a.count;
  ++b.count;
  sums_.kinetic_time_integral += kinetic_ * (now_ - last_event_time_);
  last_event_time_ = now_;
  kinetic_ += out.kinetic_change;
  sums_.virial += out.virial;
  ++sums_.collisions;
  ++collisions_;
  if (++collapse_check_collisions_ >= 100 * bodies_.size()) check_collapse();
}

void HardSphereEngine::check_collapse() {
  // 100 N collisions normally take tens of mean free times; inelastic collapse packs
  // them into a vanishing time. Compare with the time a thermal particle needs to
  // cross one diameter.
  const double elapsed = now_ - collapse_check_time_;
  const double thermal_speed = std::sqrt(2.0 * kinetic_ / (3.0 * static_cast<double>(bodies_.size()) * system_.mass));
  if (elapsed * thermal_speed < 1e-6 * system_.diameter) {
    throw Error(fmt::format(
        "inelastic collapse at t = {:.6g}: {} collisions in {:.3g} time units; raise contact.restitution, "
        "or set contact.elastic_below (a normal speed below which collisions are elastic, e.g. {:.3g})",
        now_, collapse_check_collisions_, elapsed, 1e-3 * thermal_speed));
  }
  collapse_check_collisions_ = 0;
  collapse_check_time_ = now_;
}

void HardSphereEngine::advance_to(double t) {
  while (tree_.next_time() < t) {
    now_ = tree_.next_time();
    const auto i = static_cast<std::uint32_t>(tree_.next());
    const Event ev = events_[i];
    if (ev.partner == shell_exit) {
      rebuild_list(i);
      predict(i);
    } else if (const auto j = static_cast<std::uint32_t>(ev.partner); bodies_[j].count != ev.partner_count) {
      ++stale_;
      predict(i);
    } else {
      collide_pair(i, j);
      predict(i);
      predict(j);
    }
    if (hook_ != nullptr) hook_(hook_context_, *this);
  }
  now_ = t;
  sums_.kinetic_time_integral += kinetic_ * (now_ - last_event_time_);
  sums_.duration += now_ - system_.time;
  last_event_time_ = now_;
  // Everyone to time t, into the System (folded into the box there, not here: the
  // working copy stays within skin/2 of its shell centre).
  auto& p = system_.particles;
  double kinetic = 0.0;
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    Body& b = bodies_[i];
    move_to_now(b);
    p.x[i] = b.x - length_ * std::floor(b.x * inv_length_);
    p.y[i] = b.y - length_ * std::floor(b.y * inv_length_);
    p.z[i] = b.z - length_ * std::floor(b.z * inv_length_);
    p.vx[i] = b.vx;
    p.vy[i] = b.vy;
    p.vz[i] = b.vz;
    kinetic += b.vx * b.vx + b.vy * b.vy + b.vz * b.vz;
  }
  kinetic_ = 0.5 * system_.mass * kinetic;  // drop the round-off of the running sum
  system_.time = t;
}

void HardSphereEngine::reload_velocities() {
  const auto& p = system_.particles;
  double kinetic = 0.0;
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    Body& b = bodies_[i];
    move_to_now(b);
    b.vx = p.vx[i];
    b.vy = p.vy[i];
    b.vz = p.vz[i];
    ++b.count;  // every pending event is stale now
    kinetic += b.vx * b.vx + b.vy * b.vy + b.vz * b.vz;
  }
  kinetic_ = 0.5 * system_.mass * kinetic;
  for (std::uint32_t i = 0; i < bodies_.size(); ++i) predict(i);
}

void HardSphereEngine::scale_velocities(double s) {
  auto& p = system_.particles;
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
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
  tree_.set_all(bodies_.size(), [&](std::size_t i) { return now_ + (tree_.time(i) - now_) * inv; });
}

double HardSphereEngine::mean_neighbors() const {
  double sum = 0.0;
  for (const auto c : neighbor_count_) sum += c;
  return bodies_.empty() ? 0.0 : sum / static_cast<double>(bodies_.size());
}

double HardSphereEngine::smallest_gap() const {
  double smallest = never;
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const Body& a = bodies_[i];
    for (std::size_t j = i + 1; j < bodies_.size(); ++j) {
      const Body& b = bodies_[j];
      const double dx = min_image((b.x + b.vx * (now_ - b.t)) - (a.x + a.vx * (now_ - a.t)));
      const double dy = min_image((b.y + b.vy * (now_ - b.t)) - (a.y + a.vy * (now_ - a.t)));
      const double dz = min_image((b.z + b.vz * (now_ - b.t)) - (a.z + a.vz * (now_ - a.t)));
      smallest = std::min(smallest, std::sqrt(dx * dx + dy * dy + dz * dz) - system_.diameter);
    }
  }
  return smallest;
}

}  // namespace enskog
