#include "enskog/analysis/cohesive_structure.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <numeric>

#include "enskog/core/error.hpp"
#include "enskog/neighbor/cell_list.hpp"

namespace enskog::analysis {

namespace {

std::size_t root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];  // path halving
    i = parent[i];
  }
  return i;
}

}  // namespace

ClusterCensus bonded_clusters(const System& system, double bond_distance) {
  if (!(bond_distance > 0.0) || 2.0 * bond_distance > system.box.length())
    throw Error("cluster bond distance " + std::to_string(bond_distance) +
                ": must be in (0, L/2 = " + std::to_string(0.5 * system.box.length()) + "]");
  System wrapped = system;  // the pair search wants positions in the box
  wrap_positions(wrapped);
  const std::size_t n = wrapped.size();
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  find_pairs(wrapped, bond_distance, [&](std::uint32_t i, std::uint32_t j, std::uint32_t) {
    const std::size_t a = root(parent, i);
    const std::size_t b = root(parent, j);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  });
  std::vector<std::size_t> count(n, 0);
  for (std::size_t i = 0; i < n; ++i) ++count[root(parent, i)];
  ClusterCensus census;
  double sum_squares = 0.0;
  for (const std::size_t c : count) {
    if (c == 0) continue;
    census.sizes.push_back(c);
    census.largest = std::max(census.largest, c);
    sum_squares += static_cast<double>(c) * static_cast<double>(c);
  }
  census.mean_size_of_a_particle = n > 0 ? sum_squares / static_cast<double>(n) : 0.0;
  return census;
}

double structure_factor_at_smallest_k(const System& system) {
  const double k = 2.0 * std::numbers::pi / system.box.length();
  const auto& p = system.particles;
  const ParticleArray* axes[3] = {&p.x, &p.y, &p.z};
  double sum = 0.0;
  for (const auto* coordinate : axes) {
    std::complex<double> rho = 0.0;
    for (const double x : *coordinate) rho += std::polar(1.0, k * x);
    sum += std::norm(rho);
  }
  return sum / (3.0 * static_cast<double>(system.size()));
}

double local_over_global_temperature(const System& system, int cells_per_side) {
  if (cells_per_side < 1) throw Error("cells per side " + std::to_string(cells_per_side) + ": must be >= 1");
  const double length = system.box.length();
  const auto& p = system.particles;
  const std::size_t n = system.size();
  const std::size_t cells = static_cast<std::size_t>(cells_per_side) * cells_per_side * cells_per_side;
  std::vector<double> count(cells, 0.0), sum_v(3 * cells, 0.0), sum_v2(cells, 0.0);
  const auto cell_of = [&](double x) {
    const double u = x / length - std::floor(x / length);
    return std::min(static_cast<int>(u * cells_per_side), cells_per_side - 1);
  };
  std::vector<std::size_t> cell(n);
  double global_v2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t c =
        (static_cast<std::size_t>(cell_of(p.x[i])) * cells_per_side + cell_of(p.y[i])) * cells_per_side +
        cell_of(p.z[i]);
    cell[i] = c;
    count[c] += 1.0;
    sum_v[3 * c] += p.vx[i];
    sum_v[3 * c + 1] += p.vy[i];
    sum_v[3 * c + 2] += p.vz[i];
    const double v2 = p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i];
    sum_v2[c] += v2;
    global_v2 += v2;
  }
  // T_c = m (sum v^2 - |sum v|^2 / n_c) / (3 (n_c - 1)); weighted by n_c.
  double weighted = 0.0;
  double weight = 0.0;
  for (std::size_t c = 0; c < cells; ++c) {
    if (count[c] < 2.0) continue;
    const double s2 =
        sum_v[3 * c] * sum_v[3 * c] + sum_v[3 * c + 1] * sum_v[3 * c + 1] + sum_v[3 * c + 2] * sum_v[3 * c + 2];
    const double t = system.mass * (sum_v2[c] - s2 / count[c]) / (3.0 * (count[c] - 1.0));
    weighted += count[c] * t;
    weight += count[c];
  }
  const double global_t = system.mass * global_v2 / (3.0 * static_cast<double>(n));
  return weight > 0.0 && global_t > 0.0 ? weighted / weight / global_t : 0.0;
}

}  // namespace enskog::analysis
