#include "enskog/measure/cohesive_rdf_observer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "enskog/measure/block_average.hpp"
#include "enskog/neighbor/cell_list.hpp"
#include "enskog/neighbor/periodic_shift.hpp"
#include "enskog/serial/atomic_file.hpp"

namespace enskog {

namespace {

// int r^3 F(r) dr over [r_lo, r_hi] at surface distances Z = r - d, in closed form: F is
// the constant -a / Z0^2 below Z0 and -a / Z^2 above.
double moment_integral(const HamakerCohesion& c, double r_lo, double r_hi) {
  const double d = c.diameter;
  const double a = c.ad12();
  const double z0 = c.inner_cutoff;
  double sum = 0.0;
  const double split = d + z0;
  if (r_lo < split) {
    const double hi = std::min(r_hi, split);
    sum += -a / (z0 * z0) * (std::pow(hi, 4) - std::pow(r_lo, 4)) / 4.0;
  }
  if (r_hi > split) {
    const double zl = std::max(r_lo, split) - d;
    const double zh = r_hi - d;
    // (d + Z)^3 / Z^2 = d^3 / Z^2 + 3 d^2 / Z + 3 d + Z
    sum += -a * (d * d * d * (1.0 / zl - 1.0 / zh) + 3.0 * d * d * std::log(zh / zl) + 3.0 * d * (zh - zl) +
                 0.5 * (zh * zh - zl * zl));
  }
  return sum;
}

}  // namespace

CohesiveRdfObserver::CohesiveRdfObserver(const HamakerCohesion& cohesion, double max_overlap_over_d, int every)
    : cohesion_(cohesion), every_(every < 1 ? 1 : every) {
  const double d = cohesion.diameter;
  const double width = 2e-4 * d;
  const int overlap_bins = std::max(1, static_cast<int>(std::ceil(max_overlap_over_d * d / width)));
  for (int k = overlap_bins; k >= 1; --k) edges_.push_back(d - k * width);
  edges_.push_back(d);
  const double z0 = cohesion.inner_cutoff;
  const double range = cohesion.outer_range;
  constexpr int tail_bins = 80;
  for (int k = 0; k <= tail_bins; ++k)
    edges_.push_back(d + z0 * std::pow(range / z0, static_cast<double>(k) / tail_bins));
  for (std::size_t b = 0; b + 1 < edges_.size(); ++b) {
    const double lo = edges_[b];
    const double hi = edges_[b + 1];
    weight_.push_back(moment_integral(cohesion_, lo, hi) / (hi * hi * hi - lo * lo * lo));
  }
  counts_.assign(weight_.size(), 0.0);
}

void CohesiveRdfObserver::observe(const Sample& sample) {
  if (!sample.measuring || !(sample.temperature > 0.0)) return;
  if ((seen_++ % static_cast<std::uint64_t>(every_)) != 0) return;
  System wrapped = *sample.system;  // the pair search wants positions in the box
  wrap_positions(wrapped);
  const auto& p = wrapped.particles;
  const auto shifts = shift_table(wrapped.box);
  const double lo = edges_.front();
  const double hi = edges_.back();
  double sum = 0.0;
  find_pairs(wrapped, hi, [&](std::uint32_t i, std::uint32_t j, std::uint32_t shift) {
    const Vec3& s = shifts[shift];
    const double dx = p.x[i] - p.x[j] + s.x;
    const double dy = p.y[i] - p.y[j] + s.y;
    const double dz = p.z[i] - p.z[j] + s.z;
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    if (r < lo || r >= hi) return;
    const auto b = static_cast<std::size_t>(std::upper_bound(edges_.begin(), edges_.end(), r) - edges_.begin()) - 1;
    counts_[b] += 1.0;
    sum += weight_[b];
  });
  const double n = static_cast<double>(wrapped.size());
  series_.push_back(sum / (n * sample.temperature));
  pair_density_ = n * (n - 1.0) / (2.0 * wrapped.box.volume());
  ++samples_;
}

void CohesiveRdfObserver::finish(const std::filesystem::path& dir, nlohmann::json& summary) {
  std::string text = "r_lo,r_hi,g\n";
  for (std::size_t b = 0; b < counts_.size(); ++b) {
    const double lo = edges_[b];
    const double hi = edges_[b + 1];
    const double shell = 4.0 / 3.0 * std::numbers::pi * (hi * hi * hi - lo * lo * lo);
    const double g = samples_ > 0 ? counts_[b] / (static_cast<double>(samples_) * pair_density_ * shell) : 0.0;
    text += fmt::format("{:.10g},{:.10g},{:.6g}\n", lo, hi, g);
  }
  write_file_atomically(dir / file, text);
  if (series_.empty()) return;
  const BlockEstimate e = block_average(series_);
  summary["y_cohesive_from_rdf"] = {{"mean", e.mean},     {"stderr", e.stderr_},    {"samples", e.samples},
                                    {"blocks", e.blocks}, {"bins", counts_.size()}, {"file", file}};
}

void CohesiveRdfObserver::save_state(CheckpointWriter& out) {
  out.tag("cohesive_rdf");
  out.put(counts_);
  out.put(series_);
  out.put(samples_);
  out.put(pair_density_);
  out.put(seen_);
}

void CohesiveRdfObserver::restore_state(CheckpointReader& in) {
  in.expect_tag("cohesive_rdf");
  in.get_sized(counts_, counts_.size(), "the cohesive rdf histogram");
  in.get(series_);
  in.get(samples_);
  in.get(pair_density_);
  in.get(seen_);
}

}  // namespace enskog
