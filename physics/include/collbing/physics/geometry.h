// Plane geometry helpers (metres, radians) used by the simulator and its loaders.
#pragma once

#include <cmath>

#include "collbing/base/vec2.h"

namespace collbing::physics {

using base::Vec2;

constexpr Vec2 operator+(Vec2 a, Vec2 b) {
  return {a.x + b.x, a.y + b.y};
}
constexpr Vec2 operator-(Vec2 a, Vec2 b) {
  return {a.x - b.x, a.y - b.y};
}
constexpr Vec2 operator*(Vec2 a, double s) {
  return {a.x * s, a.y * s};
}
constexpr Vec2 operator*(double s, Vec2 a) {
  return {a.x * s, a.y * s};
}
constexpr double dot(Vec2 a, Vec2 b) {
  return a.x * b.x + a.y * b.y;
}
/// z component of the 3-D cross product.
constexpr double cross(Vec2 a, Vec2 b) {
  return a.x * b.y - a.y * b.x;
}
/// `a` turned +90 degrees.
constexpr Vec2 perpendicular(Vec2 a) {
  return {-a.y, a.x};
}
inline double length(Vec2 a) {
  return std::sqrt(dot(a, a));
}
inline double dist(Vec2 a, Vec2 b) {
  return length(a - b);
}
/// `a` scaled to length 1. REQUIRES: length(a) > 0.
inline Vec2 normalized(Vec2 a) {
  return a * (1.0 / length(a));
}
/// The unit vector at `angle` radians from +x.
inline Vec2 unitAt(double angle) {
  return {std::cos(angle), std::sin(angle)};
}

/// An axis-aligned rectangle [min.x, max.x] x [min.y, max.y] in metres.
struct Rect {
  Vec2 min;
  Vec2 max;
  double width() const { return max.x - min.x; }
  double height() const { return max.y - min.y; }
  bool contains(Vec2 p) const {
    return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y;
  }
};

/// A square of side `size` centred at `centre`, turned by `angle` radians.
struct Square {
  Vec2 centre;
  double size = 0.0;
  double angle = 0.0;
};

/// True when the interiors of two squares intersect (separating-axis test). Touching edges do
/// not count as overlap.
bool overlaps(const Square& a, const Square& b);

/// True when every corner of `s` lies inside `r`.
bool insideRect(const Square& s, const Rect& r);

/// Distance from `p` to the square (0 when `p` is inside it).
double distanceToSquare(Vec2 p, const Square& s);

}  // namespace collbing::physics
