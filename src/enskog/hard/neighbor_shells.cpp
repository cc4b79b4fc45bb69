// The neighbour shells of the event-driven engine: the cell grid of shell centres, the
// scan for the centres near a particle, and a particle's list rebuild when it leaves its
// shell, which changes only the pairs that leave or arrive (the lists themselves are in
// neighbor_lists.hpp; see hard_sphere_engine.hpp for the scheme).
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>

#include "enskog/core/error.hpp"
#include "enskog/hard/hard_sphere_engine.hpp"
#include "enskog/hard/simd.hpp"

#if defined(__SSSE3__)
#include <immintrin.h>
#endif

namespace enskog {

std::uint32_t HardSphereEngine::cell_of(double x, double y, double z) const {
  const auto coord = [&](double u) {
    const int c = static_cast<int>(u / cell_size_);
    return std::clamp(c, 0, cells_per_side_ - 1);
  };
  return static_cast<std::uint32_t>((coord(x) * cells_per_side_ + coord(y)) * cells_per_side_ + coord(z));
}

void HardSphereEngine::grow_cells() {
  const std::uint32_t grown = cell_capacity_ + 8;
  const std::size_t cells = cell_count_.size();
  decltype(cell_packs_) packs(cells * grown / 4, CentrePack{});
  for (std::size_t c = 0; c < cells; ++c) {
    for (std::uint32_t k = 0; k < cell_count_[c]; k += 4) {
      packs[c * (grown / 4) + k / 4] = cell_packs_[c * (cell_capacity_ / 4) + k / 4];
    }
  }
  cell_packs_ = std::move(packs);
  cell_capacity_ = grown;
}

void HardSphereEngine::insert_in_cell(std::uint32_t i) {
  Centre& c = centres_[i];
  const std::uint32_t cell = cell_of(c.x, c.y, c.z);
  if (cell_count_[cell] == cell_capacity_) grow_cells();
  bodies_[i].cell = cell;
  const std::uint32_t slot = c.slot = cell_count_[cell]++;
  CentrePack& p = pack_of(cell, slot);
  const std::uint32_t lane = slot % 4;
  p.x[lane] = c.x;
  p.y[lane] = c.y;
  p.z[lane] = c.z;
  p.index[lane] = i;
}

void HardSphereEngine::remove_from_cell(std::uint32_t i) {
  const std::uint32_t cell = bodies_[i].cell;
  const std::uint32_t last = --cell_count_[cell];
  const CentrePack& from = pack_of(cell, last);
  const std::uint32_t slot = centres_[i].slot;
  CentrePack& to = pack_of(cell, slot);
  const std::uint32_t a = slot % 4, b = last % 4;
  to.x[a] = from.x[b];
  to.y[a] = from.y[b];
  to.z[a] = from.z[b];
  to.index[a] = from.index[b];
  centres_[to.index[a]].slot = slot;
}

// The stencil of a sheared box: the rows of cells through the sliding y boundary hold
// images displaced by the offset along x, so their x cells are found around c_i's x less
// that displacement, over the scan radius plus the shear margin; the other rows are the
// ordinary stencil.
void HardSphereEngine::scan_sheared(double xi, double yi, double zi, int ix, int iy, int iz) {
  const int m = cells_per_side_;
  const int extra = static_cast<int>(std::ceil(shear_margin_ / cell_size_));
  const double offset = shear_offset();
  const auto wrap = [&](int c, double& shift) {
    shift = c < 0 ? -length_ : (c >= m ? length_ : 0.0);
    return c < 0 ? c + m : (c >= m ? c - m : c);
  };
  // Distance from u (in cell c) to the cell c + o along one axis.
  const auto gap = [&](double u, int c, int o) {
    return o < 0 ? u - (c + o + 1) * cell_size_ : (o > 0 ? (c + o) * cell_size_ - u : 0.0);
  };
  for (int oy = -reach_; oy <= reach_; ++oy) {
    const double gy = gap(yi, iy, oy);
    if (gy * gy >= scan_radius2_) continue;
    double sy = 0.0;
    const int cy = wrap(iy + oy, sy);
    const bool through = sy != 0.0;
    // Through the boundary the images sit at x + offset above, x - offset below.
    const double image_shift = through ? (sy > 0.0 ? offset : -offset) : 0.0;
    double x = xi - image_shift;
    const double fold = length_ * std::floor(x * inv_length_);
    x -= fold;
    const int cxi = through ? std::clamp(static_cast<int>(x / cell_size_), 0, m - 1) : ix;
    const int span = through ? reach_ + extra : reach_;
    const double margin = through ? shear_margin_ : 0.0;
    for (int ox = -span; ox <= span; ++ox) {
      const double gx = std::max(0.0, gap(through ? x : xi, cxi, ox) - margin);
      if (gx * gx + gy * gy >= scan_radius2_) continue;
      double sx = 0.0;
      const int cx = wrap(cxi + ox, sx);
      for (int oz = -reach_; oz <= reach_; ++oz) {
        const double gz = gap(zi, iz, oz);
        if (gx * gx + gy * gy + gz * gz >= scan_radius2_) continue;
        double sz = 0.0;
        const int cz = wrap(iz + oz, sz);
        const auto side = static_cast<std::size_t>(m);
        const std::size_t c =
            (static_cast<std::size_t>(cx) * side + static_cast<std::size_t>(cy)) * side + static_cast<std::size_t>(cz);
        __builtin_prefetch(&pack_of(c, 0));
        const auto bx = static_cast<float>(sx + (through ? fold + image_shift : 0.0) - xi);
        const auto by = static_cast<float>(sy - yi), bz = static_cast<float>(sz - zi);
        const auto shift = static_cast<std::uint16_t>(scan_shifts_.size());
        scan_shifts_.push_back(ScanShift{bx, by, bz, static_cast<float>(margin)});
        const std::uint32_t count = cell_count_[c];
        const auto first = static_cast<std::uint32_t>(c * (cell_capacity_ / 4));
        for (std::uint32_t k = 0; k < count; k += 4) {
          scan_.push_back(PackScan{first + k / 4, shift,
                                   static_cast<std::uint16_t>(count - k >= 4 ? 0xFU : (1U << (count - k)) - 1U)});
        }
      }
    }
  }
}

#if defined(__SSSE3__)
namespace {
// For each set of hit lanes (bits 0-3), the byte shuffle that moves those lanes' 32-bit
// entries to the front in order.
struct alignas(16) LaneShuffle {
  std::array<std::int8_t, 16> bytes;
};
const auto compress_lanes = [] {
  std::array<LaneShuffle, 16> table{};
  for (unsigned hits = 0; hits < 16; ++hits) {
    auto& bytes = table[hits].bytes;
    bytes.fill(-1);  // zero bytes past the hits
    int to = 0;
    for (int lane = 0; lane < 4; ++lane) {
      if (((hits >> lane) & 1U) == 0) continue;
      for (int b = 0; b < 4; ++b) bytes[static_cast<std::size_t>(4 * to + b)] = static_cast<std::int8_t>(4 * lane + b);
      ++to;
    }
  }
  return table;
}();
}  // namespace
#endif

// The ordinary stencil of (2 reach + 1)^3 cells around i's cell (ix, iy, iz), in the order
// x, y, z, each cell's packs in order, cells wholly beyond the scan radius of c_i left
// out. Whether a cell is within is a coin toss, and so is how many packs it has: every
// cell writes all its room's packs and the count moves on by those it uses, so that no
// branch depends on either. Returns the packs laid out in scan_.
std::size_t HardSphereEngine::lay_out_stencil(double xi, double yi, double zi, int ix, int iy, int iz) {
  const int m = cells_per_side_;
  const auto span = static_cast<std::size_t>(2 * reach_ + 1);
  const std::uint32_t room_packs = cell_capacity_ / 4;
  if (scan_.size() < span * span * span * room_packs + 3) scan_.resize(span * span * span * room_packs + 3);
  if (scan_shifts_.size() < span * span * span) scan_shifts_.resize(span * span * span);
  // Per axis and offset o: the cell, the shift that brings its centres next to c_i, and
  // the squared distance from c_i to its slab (0 for its own slab; the scan radius, not
  // the list radius, is compared, so that a round-off between cell_of and these edges
  // loses no pair).
  struct Slab {
    std::uint32_t cell;
    float shift;
    double gap2;
  };
  constexpr auto most_span = static_cast<std::size_t>(2 * most_cell_reach + 1);
  std::array<Slab, most_span> sx, sy, sz;  // NOLINT(cppcoreguidelines-pro-type-member-init): the first span are set
  const auto slabs = [&](double u, int c, std::array<Slab, most_span>& out) {
    for (int o = -reach_; o <= reach_; ++o) {
      const int to = c + o;
      const double shift = to < 0 ? -length_ : (to >= m ? length_ : 0.0);
      const int wrapped = to < 0 ? to + m : (to >= m ? to - m : to);
      const double g = o < 0 ? u - c * cell_size_ : (o > 0 ? (c + 1) * cell_size_ - u : 0.0);
      out[static_cast<std::size_t>(o + reach_)] =
          Slab{static_cast<std::uint32_t>(wrapped), static_cast<float>(shift - u), o == 0 ? 0.0 : g * g};
    }
  };
  slabs(xi, ix, sx);
  slabs(yi, iy, sy);
  slabs(zi, iz, sz);
  const auto side = static_cast<std::uint32_t>(m);
  std::size_t found = 0;
  std::uint16_t shift = 0;
  for (std::size_t a = 0; a < span; ++a) {
    for (std::size_t b = 0; b < span; ++b) {
      const double gxy = sx[a].gap2 + sy[b].gap2;
      for (std::size_t c = 0; c < span; ++c, ++shift) {
        const std::uint32_t cell = (sx[a].cell * side + sy[b].cell) * side + sz[c].cell;
        const std::uint32_t first = cell * room_packs;
        __builtin_prefetch(&cell_packs_[first]);
        scan_shifts_[shift] = ScanShift{sx[a].shift, sy[b].shift, sz[c].shift, 0.0F};
        const std::uint32_t count = cell_count_[cell];
        PackScan* out = &scan_[found];
        if (std::endian::native == std::endian::little && room_packs < 16) {
          // The used lanes, four bits a pack, and each entry written as one word (with
          // AVX2 four at once: the room of scan_ holds up to three more past the last).
          const std::uint64_t used = (std::uint64_t{1} << count) - 1U;  // count < 64 here
          const std::uint64_t entry = first | (std::uint64_t{shift} << 32U);
#if defined(__AVX2__)
          const __m256i step = _mm256_set_epi64x(3, 2, 1, 0);
          const __m256i nibble = _mm256_set1_epi64x(0xF);
          for (std::uint32_t k = 0; k < room_packs; k += 4) {
            const __m256i packs = _mm256_add_epi64(_mm256_set1_epi64x(static_cast<long long>(entry + k)), step);
            const __m256i lanes =
                _mm256_and_si256(_mm256_srlv_epi64(_mm256_set1_epi64x(static_cast<long long>(used >> (4U * k))),
                                                   _mm256_slli_epi64(step, 2)),
                                 nibble);
            _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + k),
                                _mm256_or_si256(packs, _mm256_slli_epi64(lanes, 48)));
          }
#else
          for (std::uint32_t k = 0; k < room_packs; ++k) {
            out[k] = std::bit_cast<PackScan>((entry + k) | (((used >> (4U * k)) & 0xFU) << 48U));
          }
#endif
        } else {
          for (std::uint32_t k = 0; k < room_packs; ++k) {
            const int left = std::clamp(static_cast<int>(count) - 4 * static_cast<int>(k), 0, 4);
            out[k] = PackScan{first + k, shift, static_cast<std::uint16_t>(0xFU >> static_cast<unsigned>(4 - left))};
          }
        }
        // (count + 3) / 4 packs if the cell is within, else none, without a branch.
        const auto within = static_cast<std::size_t>(gxy + sz[c].gap2 < scan_radius2_);
        found += within * static_cast<std::size_t>((count + 3) / 4);
      }
    }
  }
  return found;
}

// The stencil of cells around i's cell is laid out first as a list of packs, each with
// the shift of its cell and its used lanes, and their first packs start loading; then
// every pack is compared, four centres at a time, and every lane's index written out,
// the count moving on by the lanes that hit. A scan cell by cell, with a branch per pack
// and per hit, mispredicted most of its branches (perf: the scan was 30 % of the engine
// at N = 500, phi = 0.3).
std::span<const std::uint32_t> HardSphereEngine::centres_near(std::uint32_t i) {
  const double xi = centres_[i].x, yi = centres_[i].y, zi = centres_[i].z;
  std::size_t found = 0;
  const auto room = [&](std::size_t lanes) {
    if (near_now_.size() < lanes) near_now_.resize(2 * lanes);
  };
  if (cells_per_side_ == 1) {
    // A small box: every centre, by minimum image.
    room(cell_count_[0]);
    const double offset = jump_ != 0.0 ? shear_offset() : 0.0;
    for (std::uint32_t k = 0; k < cell_count_[0]; ++k) {
      const CentrePack& p = pack_of(0, k);
      const std::uint32_t lane = k % 4;
      const std::uint32_t j = p.index[lane];
      double dy = p.y[lane] - yi;
      const double periods = std::rint(dy * inv_length_);
      dy -= periods * length_;
      double dx = std::abs(min_image(p.x[lane] - xi - periods * offset));
      if (jump_ != 0.0 && periods != 0.0) dx = std::max(0.0, dx - shear_margin_);
      const double dz = min_image(p.z[lane] - zi);
      if (j != i && dx * dx + dy * dy + dz * dz < scan_radius2_) near_now_[found++] = j;
    }
    return {near_now_.data(), found};
  }
  const int m = cells_per_side_;
  const auto cell = static_cast<int>(bodies_[i].cell);
  const int ix = cell / (m * m), iy = (cell / m) % m, iz = cell % m;
  std::size_t packs_found = 0;
  // Only the cells next to the sliding boundary need the sheared stencil.
  if (jump_ != 0.0 && (iy < reach_ || iy >= m - reach_)) {
    scan_.clear();
    scan_shifts_.clear();
    scan_sheared(xi, yi, zi, ix, iy, iz);
    packs_found = scan_.size();
  } else {
    packs_found = lay_out_stencil(xi, yi, zi, ix, iy, iz);
  }
  // i is among them (its own centre): its lane is left out.
  {
    const std::uint32_t own = bodies_[i].cell * (cell_capacity_ / 4) + centres_[i].slot / 4;
    const auto own_lane = static_cast<std::uint16_t>(1U << (centres_[i].slot % 4));
    for (std::size_t k = 0; k < packs_found; ++k) {
      if (scan_[k].pack == own) scan_[k].lanes &= static_cast<std::uint16_t>(~own_lane);
    }
  }
  room(4 * packs_found);
  std::uint32_t* out = near_now_.data();
  const auto radius2 = static_cast<float>(scan_radius2_);
  const bool sheared = jump_ != 0.0;
  for (std::size_t k = 0; k < packs_found; ++k) {
    const PackScan& scan = scan_[k];
    const CentrePack& p = cell_packs_[scan.pack];
    const ScanShift& s = scan_shifts_[scan.shift];
#if defined(__SSE2__)
    __m128 dx = _mm_add_ps(_mm_load_ps(p.x), _mm_set1_ps(s.bx));
    if (sheared) {  // |dx| less the pack's shear margin, at least 0
      dx = _mm_max_ps(_mm_sub_ps(_mm_andnot_ps(_mm_set1_ps(-0.0F), dx), _mm_set1_ps(s.margin)), _mm_setzero_ps());
    }
    const __m128 dy = _mm_add_ps(_mm_load_ps(p.y), _mm_set1_ps(s.by));
    const __m128 dz = _mm_add_ps(_mm_load_ps(p.z), _mm_set1_ps(s.bz));
    const __m128 r2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz));
    const unsigned hits = static_cast<unsigned>(_mm_movemask_ps(_mm_cmplt_ps(r2, _mm_set1_ps(radius2)))) & scan.lanes;
#else
    unsigned hits = 0;
    for (int l = 0; l < 4; ++l) {
      const float dx = std::max(0.0F, std::abs(p.x[l] + s.bx) - s.margin), dy = p.y[l] + s.by, dz = p.z[l] + s.bz;
      if (dx * dx + dy * dy + dz * dz < radius2) hits |= 1U << l;
    }
    hits &= scan.lanes;
#endif
#if defined(__SSSE3__)
    // The hit lanes' indices moved to the front, in order, and written at once (the
    // room holds four entries past every pack's start).
    const __m128i indices = _mm_load_si128(reinterpret_cast<const __m128i*>(p.index));
    const __m128i order = _mm_load_si128(reinterpret_cast<const __m128i*>(compress_lanes[hits].bytes.data()));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + found), _mm_shuffle_epi8(indices, order));
    found += static_cast<std::size_t>(__builtin_popcount(hits));
#else
    for (unsigned l = 0; l < 4; ++l) {
      out[found] = p.index[l];
      found += (hits >> l) & 1U;
    }
#endif
  }
  return {out, found};
}

void HardSphereEngine::build_all_lists() {
  const std::size_t n = n_;
  for (std::uint32_t i = 0; i < n; ++i) {
    Body& b = bodies_[i];
    b.x -= length_ * std::floor(b.x * inv_length_);
    b.y -= length_ * std::floor(b.y * inv_length_);
    b.z -= length_ * std::floor(b.z * inv_length_);
    centres_[i] = centre_at(b);
    insert_in_cell(i);
  }
  // Each pair once (j > i). Overlaps are refused here, where the state enters.
  for (std::uint32_t i = 0; i < n; ++i) {
    for (const std::uint32_t j : centres_near(i)) {
      if (j < i) continue;
      double periods = 0.0;
      const Vec3 d = separation(bodies_[i], bodies_[j], periods);
      const double r2 = dot(d, d);
      if (r2 < diameter0_ * diameter0_ * (1.0 - 1e-12)) {
        throw Error(fmt::format("hard spheres {} and {} overlap in the initial state (distance {:.9g} < d = {})",
                                system_.particles.id[i], system_.particles.id[j], std::sqrt(r2), system_.diameter));
      }
      with_lists([&](auto& lists) { lists.add_pair(i, j); });
    }
  }
}

// Most pairs persist (the particle moved only skin/2): only the rows of the neighbours
// that leave or arrive are touched, and i's row is written afresh. The centres now near
// are marked first; then the old row's entries and the near ones are sorted into leaving
// and arriving without branches (each written out, the count moving on by whether it
// belongs), since which way a pair goes cannot be predicted.
template <class Lists>
void HardSphereEngine::refill_list(std::uint32_t i, Lists& lists) {
  if (mark_epoch_ >= std::numeric_limits<std::uint32_t>::max() - 2) {
    std::fill(mark_.begin(), mark_.end(), 0U);
    mark_epoch_ = 0;
  }
  mark_epoch_ += 2;
  const std::uint32_t fresh = mark_epoch_, kept = mark_epoch_ + 1;
  const auto near = centres_near(i);
  for (const std::uint32_t j : near) mark_[j] = fresh;
  const auto* row = lists.row(i);
  const std::uint32_t old_count = lists.count(i);
  if (leaving_.size() < old_count) leaving_.resize(2 * old_count);
  if (arriving_.size() < near.size()) arriving_.resize(2 * near.size());
  std::size_t leaving = 0, arriving = 0;
  for (std::uint32_t a = 0; a < old_count; ++a) {
    const std::uint32_t j = row[a];
    mark_[j] += static_cast<std::uint32_t>(mark_[j] == fresh);  // fresh -> kept
    leaving_[leaving] = j;
    leaving += static_cast<std::size_t>(mark_[j] != kept);
  }
  for (const std::uint32_t j : near) {
    arriving_[arriving] = j;
    arriving += static_cast<std::size_t>(mark_[j] == fresh);
  }
  // In a large system the rows that change are loaded together first, so that the
  // updates find them in cache instead of waiting for each (+16 % at N = 32000, phi = 0.3;
  // at N = 500 everything is in cache already and the prefetches only cost).
  if (prefetching_) {
    for (std::size_t k = 0; k < leaving; ++k) lists.prefetch(leaving_[k]);
    for (std::size_t k = 0; k < arriving; ++k) lists.prefetch(arriving_[k]);
  }
  lists.replace_row(i, near, {leaving_.data(), leaving}, {arriving_.data(), arriving});
}

void HardSphereEngine::rebuild_list(std::uint32_t i) {
  Body& b = bodies_[i];
  move_to_now(b);
  // Fold into the box (the particle is at most skin/2 outside it), through the sliding
  // boundary when sheared.
  fold_into_box(b);
  remove_from_cell(i);
  centres_[i] = centre_at(b);
  insert_in_cell(i);
  with_lists([&](auto& lists) { refill_list(i, lists); });
  ++rebuilds_;
}

}  // namespace enskog
