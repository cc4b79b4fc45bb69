// The event-driven hard-sphere engine: free flights between binary collisions, one
// pending event per particle in an event calendar (a bounded priority queue), collision
// counters to recognise stale events, and per-particle neighbour shells (Smallenburg-style
// neighbour lists) so that a prediction scans only the few spheres a particle can reach.
//
// Each particle i keeps the neighbours whose shell centres lie within d + skin of its
// own centre c_i (its position at its last list build, rounded to single precision); it
// must rebuild its list when it has moved skin/2 from c_i, which is one of its events.
// Positions are advanced lazily: a particle's state is (r, v, t) and it is moved only
// when it takes part in an event ("delayed states"). advance_to(t) leaves every particle
// at time t and copies the state into the System, which the observers and drivers read
// and write.
//
// The predictions are in prediction.cpp, the neighbour-shell machinery (cells, lists,
// rebuilds) in neighbor_shells.cpp.
//
// The engine keeps its own working copy in a layout that suits events (one cache line
// per particle, since an event touches a few random particles whole), and the System
// remains the owner of the state between calls.
//
// Lees-Edwards shear (the System's box sheared at G): the image of j one period above i
// sits at x + delta(t), delta = delta0 + G L (t - t0), and moves at v_x + G L. Working
// positions are folded only at a list rebuild, where a particle crossing y shifts x by
// delta and v_x by G L (its peculiar velocity v_x - G (y - L/2) is unchanged); pairs
// through the y boundary take the image with the period of their y separation. The
// image offset drifts along x, so a pair through the boundary enters a list up to a
// margin further apart in x, and every margin / (G L) time units the particles near the
// y boundary rebuild their lists (a shear rebuild): no pair can close the margin in
// between. The kinetic energy is that of the peculiar velocities, integrated exactly
// between events (dK/dt = -G sum m w_x v_y).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <type_traits>
#include <variant>
#include <vector>

#include "enskog/core/huge_page_allocator.hpp"
#include "enskog/core/system.hpp"
#include "enskog/core/vec3.hpp"
#include "enskog/hard/collision_sums.hpp"
#include "enskog/hard/event_calendar.hpp"
#include "enskog/hard/neighbor_lists.hpp"
#include "enskog/hard/simd.hpp"
#include "enskog/serial/checkpoint.hpp"

namespace enskog {

struct HardEngineSettings {
  double restitution = 1.0;
  double skin = 0.6;           // neighbour shell: list radius d + skin, rebuild after skin/2
  double elastic_below = 0.0;  // normal speed below which collisions are elastic (0: never)
  int cell_reach = 1;          // cells of (d + skin) / reach (1 to 3): finer cells, fewer centres tested
  // Lubachevsky-Stillinger compression: the diameter grows at this rate from the System's
  // diameter; list_diameter is the largest it will reach (the lists are sized for it).
  double growth_rate = 0.0;
  double list_diameter = 0.0;    // 0: the System's diameter
  bool sort_by_position = true;  // reorder the System's store along a Morton curve at the start
  bool wide_lists = false;       // 32-bit list entries even where 16 bits would do (for tests)
  // Sheared box: how much further apart along x a pair through the y boundary may be to
  // enter a list (the image offset's drift between two shear rebuilds); 0: the skin.
  double shear_margin = 0.0;
};

class HardSphereEngine {
 public:
  // From this many particles the bodies and list rows outgrow a 1 MB L2 cache, and the
  // engine prefetches: a rebuild the rows it will change, each event the probable next
  // events' lines.
  static constexpr std::size_t prefetch_from = 8192;
  // The System must hold non-overlapping spheres; throws enskog::Error if two overlap.
  // Reorders the System's particle store for locality (see sort_by_position; ids stay).
  HardSphereEngine(System& system, const HardEngineSettings& settings);

  // Runs every event before time t, then moves all particles to t and writes them into
  // the System (positions folded into the box). With a collision limit, stops after that
  // many collisions in total and returns false, the System then at the last event.
  bool advance_to(double t, std::uint64_t collision_limit = std::numeric_limits<std::uint64_t>::max());
  // After a driver changed the System's velocities (at the System's time): take them
  // over and predict every event again.
  void reload_velocities();
  // Multiplies every velocity by s: the same flights, faster, so every pending event
  // stays valid and only its time from now changes (O(N), no predictions). Not in a
  // sheared box (the streaming velocity does not scale): throws; drivers there act on the
  // System's peculiar velocities and reload_velocities.
  void scale_velocities(double s);

  [[nodiscard]] const CollisionSums& sums() const { return sums_; }
  void reset_sums() { sums_ = CollisionSums{}; }
  [[nodiscard]] std::uint64_t collisions() const { return collisions_; }
  [[nodiscard]] std::uint64_t list_rebuilds() const { return rebuilds_; }
  [[nodiscard]] std::uint64_t stale_events() const { return stale_; }
  [[nodiscard]] double mean_neighbors() const;
  [[nodiscard]] double kinetic_energy() const { return kinetic_; }

  // For tests: the smallest gap |r_ij| - d over all pairs at the current event time
  // (O(N^2)), and a callback after every event.
  [[nodiscard]] double smallest_gap() const;
  void set_event_hook(void (*hook)(void*, const HardSphereEngine&), void* context) {
    hook_ = hook;
    hook_context_ = context;
  }
  [[nodiscard]] double time() const { return now_; }
  // The whole engine state after an advance_to (delayed states, pending events, lists,
  // cells, counters), for checkpoints: an engine built from the same settings on the
  // restored System and given this continues bit for bit as the one that saved it (no
  // event is predicted again).
  void save_state(CheckpointWriter& out) const;
  void restore_state(CheckpointReader& in);
  [[nodiscard]] double diameter() const { return diameter0_ + growth_ * (now_ - t0_); }
  [[nodiscard]] std::uint64_t shear_rebuilds() const { return shear_rebuilds_; }

 private:
  // One cache line per particle: the state at time t and the collision counter.
  struct alignas(64) Body {  // the layout gather() in the .cpp relies on
    double x, y, z, t;
    double vx, vy, vz;
    std::uint32_t count;
    std::uint32_t cell;
  };
  struct Event {
    std::int32_t partner;  // the other sphere, or shell_exit
    std::uint32_t partner_count;
  };
  static constexpr std::int32_t shell_exit = -1;

  void build_all_lists();
  void rebuild_list(std::uint32_t i);
  template <class Lists>
  void refill_list(std::uint32_t i, Lists& lists);
  void predict(std::uint32_t i) {
    with_prediction([&](auto growing, auto sheared, auto& lists) { predict_pack<growing, sheared>(i, lists); });
  }
  // i's and then j's event, their lists scanned in one loop.
  void predict_pair(std::uint32_t i, std::uint32_t j) {
    with_prediction([&](auto growing, auto sheared, auto& lists) { predict_two<growing, sheared>(i, j, lists); });
  }
  // Calls f(growing, sheared, lists) with the engine's kind of prediction as constants.
  template <class F>
  void with_prediction(F&& f) {
    with_lists([&](auto& lists) {
      if (growth_ != 0.0) {
        f(std::true_type{}, std::false_type{}, lists);
      } else if (jump_ != 0.0) {
        f(std::false_type{}, std::true_type{}, lists);
      } else {
        f(std::false_type{}, std::false_type{}, lists);
      }
    });
  }
  // What a scan of a list needs in every lane (prediction.cpp).
  struct PackConstants {
    simd::Pack now, length, inv_length, d2, infinite, magic, growth_diameter, growth2, offset, jump;
  };
  template <bool Sheared>
  [[nodiscard]] PackConstants pack_constants() const;
  template <bool Growing, bool Sheared, class Index>
  struct ListScan;
  template <bool Growing, bool Sheared, class Lists>
  void predict_pack(std::uint32_t i, Lists& lists);
  template <bool Growing, bool Sheared, class Lists>
  void predict_two(std::uint32_t i, std::uint32_t j, Lists& lists);
  // Sets i's event from its scan: the earliest collision or the shell exit.
  template <class Scan>
  void file_prediction(std::uint32_t i, const Scan& scan);
  // Starts loading what a prediction of i reads first (its body, shell centre and list),
  // so that these misses overlap instead of following each other.
  void prefetch_own_data(std::uint32_t i) const {
    __builtin_prefetch(&bodies_[i]);
    __builtin_prefetch(&centres_[i]);
    with_lists([&](const auto& lists) { __builtin_prefetch(lists.row(i)); });
  }
  // Large systems: starts loading what the next three events will probably read, so that
  // their misses overlap this event's work (hard_sphere_engine.cpp).
  void prefetch_ahead() const;
  void collide_pair(std::uint32_t i, std::uint32_t j);
  // A delayed state brought to now (the flight is straight).
  void move_to_now(Body& b) const {
    const double dt = now_ - b.t;
    b.x += b.vx * dt;
    b.y += b.vy * dt;
    b.z += b.vz * dt;
    b.t = now_;
  }
  [[nodiscard]] double min_image(double d) const { return d - length_ * std::rint(d * inv_length_); }
  // Lees-Edwards (lees_edwards.cpp): the image offset now; the separation from a to b's
  // nearest image (both at now) and that image's period in y; a rebuild's fold into the
  // box; the shear rebuild; the peculiar kinetic energy's terms of a body.
  [[nodiscard]] double shear_offset() const {
    const double d = offset0_ + jump_ * (now_ - shear_t0_);
    return d - length_ * std::floor(d * inv_length_ + 0.5);
  }
  [[nodiscard]] Vec3 separation(const Body& a, const Body& b, double& periods) const;
  void fold_into_box(Body& b);
  void shear_rebuild();
  void add_peculiar(const Body& b, double sign);
  void recount_peculiar();
  // Brings the time integral of the kinetic energy to now.
  void integrate_kinetic_to_now();
  [[nodiscard]] std::uint32_t cell_of(double x, double y, double z) const;
  void insert_in_cell(std::uint32_t i);
  void remove_from_cell(std::uint32_t i);
  // Every centre j != i within the list radius of c_i (and a few a hair beyond it, see
  // scan_radius2_), in near_now_; valid until the next call.
  std::span<const std::uint32_t> centres_near(std::uint32_t i);
  void scan_sheared(double xi, double yi, double zi, int ix, int iy, int iz);            // its stencil, sheared
  std::size_t lay_out_stencil(double xi, double yi, double zi, int ix, int iy, int iz);  // and not
  void check_collapse();

  System& system_;
  HardEngineSettings settings_;
  double length_, inv_length_, diameter0_, growth_, list_radius2_, half_skin2_;
  double now_ = 0.0;
  double t0_ = 0.0;    // when the diameter was diameter0_
  std::size_t n_ = 0;  // particles; bodies_[n_] is a padding body that never collides

  template <class T>
  using BigVector = std::vector<T, HugePageAllocator<T>>;
  BigVector<Body> bodies_;
  EventCalendar<Event> calendar_;  // each particle's pending event and its time
  // Neighbour lists, with 16-bit entries where N allows (see neighbor_lists.hpp).
  std::variant<NeighborLists<std::uint16_t>, NeighborLists<std::uint32_t>> lists_;
  // Calls f(lists) with the lists at their entry width.
  template <class F>
  void with_lists(F&& f) {
    visit_lists(lists_, f);
  }
  template <class F>
  void with_lists(F&& f) const {
    visit_lists(lists_, f);
  }
  template <class Variant, class F>
  static void visit_lists(Variant& lists, F& f) {
    if (auto* narrow = std::get_if<0>(&lists)) {
      f(*narrow);
    } else {
      f(std::get<1>(lists));
    }
  }
  // Scratch of a rebuild: the centres now near, the changes, and a mark per particle
  // (epochs, so that nothing is cleared between rebuilds).
  std::vector<std::uint32_t> near_now_;
  std::vector<std::uint32_t> leaving_, arriving_;  // the neighbours that leave and arrive
  std::vector<std::uint32_t> mark_;
  std::uint32_t mark_epoch_ = 0;
  bool prefetching_ = false;  // n_ >= prefetch_from
  // Shell centres, and a cell grid over them: cells of at least (d + skin) / reach, a
  // stencil of (2 reach + 1)^3 cells, each cell a contiguous block of its centres, four
  // to a cache line (a scan then loads one line per four centres where four arrays of
  // doubles cost four; the rebuilds waited mostly on those loads at N = 32000).
  // A centre is the particle's position at its rebuild rounded to single precision, and
  // the shell is the ball of radius skin/2 around that point: the grid and the shell
  // exits use the same centre, at half the memory of doubles. The scan compares single-
  // precision distances with a margin (scan_radius2_), so a list may hold a pair a hair
  // beyond d + skin (which cannot collide before one of the two rebuilds) but never
  // misses one within it.
  struct alignas(16) Centre {
    float x, y, z;
    std::uint32_t slot;  // where the particle sits in its cell
  };
  std::vector<Centre> centres_;
  static Centre centre_at(const Body& b) {
    return Centre{static_cast<float>(b.x), static_cast<float>(b.y), static_cast<float>(b.z), 0};
  }
  int cells_per_side_ = 1;
  static constexpr int most_cell_reach = 3;
  int reach_ = 1;
  double cell_size_ = 0.0;
  double scan_radius2_ = 0.0;
  std::uint32_t cell_capacity_ = 8;  // a multiple of 4
  struct alignas(64) CentrePack {
    float x[4], y[4], z[4];
    std::uint32_t index[4];
  };
  BigVector<CentrePack> cell_packs_;  // cell_capacity_ / 4 per cell
  CentrePack& pack_of(std::size_t cell, std::uint32_t slot) {
    return cell_packs_[cell * (cell_capacity_ / 4) + slot / 4];
  }
  std::vector<std::uint32_t> cell_count_;
  void grow_cells();
  // A scan's stencil: per cell, the shift that brings its centres next to c_i (and the
  // shear margin |dx| counts less through the y boundary); per pack, where it is in
  // cell_packs_, its cell's shift and its used lanes (8 bytes: a stencil writes one for
  // every pack of room in every cell).
  struct alignas(16) ScanShift {
    float bx, by, bz, margin;
  };
  struct PackScan {
    std::uint32_t pack;
    std::uint16_t shift;
    std::uint16_t lanes;
  };
  static_assert(sizeof(PackScan) == 8);
  std::vector<ScanShift> scan_shifts_;  // scratch of centres_near
  std::vector<PackScan> scan_;

  double kinetic_ = 0.0;
  double last_event_time_ = 0.0;
  // Shear: the jump G L (0: none), the offset at shear_t0_, the x margin of pairs through
  // the y boundary, the next shear rebuild; the peculiar kinetic energy's rates
  // sum m w_x v_y and sum m v_y^2 (kinetic_ is the peculiar energy when sheared).
  double rate_ = 0.0, jump_ = 0.0, offset0_ = 0.0, shear_t0_ = 0.0, shear_margin_ = 0.0;
  double next_shear_rebuild_ = 0.0;
  double shear_band_ = 0.0;  // centres closer than this to y = 0 or L rebuild in a shear rebuild
  double wx_vy_ = 0.0, vy_vy_ = 0.0;
  std::uint64_t shear_rebuilds_ = 0;
  CollisionSums sums_;
  std::uint64_t collisions_ = 0, rebuilds_ = 0, stale_ = 0;
  std::uint64_t collapse_check_collisions_ = 0;
  double collapse_check_time_ = 0.0;

  void (*hook_)(void*, const HardSphereEngine&) = nullptr;
  void* hook_context_ = nullptr;
};

}  // namespace enskog
