#include "enskog/measure/velocity_histogram_observer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

#include "enskog/core/error.hpp"

namespace enskog {

VelocityHistogramObserver::VelocityHistogramObserver(std::vector<double> times, int bins, double mass)
    : times_(std::move(times)), bins_(bins), mass_(mass) {
  std::sort(times_.begin(), times_.end());
}

void VelocityHistogramObserver::observe(const Sample& sample) {
  // 1e-9 of slack so that requested times that are exact multiples of dt are hit
  // despite round-off in the accumulated time.
  if (next_ >= times_.size() || sample.time + 1e-9 < times_[next_]) return;
  const auto& p = sample.system->particles;
  const double sigma = std::sqrt(sample.temperature / sample.system->mass);
  Histogram h{times_[next_], sample.time, sample.temperature, 5.0 * sigma, {}, {}, {}};
  const auto nb = static_cast<std::size_t>(bins_);
  h.px.assign(nb, 0.0);
  h.py.assign(nb, 0.0);
  h.pz.assign(nb, 0.0);
  const double width = 2.0 * h.v_max / static_cast<double>(nb);
  const double weight = 1.0 / (static_cast<double>(p.size()) * width);
  const auto add = [&](std::vector<double>& hist, double v) {
    const double k = std::floor((v + h.v_max) / width);
    if (k >= 0.0 && k < static_cast<double>(nb)) hist[static_cast<std::size_t>(k)] += weight;
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    add(h.px, p.vx[i]);
    add(h.py, p.vy[i]);
    add(h.pz, p.vz[i]);
  }
  taken_.push_back(std::move(h));
  while (next_ < times_.size() && times_[next_] <= sample.time + 1e-9) ++next_;
}

void VelocityHistogramObserver::save_state(CheckpointWriter& out) {
  out.tag("velocity_histograms");
  out.put(static_cast<std::uint64_t>(next_));
  out.put(static_cast<std::uint64_t>(taken_.size()));
  for (const auto& h : taken_) {
    out.put(h.requested_time);
    out.put(h.time);
    out.put(h.temperature);
    out.put(h.v_max);
    out.put(h.px);
    out.put(h.py);
    out.put(h.pz);
  }
}

void VelocityHistogramObserver::restore_state(CheckpointReader& in) {
  in.expect_tag("velocity_histograms");
  next_ = in.get<std::uint64_t>();
  const auto taken = in.get<std::uint64_t>();
  if (next_ > times_.size() || taken > times_.size()) in.fail("more velocity histograms than requested times");
  taken_.assign(taken, Histogram{});
  const auto bins = static_cast<std::size_t>(bins_);
  for (auto& h : taken_) {
    in.get(h.requested_time);
    in.get(h.time);
    in.get(h.temperature);
    in.get(h.v_max);
    in.get_sized(h.px, bins, "a velocity histogram");
    in.get_sized(h.py, bins, "a velocity histogram");
    in.get_sized(h.pz, bins, "a velocity histogram");
  }
}

void VelocityHistogramObserver::finish(const std::filesystem::path& dir, nlohmann::json& summary) {
  if (times_.empty()) return;
  const auto path = dir / "velocity_histograms.csv";
  std::ofstream out(path);
  if (!out) throw Error("cannot write " + path.string());
  out << "requested_t,t,T,v,pdf_vx,pdf_vy,pdf_vz,maxwell\n";
  nlohmann::json taken = nlohmann::json::array();
  for (const auto& h : taken_) {
    const double width = 2.0 * h.v_max / static_cast<double>(h.px.size());
    for (std::size_t k = 0; k < h.px.size(); ++k) {
      const double v = -h.v_max + (static_cast<double>(k) + 0.5) * width;
      const double var = h.temperature / mass_;  // Maxwellian of the same T
      const double gauss = std::exp(-v * v / (2.0 * var)) / std::sqrt(2.0 * std::numbers::pi * var);
      out << fmt::format("{:g},{:.6f},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n", h.requested_time, h.time,
                         h.temperature, v, h.px[k], h.py[k], h.pz[k], gauss);
    }
    taken.push_back({{"requested_t", h.requested_time}, {"t", h.time}, {"T", h.temperature}});
  }
  summary["velocity_histograms"] = {{"file", "velocity_histograms.csv"}, {"taken", taken}};
}

}  // namespace enskog
