#include "enskog/analysis/bond_order.hpp"

#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "enskog/core/error.hpp"
#include "enskog/neighbor/cell_list.hpp"
#include "enskog/neighbor/periodic_shift.hpp"

namespace enskog {

namespace {

constexpr int l = 6;
// Y6m for m = 0..6 only: Y6,-m = (-1)^m conj(Y6m), so the rotational invariants sum
// |q60|^2 + 2 sum_{m>0} |q6m|^2 (and alike for dot products).
using Harmonics = std::array<std::complex<double>, l + 1>;

// Y6m(theta, phi) of a unit vector u, by the recurrences of the associated Legendre
// functions P_l^m(cos theta) (Condon-Shortley phase) with the normalisation
// sqrt((2l+1)/(4 pi) (l-m)!/(l+m)!).
Harmonics spherical_harmonics(const Vec3& u) {
  const double x = std::clamp(u.z, -1.0, 1.0);
  const double s = std::sqrt(std::max(0.0, 1.0 - x * x));
  const std::complex<double> e_phi = s > 0.0 ? std::complex<double>(u.x, u.y) / s : std::complex<double>(1.0, 0.0);
  Harmonics y{};
  double p_mm = 1.0;  // P_m^m
  std::complex<double> phase = 1.0;
  for (int m = 0; m <= l; ++m) {
    if (m > 0) {
      p_mm *= -(2.0 * m - 1.0) * s;
      phase *= e_phi;
    }
    // P_l^m from P_m^m upwards in degree.
    double p_prev = p_mm;
    double p = m == l ? p_mm : x * (2.0 * m + 1.0) * p_mm;
    for (int k = m + 2; k <= l; ++k) {
      const double next = ((2.0 * k - 1.0) * x * p - (k + m - 1.0) * p_prev) / (k - m);
      p_prev = p;
      p = next;
    }
    double ratio = 1.0;  // (l-m)!/(l+m)!
    for (int k = l - m + 1; k <= l + m; ++k) ratio /= k;
    y[m] = std::sqrt((2.0 * l + 1.0) / (4.0 * std::numbers::pi) * ratio) * p * phase;
  }
  return y;
}

double invariant_dot(const Harmonics& a, const Harmonics& b) {
  double sum = (a[0] * std::conj(b[0])).real();
  for (int m = 1; m <= l; ++m) sum += 2.0 * (a[m] * std::conj(b[m])).real();
  return sum;
}

}  // namespace

BondOrder bond_order(const System& system, const BondOrderSettings& settings) {
  const double cutoff = settings.cutoff_over_diameter * system.diameter;
  const double length = system.box.length();
  if (length < 2.0 * cutoff) {
    throw Error("bond order: the box (L = " + std::to_string(length) + ") must be at least twice the bond cutoff (" +
                std::to_string(cutoff) + ")");
  }
  System wrapped = system;  // the pair search wants positions in the box
  wrap_positions(wrapped);
  const std::size_t n = wrapped.size();
  const auto shifts = shift_table(length);
  std::vector<Harmonics> q(n, Harmonics{});
  std::vector<int> bonds(n, 0);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  Harmonics total{};
  find_pairs(wrapped, cutoff, [&](std::uint32_t i, std::uint32_t j, std::uint32_t shift) {
    const Vec3 r = wrapped.particles.position(i) - wrapped.particles.position(j) + shifts[shift];
    const double norm = std::sqrt(dot(r, r));
    if (norm <= 0.0) return;
    const Harmonics y = spherical_harmonics(r * (1.0 / norm));
    // r_ji = -r_ij: Y6m(-u) = (-1)^6 Y6m(u) = Y6m(u), so both ends get the same term.
    for (int m = 0; m <= l; ++m) {
      q[i][m] += y[m];
      q[j][m] += y[m];
      total[m] += 2.0 * y[m];
    }
    ++bonds[i];
    ++bonds[j];
    pairs.emplace_back(i, j);
  });
  BondOrder result;
  std::size_t bond_ends = 0;
  for (std::size_t i = 0; i < n; ++i) {
    bond_ends += static_cast<std::size_t>(bonds[i]);
    if (bonds[i] > 0) {
      for (auto& c : q[i]) c /= static_cast<double>(bonds[i]);
    }
  }
  if (bond_ends == 0) return result;
  for (auto& c : total) c /= static_cast<double>(bond_ends);
  result.q6_global = std::sqrt(4.0 * std::numbers::pi / (2.0 * l + 1.0) * invariant_dot(total, total));
  result.mean_bonds = static_cast<double>(bond_ends) / static_cast<double>(n);
  std::vector<double> norm(n);
  for (std::size_t i = 0; i < n; ++i) norm[i] = std::sqrt(invariant_dot(q[i], q[i]));
  std::vector<int> connections(n, 0);
  for (const auto& [i, j] : pairs) {
    if (norm[i] <= 0.0 || norm[j] <= 0.0) continue;
    if (invariant_dot(q[i], q[j]) / (norm[i] * norm[j]) > settings.connection_threshold) {
      ++connections[i];
      ++connections[j];
    }
  }
  std::size_t crystal = 0;
  for (const int c : connections) crystal += c >= settings.connections_for_crystal ? 1U : 0U;
  result.crystal_fraction = static_cast<double>(crystal) / static_cast<double>(n);
  return result;
}

}  // namespace enskog
