// y3 from the pair distribution, an independent check of the virial's cohesive part
// (eq 28): pair distances are binned finely near contact at every `every`-th measured
// sample (measure.cohesive_rdf_every, default 10: at every sample of a run sampled every
// 100 steps it would cost 11 % of the run), and
//   y3 = (2 pi (N - 1) / (3 V T)) int r^3 F_vdW(r) g(r) dr
// is summed bin by bin with g constant across a bin and the force law's exact integral
// int r^3 F dr over it. That is y3 = (1 / (N T)) sum_b c_b I_b / (r_hi^3 - r_lo^3), c_b
// the pairs in bin b, I_b = int_b r^3 F dr. Bins: linear in the overlap (width 2e-4 d, out
// to run.max_overlap, where F is the constant saturated force), one bin 0 < Z < Z0, and
// log-spaced bins from Z0 to the vdW range (where F = -a / Z^2). Soft spheres with
// cohesion; OUT/cohesive_rdf.csv (r_lo, r_hi, g) and summary.json's
// "y_cohesive_from_rdf" {mean, stderr}. Only reads the System.
#pragma once

#include <cstdint>
#include <vector>

#include "enskog/contact/hamaker.hpp"
#include "enskog/measure/observer.hpp"

namespace enskog {

class CohesiveRdfObserver final : public Observer {
 public:
  // Every `every`-th measured sample (a pair search and a copy of the System each).
  CohesiveRdfObserver(const HamakerCohesion& cohesion, double max_overlap_over_d, int every);
  void observe(const Sample& sample) override;
  void finish(const std::filesystem::path& dir, nlohmann::json& summary) override;
  void save_state(CheckpointWriter& out) override;
  void restore_state(CheckpointReader& in) override;

  static constexpr const char* file = "cohesive_rdf.csv";
  [[nodiscard]] const std::vector<double>& edges() const { return edges_; }  // in r

 private:
  HamakerCohesion cohesion_;
  std::vector<double> edges_;   // bin edges in r, increasing
  std::vector<double> weight_;  // I_b / (r_hi^3 - r_lo^3)
  std::vector<double> counts_;  // pairs per bin, summed over the samples
  std::vector<double> series_;  // y3 of each sample
  std::uint64_t samples_ = 0;
  int every_ = 1;
  std::uint64_t seen_ = 0;     // measured samples offered
  double pair_density_ = 0.0;  // N (N - 1) / (2 V)
};

}  // namespace enskog
