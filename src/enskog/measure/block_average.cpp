#include "enskog/measure/block_average.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace enskog {

BlockEstimate block_average(std::span<const double> series, std::size_t min_blocks) {
  BlockEstimate est;
  est.samples = series.size();
  if (series.empty()) return est;
  est.mean = std::accumulate(series.begin(), series.end(), 0.0) / static_cast<double>(series.size());
  std::vector<double> level(series.begin(), series.end());
  std::size_t block = 1;
  est.blocks = level.size();
  while (level.size() >= std::max<std::size_t>(min_blocks, 2)) {
    const auto m = static_cast<double>(level.size());
    double var = 0.0;
    for (const double v : level) var += (v - est.mean) * (v - est.mean);
    var /= (m - 1.0);
    const double se = std::sqrt(var / m);
    if (se >= est.stderr_) {
      est.stderr_ = se;
      est.block_length = block;
      est.blocks = level.size();
    }
    std::vector<double> next(level.size() / 2);
    for (std::size_t k = 0; k < next.size(); ++k) next[k] = 0.5 * (level[2 * k] + level[2 * k + 1]);
    level.swap(next);
    block *= 2;
  }
  return est;
}

}  // namespace enskog
