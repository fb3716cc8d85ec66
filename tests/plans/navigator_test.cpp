// The private Navigator shared by the plans (plans/src/navigator.h).
#include <doctest/doctest.h>

#include <cmath>

#include <cmath>

#include "collbing/plans/navigator.h"
#include "fake_world.h"

using namespace collbing;
using namespace collbing::plans;
using namespace collbing::plans::testing;
using collbing::plans::detail::clampInto;
using collbing::plans::detail::Navigator;

TEST_CASE("clampInto keeps a point inside a rectangle shrunk by a margin") {
  const Rect r{{0.0, 0.0}, {10.0, 6.0}};
  CHECK(clampInto({5.0, 3.0}, r, 1.0) == Vec2{5.0, 3.0});
  CHECK(clampInto({-4.0, 3.0}, r, 1.0) == Vec2{1.0, 3.0});
  CHECK(clampInto({12.0, 9.0}, r, 1.0) == Vec2{9.0, 5.0});
  // A margin wider than half the rectangle pins the point to min + margin.
  CHECK(clampInto({12.0, 9.0}, r, 4.0) == Vec2{6.0, 4.0});
}

TEST_CASE("structureClearance is the distance outside the nearest band of cells") {
  Rig rig;
  Navigator nav(rig.env);
  CHECK(nav.structureClearance({4.75, 9.5}) == doctest::Approx(0.75));
  CHECK(nav.structureClearance({4.75, 10.5}) == doctest::Approx(-0.25));
  CHECK(nav.structureClearance({3.0, 10.5}) == doctest::Approx(0.75));  // past cell 0's end
  CHECK(nav.structureClearance({9.0, 9.0}) == doctest::Approx(1.25));   // the B tower
  rig.env.caps.zones = {nullptr, nullptr, nullptr};
  CHECK(nav.structureClearance({4.75, 10.5}) > 100.0);
}

TEST_CASE("route goes around a row of cells instead of through it") {
  Rig rig;
  Navigator nav(rig.env);
  SUBCASE("a way that clears every row is taken straight") {
    CHECK(nav.route({2.0, 3.0}, {10.0, 6.0}) == Vec2{10.0, 6.0});
  }
  SUBCASE("a way across the building turns at one of its corners") {
    const Vec2 from{4.75, 8.0};
    const Vec2 to{4.75, 11.7};
    const Vec2 via = nav.route(from, to);
    CHECK(via != to);
    // The corner lies beyond the end of the row, off the band of cells.
    CHECK((via.x < 4.0 - 0.25 || via.x > 5.5 + 0.25));
    CHECK(nav.structureClearance(via) > rig.env.settings.robot_radius);
  }
}

TEST_CASE("drive heads straight for the target and stops on it") {
  Rig rig({2.0, 2.0});
  Navigator nav(rig.env);
  const Vec2 target{5.0, 6.0};
  CHECK(nav.drive(target, 0.8, false) == doctest::Approx(5.0));
  CHECK(length(rig.me().vel) == doctest::Approx(0.8));
  CHECK(physics::dot(physics::normalized(rig.me().vel), {0.6, 0.8}) == doctest::Approx(1.0));
  double d = 1e9;
  for (int i = 0; i < 200 && d > 1e-6; ++i) {
    d = nav.drive(target, 0.8, true);
    rig.world.advance();
  }
  CHECK(dist(rig.pos(), target) < 1e-6);
  CHECK_FALSE(nav.stalled());
}

TEST_CASE("drive steers around a block in the way") {
  Rig rig({6.0, 2.0});
  Navigator nav(rig.env);
  const std::uint32_t block = rig.world.addBlock(BlockType::A, {6.0, 4.0});
  const Vec2 target{6.0, 6.5};
  double min_gap = 1e9;
  for (int i = 0; i < 600 && dist(rig.pos(), target) > 0.05; ++i) {
    nav.drive(target, 0.8, true);
    rig.world.advance();
    min_gap = std::min(min_gap, rig.world.gap(rig.ego, block));
  }
  CHECK(dist(rig.pos(), target) <= 0.05);
  CHECK(min_gap > 0.0);
  CHECK(rig.world.block(block).shoved == 0.0);
}

TEST_CASE("drive ignores the block it is told to ignore") {
  Rig rig({6.0, 2.0});
  Navigator nav(rig.env);
  const std::uint32_t block = rig.world.addBlock(BlockType::A, {6.0, 3.0});
  nav.drive({6.0, 6.0}, 0.8, true, block);
  CHECK(std::abs(rig.me().vel.x) < 1e-9);
  CHECK(rig.me().vel.y == doctest::Approx(0.8));
}

TEST_CASE("drive reports a stall after stall_turns without progress, and reset clears it") {
  Rig rig({6.0, 2.0});
  rig.env.settings.stall_turns = 30;
  Navigator nav(rig.env);
  const Vec2 beyond_wall{6.0, -3.0};  // the robot is held at the wall
  bool stalled = false;
  int turns = 0;
  for (; turns < 200 && !stalled; ++turns) {
    nav.drive(beyond_wall, 0.8, false);
    rig.world.advance();
    stalled = nav.stalled();
  }
  CHECK(stalled);
  CHECK(turns > 30);
  CHECK(turns < 60);
  nav.reset();
  CHECK_FALSE(nav.stalled());
}

TEST_CASE("drive never takes a robot closer to a row of cells it is already too close to") {
  Rig rig({4.75, 9.95});  // edge 0.05 m from the building's band
  Navigator nav(rig.env);
  const double start = nav.structureClearance(rig.pos());
  double closest = start;
  for (int i = 0; i < 100; ++i) {
    nav.drive({4.75, 11.8}, 0.8, true);  // straight across the row
    rig.world.advance();
    closest = std::min(closest, nav.structureClearance(rig.pos()));
  }
  CHECK(closest >= start - 1e-9);
}

// Regression: route() used to rank corners by path length alone, so the corner a robot stood
// on always won and the robot stopped there for good on its way behind a row.
TEST_CASE("route leads on from a corner of a row to the next one toward a point behind it") {
  Rig rig;
  Navigator nav(rig.env);
  // The building's box (cells 4..5.5 at y 10.5, grown by the robot's reach) has its south-east
  // routing corner at (6.25, 9.75); (5.84, 11.4) lies behind the row.
  const Vec2 corner{6.25, 9.75};
  const Vec2 behind{5.84, 11.4};
  REQUIRE(nav.route({6.0, 8.0}, behind) == corner);  // the first leg
  const Vec2 next = nav.route(corner, behind);
  CHECK(next != corner);
  CHECK(next.y > 10.5);  // the north-east corner, from which the target is in plain view
}

// Regression: a stalled robot standing exactly on a routing corner once got a NaN detour
// velocity (the detour direction was taken from a zero vector).
TEST_CASE("drive never commands a non-finite velocity, even when stalled on a routing corner") {
  Rig rig({6.25, 9.75});
  Navigator nav(rig.env);
  bool finite = true;
  for (int i = 0; i < 200 && finite; ++i) {
    nav.drive({5.84, 11.4}, 0.8, true);
    finite = std::isfinite(rig.me().vel.x) && std::isfinite(rig.me().vel.y);
    rig.world.advance();
  }
  CHECK(finite);
  CHECK(dist(rig.pos(), {5.84, 11.4}) < 0.1);
}

TEST_CASE("stop halts the robot") {
  Rig rig({2.0, 2.0});
  Navigator nav(rig.env);
  nav.drive({5.0, 5.0}, 0.8, false);
  REQUIRE(length(rig.me().vel) > 0.0);
  nav.stop();
  CHECK(length(rig.me().vel) == 0.0);
}
