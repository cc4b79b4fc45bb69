// A periodic cube [0, L)^3 with minimum-image distances.
#pragma once

#include <cmath>

#include "enskog/core/vec3.hpp"

namespace enskog {

class Box {
 public:
  Box() = default;
  explicit Box(double length) : length_(length), inv_length_(1.0 / length) {}

  [[nodiscard]] double length() const { return length_; }
  [[nodiscard]] double volume() const { return length_ * length_ * length_; }

  // Distance component folded into [-L/2, L/2].
  [[nodiscard]] double minimum_image(double d) const { return d - length_ * std::nearbyint(d * inv_length_); }
  [[nodiscard]] Vec3 minimum_image(Vec3 d) const {
    return {minimum_image(d.x), minimum_image(d.y), minimum_image(d.z)};
  }
  // Coordinate folded into [0, L).
  [[nodiscard]] double wrap(double x) const {
    x -= length_ * std::floor(x * inv_length_);
    return x >= length_ ? x - length_ : x;
  }

 private:
  double length_ = 1.0;
  double inv_length_ = 1.0;
};

}  // namespace enskog
