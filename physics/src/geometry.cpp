#include "collbing/physics/geometry.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "collbing/physics/structure.h"

namespace collbing::physics {
namespace {

struct Axes {
  Vec2 u;
  Vec2 v;
};

Axes axesOf(const Square& s) {
  const Vec2 u = unitAt(s.angle);
  return {u, perpendicular(u)};
}

double projectedRadius(const Square& s, const Axes& axes, Vec2 n) {
  const double h = 0.5 * s.size;
  return h * (std::abs(dot(axes.u, n)) + std::abs(dot(axes.v, n)));
}

}  // namespace

bool overlaps(const Square& a, const Square& b) {
  // Touching within this margin is not an overlap (blocks placed edge to edge are fine).
  constexpr double kTouch = 1e-9;
  const Axes aa = axesOf(a);
  const Axes ab = axesOf(b);
  const Vec2 d = b.centre - a.centre;
  for (const Vec2 n : std::array<Vec2, 4>{aa.u, aa.v, ab.u, ab.v}) {
    const double separation = std::abs(dot(d, n));
    if (separation >= projectedRadius(a, aa, n) + projectedRadius(b, ab, n) - kTouch) {
      return false;
    }
  }
  return true;
}

bool insideRect(const Square& s, const Rect& r) {
  const Axes ax = axesOf(s);
  const double h = 0.5 * s.size;
  for (const double su : {-h, h}) {
    for (const double sv : {-h, h}) {
      if (!r.contains(s.centre + ax.u * su + ax.v * sv)) {
        return false;
      }
    }
  }
  return true;
}

double distanceToSquare(Vec2 p, const Square& s) {
  const Axes ax = axesOf(s);
  const Vec2 d = p - s.centre;
  const double h = 0.5 * s.size;
  const double dx = std::max(std::abs(dot(d, ax.u)) - h, 0.0);
  const double dy = std::max(std::abs(dot(d, ax.v)) - h, 0.0);
  return std::sqrt(dx * dx + dy * dy);
}

double StructureDef::distanceToRow(Vec2 p) const {
  const Vec2 a = cellCentre(0);
  const Vec2 b = cellCentre(cell_count - 1);
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0.0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

std::optional<int> StructureDef::cellOf(Vec2 p) const {
  const Vec2 d = p - origin;
  const double along = dot(d, direction) / cell_size;
  const double across = dot(d, perpendicular(direction));
  if (std::abs(across) > 0.5 * cell_size) {
    return std::nullopt;
  }
  // ceil(along - 0.5): a point on the boundary between cells k and k+1 belongs to k.
  const double index = std::ceil(along - 0.5);
  if (index < 0.0 || index >= static_cast<double>(cell_count)) {
    return std::nullopt;
  }
  return static_cast<int>(index);
}

Square StructureDef::cellSquare(int i) const {
  return {cellCentre(i), cell_size, std::atan2(direction.y, direction.x)};
}

}  // namespace collbing::physics
