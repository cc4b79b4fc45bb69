#include "enskog/init/initial_state.hpp"

#include <cmath>
#include <functional>
#include <map>
#include <random>

#include "enskog/core/error.hpp"
#include "enskog/core/names.hpp"
#include "enskog/core/rng.hpp"
#include "enskog/init/lubachevsky_stillinger.hpp"
#include "enskog/init/random_packing.hpp"

namespace enskog {

namespace {

using Placer = std::function<void(System&, std::uint64_t seed)>;

const std::map<std::string, Placer>& registry() {
  static const std::map<std::string, Placer> placers = {
      {"fcc", [](System& s, std::uint64_t) { place_fcc(s); }},
      // Random starts: Lubachevsky-Stillinger compression ("random", also under its own
      // name), or the faster soft compression, whose states have 4-14 times as many
      // near-contacts as an equilibrium hard-sphere fluid (README, "Initial states").
      {"random", [](System& s, std::uint64_t seed) { compress_lubachevsky_stillinger(s, seed); }},
      {"lubachevsky_stillinger", [](System& s, std::uint64_t seed) { compress_lubachevsky_stillinger(s, seed); }},
      {"soft_compression", [](System& s, std::uint64_t seed) { place_random(s, seed); }},
  };
  return placers;
}

}  // namespace

std::vector<std::string> init_names() { return names_of(registry()); }

bool is_fcc_count(std::size_t n) {
  const auto c = static_cast<std::size_t>(std::llround(std::cbrt(static_cast<double>(n) / 4.0)));
  return 4 * c * c * c == n;
}

System make_positions(const std::string& init, std::size_t n, double phi, double diameter, std::uint64_t seed) {
  System system;
  system.diameter = diameter;
  system.particles.resize(n);
  system.box = Box(box_length_for(n, phi, diameter));
  const auto it = registry().find(init);
  if (it == registry().end())
    throw Error("system.init", "\"" + init + "\"", "must be one of " + quoted_list(init_names()));
  it->second(system, seed);
  return system;
}

void place_fcc(System& system) {
  const std::size_t n = system.size();
  if (!is_fcc_count(n))
    throw Error("system.n_particles", std::to_string(n), "an FCC start needs N = 4 c^3 (32, 108, 256, 500, 864, ...)");
  const auto c = static_cast<std::size_t>(std::llround(std::cbrt(static_cast<double>(n) / 4.0)));
  const double a = system.box.length() / static_cast<double>(c);
  static constexpr double basis[4][3] = {
      {0.25, 0.25, 0.25}, {0.75, 0.75, 0.25}, {0.75, 0.25, 0.75}, {0.25, 0.75, 0.75}};
  std::size_t k = 0;
  for (std::size_t iz = 0; iz < c; ++iz)
    for (std::size_t iy = 0; iy < c; ++iy)
      for (std::size_t ix = 0; ix < c; ++ix)
        for (const auto& b : basis)
          system.particles.set_position(k++,
                                        {(static_cast<double>(ix) + b[0]) * a, (static_cast<double>(iy) + b[1]) * a,
                                         (static_cast<double>(iz) + b[2]) * a});
}

void place_random(System& system, std::uint64_t seed) {
  auto rng = make_rng(seed, RngStream::positions);
  compress_random_packing(system, rng);
}

void assign_maxwell_velocities(System& system, double target, std::uint64_t seed) {
  auto rng = make_rng(seed, RngStream::velocities);
  std::normal_distribution<double> gauss(0.0, std::sqrt(target / system.mass));
  auto& p = system.particles;
  for (std::size_t i = 0; i < p.size(); ++i) p.set_velocity(i, {gauss(rng), gauss(rng), gauss(rng)});
  const Vec3 mean = total_momentum(system) * (1.0 / (system.mass * static_cast<double>(p.size())));
  for (std::size_t i = 0; i < p.size(); ++i) p.set_velocity(i, p.velocity(i) - mean);
  const double t = temperature(system);
  const double scale = t > 0.0 ? std::sqrt(target / t) : 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) p.set_velocity(i, p.velocity(i) * scale);
}

}  // namespace enskog
