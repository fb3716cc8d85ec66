#include <doctest/doctest.h>

#include <cmath>

#include "collbing/physics/geometry.h"
#include "collbing/physics/structure.h"

using namespace collbing::physics;

TEST_CASE("squares overlap only when their interiors intersect") {
  const Square a{{0.0, 0.0}, 0.4, 0.0};
  CHECK(overlaps(a, {{0.3, 0.0}, 0.4, 0.0}));
  CHECK_FALSE(overlaps(a, {{0.4, 0.0}, 0.4, 0.0}));  // edge to edge
  CHECK_FALSE(overlaps(a, {{0.5, 0.5}, 0.4, 0.0}));
  // A square turned 45 degrees reaches 0.283 m from its centre along the axes.
  CHECK(overlaps(a, {{0.45, 0.0}, 0.4, M_PI / 4}));
  CHECK_FALSE(overlaps(a, {{0.5, 0.0}, 0.4, M_PI / 4}));
}

TEST_CASE("the distance to a square is zero inside and grows outside") {
  const Square s{{1.0, 1.0}, 0.4, 0.0};
  CHECK(distanceToSquare({1.1, 0.9}, s) == 0.0);
  CHECK(distanceToSquare({1.5, 1.0}, s) == doctest::Approx(0.3));
  CHECK(distanceToSquare({1.5, 1.5}, s) == doctest::Approx(std::sqrt(0.18)));
}

TEST_CASE("a square is inside a rectangle only when all its corners are") {
  const Rect r{{0.0, 0.0}, {2.0, 2.0}};
  CHECK(insideRect({{1.0, 1.0}, 0.4, 0.0}, r));
  CHECK_FALSE(insideRect({{0.1, 1.0}, 0.4, 0.0}, r));
  CHECK_FALSE(insideRect({{0.25, 1.0}, 0.4, M_PI / 4}, r));
}

TEST_CASE("a structure maps a point to the one cell whose square contains it") {
  StructureDef s;
  s.origin = {2.0, 3.0};
  s.direction = {0.0, 1.0};
  s.approach_normal = {1.0, 0.0};
  s.cell_size = 0.5;
  s.cell_count = 3;
  CHECK(s.cellCentre(2).x == doctest::Approx(2.0));
  CHECK(s.cellCentre(2).y == doctest::Approx(4.0));
  CHECK(s.cellOf({2.0, 3.0}) == 0);
  CHECK(s.cellOf({2.2, 3.6}) == 1);
  CHECK(s.cellOf({2.0, 3.25}) == 0);            // boundary between 0 and 1 belongs to 0
  CHECK(s.cellOf({2.0, 4.3}) == std::nullopt);  // beyond the last cell
  CHECK(s.cellOf({2.0, 2.7}) == std::nullopt);  // before cell 0
  CHECK(s.cellOf({2.3, 3.5}) == std::nullopt);  // beside the row
}
