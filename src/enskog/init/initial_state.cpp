#include "enskog/init/initial_state.hpp"

#include <fmt/format.h>

#include <cmath>
#include <functional>
#include <map>
#include <random>

#include "enskog/core/error.hpp"
#include "enskog/core/names.hpp"
#include "enskog/core/rng.hpp"
#include "enskog/init/lubachevsky_stillinger.hpp"
#include "enskog/init/random_packing.hpp"
#include "enskog/neighbor/cell_list.hpp"
#include "enskog/neighbor/periodic_shift.hpp"
#include "enskog/serial/snapshot_files.hpp"

namespace enskog {

namespace {

// Fills the positions of the system (size, box and diameter set); returns whether it
// also set the velocities.
using Placer = std::function<bool(System&, const InitOptions&)>;

const std::map<std::string, Placer>& registry() {
  static const std::map<std::string, Placer> placers = {
      {"fcc",
       [](System& s, const InitOptions&) {
         place_fcc(s);
         return false;
       }},
      // Random starts: Lubachevsky-Stillinger compression ("random", also under its own
      // name), or the faster soft compression, whose states have 4-14 times as many
      // near-contacts as an equilibrium hard-sphere fluid (docs/config.md, "Initial states").
      {"random",
       [](System& s, const InitOptions& o) {
         compress_lubachevsky_stillinger(s, o.seed);
         return false;
       }},
      {"lubachevsky_stillinger",
       [](System& s, const InitOptions& o) {
         compress_lubachevsky_stillinger(s, o.seed);
         return false;
       }},
      {"soft_compression",
       [](System& s, const InitOptions& o) {
         place_random(s, o.seed);
         return false;
       }},
      // The last frame of an extended XYZ file (an enskog snapshot, or any with a cubic
      // Lattice and a pos column).
      {"file", [](System& s, const InitOptions& o) { return place_from_file(s, o.file, o.hard_spheres); }},
  };
  return placers;
}

}  // namespace

std::vector<std::string> init_names() { return names_of(registry()); }

bool is_fcc_count(std::size_t n) {
  const auto c = static_cast<std::size_t>(std::llround(std::cbrt(static_cast<double>(n) / 4.0)));
  return 4 * c * c * c == n;
}

InitialState make_initial_state(const std::string& init, std::size_t n, double phi, double diameter,
                                const InitOptions& options) {
  InitialState state;
  System& system = state.system;
  system.diameter = diameter;
  system.particles.resize(n);
  system.box = Box(box_length_for(n, phi, diameter));
  const auto it = registry().find(init);
  if (it == registry().end())
    throw Error("system.init", "\"" + init + "\"", "must be one of " + quoted_list(init_names()));
  state.has_velocities = it->second(system, options);
  return state;
}

System make_positions(const std::string& init, std::size_t n, double phi, double diameter, std::uint64_t seed) {
  InitOptions options;
  options.seed = seed;
  return make_initial_state(init, n, phi, diameter, options).system;
}

bool place_from_file(System& system, const std::filesystem::path& file, bool hard_spheres) {
  const std::string key = "system.init_file";
  const std::string value = fmt::format("\"{}\"", file.string());
  if (file.empty()) throw Error(key, "\"\"", "must name an extended XYZ file when system.init = \"file\"");
  XyzFrame frame;
  try {
    frame = read_last_xyz_frame(file);
  } catch (const Error& e) {
    std::string what = e.what();  // "PATH line K: ..." -> "line K: ..." (the key names the path)
    if (what.rfind(file.string() + " ", 0) == 0) what.erase(0, file.string().size() + 1);
    throw Error(key, value, what);
  }
  const auto where = [&] { return fmt::format("the frame at line {}", frame.line); };
  const std::size_t n = system.size();
  if (frame.positions.size() != n) {
    throw Error(key, value,
                fmt::format("{} has {} particles, but system.n_particles = {}", where(), frame.positions.size(), n));
  }
  const double length = system.box.length();
  if (std::fabs(frame.box_length - length) > 1e-6 * length) {
    throw Error(key, value,
                fmt::format("{} has the box length L = {:.17g}, but system.n_particles = {} and system.phi = {:.17g} "
                            "give L = {:.17g} (the phi of that box is {:.17g})",
                            where(), frame.box_length, n, system.packing_fraction(), length,
                            system.packing_fraction() * std::pow(length / frame.box_length, 3)));
  }
  if (frame.radii) {
    for (std::size_t i = 0; i < n; ++i) {
      const double r = (*frame.radii)[i];
      if (std::fabs(r - 0.5 * system.diameter) > 1e-9 * system.diameter) {
        throw Error(key, value,
                    fmt::format("{}: particle id {} has radius {:.17g}, but enskog's spheres have radius {:.17g}",
                                where(), i, r, 0.5 * system.diameter));
      }
    }
  }
  auto& p = system.particles;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& r = frame.positions[i];
    if (r.x < -length || r.x > 2.0 * length || r.y < -length || r.y > 2.0 * length || r.z < -length ||
        r.z > 2.0 * length) {
      throw Error(key, value,
                  fmt::format("{}: particle id {} at ({:.17g}, {:.17g}, {:.17g}) lies more than a box length "
                              "outside the box [0, {:.17g})",
                              where(), i, r.x, r.y, r.z, length));
    }
    p.set_position(i, r);  // the store is in id order: particles.id[i] = i
    if (frame.velocities) p.set_velocity(i, (*frame.velocities)[i]);
  }
  if (hard_spheres) {
    // A pair closer than d beyond a tolerance would overlap for ever in the hard model.
    System wrapped = system;
    wrap_positions(wrapped);
    const auto& w = wrapped.particles;
    const auto shifts = shift_table(length);
    const double limit = system.diameter * (1.0 - 1e-6);
    double closest = system.diameter;
    std::uint32_t a = 0, b = 0;
    find_pairs(wrapped, system.diameter, [&](std::uint32_t i, std::uint32_t j, std::uint32_t shift) {
      const Vec3& s = shifts[shift];
      const double dx = w.x[i] - w.x[j] + s.x;
      const double dy = w.y[i] - w.y[j] + s.y;
      const double dz = w.z[i] - w.z[j] + s.z;
      const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
      if (r < closest) {
        closest = r;
        a = w.id[i];
        b = w.id[j];
      }
    });
    if (closest < limit) {
      throw Error(key, value,
                  fmt::format("{}: particles {} and {} overlap by {:.3g} d (more than 1e-6 d allowed for "
                              "system.model = \"hard\"); a soft-sphere state needs system.model = \"soft\"",
                              where(), std::min(a, b), std::max(a, b), 1.0 - closest / system.diameter));
    }
  }
  return frame.velocities.has_value();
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
