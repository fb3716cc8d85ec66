// A point (or displacement) in the plane.
#pragma once

#include <cmath>
#include <compare>

namespace collbing::base {

/// A point in the plane, in metres.
struct Vec2 {
  double x = 0.0;
  double y = 0.0;
  auto operator<=>(const Vec2&) const = default;
};

/// Euclidean distance between `a` and `b`, m.
inline double distance(Vec2 a, Vec2 b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

}  // namespace collbing::base
