#include "enskog/serial/snapshot_files.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <numeric>
#include <sstream>
#include <string_view>

#include "enskog/core/error.hpp"

namespace enskog {

namespace {

// Store indices in id order (ids are 0 .. N-1, but fall back to a sort if not).
std::vector<std::size_t> id_order(const Particles& p) {
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  return order;
}

}  // namespace

std::string format_xyz_frame(const System& system) {
  const auto& p = system.particles;
  const double length = system.box.length();
  const double radius = 0.5 * system.diameter;
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out), "{}\n", p.size());
  fmt::format_to(std::back_inserter(out),
                 "Lattice=\"{0:.17g} 0 0 0 {0:.17g} 0 0 0 {0:.17g}\" "
                 "Properties=species:S:1:pos:R:3:radius:R:1:velo:R:3:id:I:1 Time={1:.17g} pbc=\"T T T\"\n",
                 length, system.time);
  for (const std::size_t i : id_order(p)) {
    fmt::format_to(std::back_inserter(out), "P {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {}\n", p.x[i],
                   p.y[i], p.z[i], radius, p.vx[i], p.vy[i], p.vz[i], p.id[i]);
  }
  return fmt::to_string(out);
}

std::string format_vtp(const System& system) {
  const auto& p = system.particles;
  const auto order = id_order(p);
  const std::size_t n = p.size();
  fmt::memory_buffer out;
  const auto put = [&]<class... Args>(fmt::format_string<Args...> format, Args&&... args) {
    fmt::format_to(std::back_inserter(out), format, std::forward<Args>(args)...);
  };
  put("<?xml version=\"1.0\"?>\n");
  put("<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n");
  put("  <PolyData>\n");
  put("    <FieldData>\n");
  put("      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
      "format=\"ascii\">{:.17g}</DataArray>\n",
      system.time);
  put("      <DataArray type=\"Float64\" Name=\"BoxLength\" NumberOfTuples=\"1\" "
      "format=\"ascii\">{:.17g}</DataArray>\n",
      system.box.length());
  put("    </FieldData>\n");
  put("    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"0\" NumberOfStrips=\"0\" "
      "NumberOfPolys=\"0\">\n",
      n, n);
  put("      <Points>\n");
  put("        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" format=\"ascii\">\n");
  for (const std::size_t i : order) put("          {:.17g} {:.17g} {:.17g}\n", p.x[i], p.y[i], p.z[i]);
  put("        </DataArray>\n");
  put("      </Points>\n");
  put("      <PointData Scalars=\"radius\" Vectors=\"velocity\">\n");
  put("        <DataArray type=\"Float64\" Name=\"radius\" format=\"ascii\">\n");
  const double radius = 0.5 * system.diameter;
  for (std::size_t k = 0; k < n; ++k) put("          {:.17g}\n", radius);
  put("        </DataArray>\n");
  put("        <DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" format=\"ascii\">\n");
  for (const std::size_t i : order) put("          {:.17g} {:.17g} {:.17g}\n", p.vx[i], p.vy[i], p.vz[i]);
  put("        </DataArray>\n");
  put("        <DataArray type=\"Int64\" Name=\"id\" format=\"ascii\">\n");
  for (const std::size_t i : order) put("          {}\n", p.id[i]);
  put("        </DataArray>\n");
  put("      </PointData>\n");
  // One vertex cell per point, so that ParaView draws the points without a filter.
  put("      <Verts>\n");
  put("        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
  for (std::size_t k = 0; k < n; ++k) put("          {}\n", k);
  put("        </DataArray>\n");
  put("        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
  for (std::size_t k = 0; k < n; ++k) put("          {}\n", k + 1);
  put("        </DataArray>\n");
  put("      </Verts>\n");
  put("    </Piece>\n");
  put("  </PolyData>\n");
  put("</VTKFile>\n");
  return fmt::to_string(out);
}

std::string format_pvd(const std::vector<PvdEntry>& entries) {
  fmt::memory_buffer out;
  const auto put = [&]<class... Args>(fmt::format_string<Args...> format, Args&&... args) {
    fmt::format_to(std::back_inserter(out), format, std::forward<Args>(args)...);
  };
  put("<?xml version=\"1.0\"?>\n");
  put("<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n");
  put("  <Collection>\n");
  for (const auto& e : entries)
    put("    <DataSet timestep=\"{:.17g}\" group=\"\" part=\"0\" file=\"{}\"/>\n", e.time, e.file);
  put("  </Collection>\n");
  put("</VTKFile>\n");
  return fmt::to_string(out);
}

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split_whitespace(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    const std::size_t start = i;
    while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    if (i > start) out.push_back(s.substr(start, i - start));
  }
  return out;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (auto& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

class XyzParser {
 public:
  XyzParser(std::string text, std::string where) : text_(std::move(text)), where_(std::move(where)) {
    std::size_t start = 0;
    while (start < text_.size()) {
      const std::size_t end = text_.find('\n', start);
      const std::size_t stop = end == std::string::npos ? text_.size() : end;
      std::string_view line(text_.data() + start, stop - start);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      lines_.push_back(line);
      start = stop + 1;
    }
  }

  [[noreturn]] void fail(std::size_t line, const std::string& what) const {
    throw Error(fmt::format("{} line {}: {}", where_, line + 1, what));
  }

  XyzFrame last_frame() {
    std::size_t end = lines_.size();
    while (end > 0 && trim(lines_[end - 1]).empty()) --end;  // blank lines at the end of the file
    if (end == 0) fail(0, "empty file (expected extended XYZ: a particle count, a comment line, the particles)");
    std::size_t last = 0;
    std::size_t n_last = 0;
    for (std::size_t i = 0; i < end;) {
      const std::size_t n = count_at(i);
      if (i + 2 + n > end) {
        fail(end - 1, fmt::format("the frame of {} particles that starts at line {} is cut short: it has {} of its "
                                  "{} particle lines",
                                  n, i + 1, end > i + 2 ? end - i - 2 : 0, n));
      }
      last = i;
      n_last = n;
      i += 2 + n;
    }
    return parse_frame(last, n_last);
  }

 private:
  std::size_t count_at(std::size_t i) const {
    const auto s = trim(lines_[i]);
    std::size_t n = 0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), n);
    if (s.empty() || ec != std::errc() || ptr != s.data() + s.size() || n == 0) {
      fail(i, fmt::format("expected the particle count of a frame (a positive integer), found '{}'",
                          std::string(s.substr(0, 60))));
    }
    return n;
  }

  // key=value pairs of the comment line; values may be "quoted".
  std::vector<std::pair<std::string, std::string>> header_pairs(std::size_t i) const {
    std::vector<std::pair<std::string, std::string>> pairs;
    const std::string_view s = lines_[i];
    std::size_t k = 0;
    while (k < s.size()) {
      while (k < s.size() && std::isspace(static_cast<unsigned char>(s[k]))) ++k;
      if (k >= s.size()) break;
      const std::size_t key_start = k;
      while (k < s.size() && s[k] != '=' && !std::isspace(static_cast<unsigned char>(s[k]))) ++k;
      std::string key(s.substr(key_start, k - key_start));
      std::string value;
      if (k < s.size() && s[k] == '=') {
        ++k;
        if (k < s.size() && s[k] == '"') {
          const std::size_t close = s.find('"', k + 1);
          if (close == std::string_view::npos) fail(i, "unterminated quoted value of " + key);
          value = std::string(s.substr(k + 1, close - k - 1));
          k = close + 1;
        } else {
          const std::size_t value_start = k;
          while (k < s.size() && !std::isspace(static_cast<unsigned char>(s[k]))) ++k;
          value = std::string(s.substr(value_start, k - value_start));
        }
      }
      pairs.emplace_back(lower(key), value);
    }
    return pairs;
  }

  double number(std::size_t line, std::string_view token, const char* what) const {
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
    if (ec != std::errc() || ptr != token.data() + token.size() || !std::isfinite(v)) {
      fail(line, fmt::format("{} '{}' is not a finite number", what, std::string(token.substr(0, 40))));
    }
    return v;
  }

  XyzFrame parse_frame(std::size_t first, std::size_t n) const {
    XyzFrame frame;
    frame.line = first + 1;
    const std::size_t header = first + 1;
    std::optional<std::string> lattice;
    std::string properties = "species:S:1:pos:R:3";
    for (const auto& [key, value] : header_pairs(header)) {
      if (key == "lattice") lattice = value;
      if (key == "properties") properties = value;
      if (key == "time") frame.time = number(header, value, "Time");
    }
    if (!lattice) fail(header, "no Lattice=\"L 0 0 0 L 0 0 0 L\" (enskog needs the periodic box)");
    const auto cell = split_whitespace(*lattice);
    if (cell.size() != 9) fail(header, "Lattice must have 9 numbers, has " + std::to_string(cell.size()));
    double m[9];
    for (int k = 0; k < 9; ++k) m[k] = number(header, cell[static_cast<std::size_t>(k)], "a Lattice entry");
    const double length = m[0];
    const bool cubic = length > 0.0 && m[4] == length && m[8] == length && m[1] == 0.0 && m[2] == 0.0 && m[3] == 0.0 &&
                       m[5] == 0.0 && m[6] == 0.0 && m[7] == 0.0;
    if (!cubic) fail(header, "Lattice=\"" + *lattice + "\" is not a cube \"L 0 0 0 L 0 0 0 L\" with L > 0");
    frame.box_length = length;

    // Properties=name:type:count:... -> the first column of pos, velo, radius, id.
    const auto fields = [&] {
      std::vector<std::string> f;
      std::stringstream s(properties);
      std::string item;
      while (std::getline(s, item, ':')) f.push_back(item);
      return f;
    }();
    if (fields.size() % 3 != 0 || fields.empty())
      fail(header, "Properties=" + properties + " is not name:type:count:...");
    std::size_t columns = 0;
    long pos = -1, velo = -1, radius = -1, id = -1;
    for (std::size_t k = 0; k < fields.size(); k += 3) {
      const std::string name = lower(fields[k]);
      const std::string type = fields[k + 1];
      std::size_t count = 0;
      const auto [ptr, ec] = std::from_chars(fields[k + 2].data(), fields[k + 2].data() + fields[k + 2].size(), count);
      if (ec != std::errc() || ptr != fields[k + 2].data() + fields[k + 2].size() || count == 0 ||
          (type != "S" && type != "R" && type != "I" && type != "L")) {
        fail(header, "Properties=" + properties + ": bad entry " + fields[k] + ":" + type + ":" + fields[k + 2]);
      }
      const auto want = [&](long& where, const char* t, std::size_t c) {
        if (type != t || count != c)
          fail(header, fmt::format("Properties: {} must be {}:{}:{}", fields[k], fields[k], t, c));
        where = static_cast<long>(columns);
      };
      if (name == "pos") want(pos, "R", 3);
      if (name == "velo") want(velo, "R", 3);
      if (name == "radius") want(radius, "R", 1);
      if (name == "id") want(id, "I", 1);
      columns += count;
    }
    if (pos < 0) fail(header, "Properties=" + properties + " has no pos:R:3 column");

    frame.positions.assign(n, Vec3{});
    if (velo >= 0) frame.velocities.emplace(n, Vec3{});
    if (radius >= 0) frame.radii.emplace(n, 0.0);
    std::vector<char> seen(n, 0);
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t line = header + 1 + k;
      const auto tokens = split_whitespace(lines_[line]);
      if (tokens.size() != columns) {
        fail(line, fmt::format("expected {} columns (Properties={}), found {}", columns, properties, tokens.size()));
      }
      std::size_t slot = k;
      if (id >= 0) {
        const auto t = tokens[static_cast<std::size_t>(id)];
        long long v = -1;
        const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
        if (ec != std::errc() || ptr != t.data() + t.size() || v < 0 || static_cast<std::size_t>(v) >= n) {
          fail(line, fmt::format("id '{}' is not an integer in [0, {}]", std::string(t.substr(0, 40)), n - 1));
        }
        slot = static_cast<std::size_t>(v);
      }
      if (seen[slot] != 0) fail(line, fmt::format("id {} appears twice", slot));
      seen[slot] = 1;
      const auto col = [&](long c, int off) { return tokens[static_cast<std::size_t>(c + off)]; };
      frame.positions[slot] = {number(line, col(pos, 0), "x"), number(line, col(pos, 1), "y"),
                               number(line, col(pos, 2), "z")};
      if (velo >= 0) {
        (*frame.velocities)[slot] = {number(line, col(velo, 0), "vx"), number(line, col(velo, 1), "vy"),
                                     number(line, col(velo, 2), "vz")};
      }
      if (radius >= 0) (*frame.radii)[slot] = number(line, col(radius, 0), "radius");
    }
    return frame;
  }

  std::string text_;
  std::string where_;
  std::vector<std::string_view> lines_;
};

}  // namespace

XyzFrame read_last_xyz_frame(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error("'" + path.string() + "' is not a readable file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read '" + path.string() + "'");
  std::stringstream s;
  s << in.rdbuf();
  XyzParser parser(s.str(), path.string());
  return parser.last_frame();
}

}  // namespace enskog
