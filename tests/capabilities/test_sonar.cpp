#include <doctest/doctest.h>

#include "collbing/capabilities/simulated.h"
#include "test_world_fixture.h"

using namespace collbing;
using namespace collbing::physics;

TEST_CASE("a sonar ray reports the distance to a wall within tolerance") {
  World world(caps::testing::smallEnvironment());
  const RobotId r = world.addRobot({1.2, 2.0});
  auto sonar = caps::makeSonar(world, r, 4, 3.0);
  const auto readings = sonar->scan();
  REQUIRE(readings.size() == 4);
  // Ray 2 points at pi (west): the wall face is at x = 0.
  CHECK(readings[2].kind == HitKind::Wall);
  CHECK(readings[2].distance == doctest::Approx(1.2).epsilon(1e-3));
  CHECK(readings[2].point.x == doctest::Approx(0.0).epsilon(1e-3));
  // Ray 3 (south) hits the south wall 2 m away.
  CHECK(readings[3].kind == HitKind::Wall);
  CHECK(readings[3].distance == doctest::Approx(2.0).epsilon(1e-3));
}

TEST_CASE("a sonar ray reports a block and sees nothing beyond its range") {
  World world(caps::testing::smallEnvironment());
  const RobotId r = world.addRobot({3.5, 5.0});  // block A's west face at x = 4.8
  auto sonar = caps::makeSonar(world, r, 16, 3.0);
  const auto readings = sonar->scan();
  REQUIRE(readings.size() == 16);
  CHECK(readings[0].kind == HitKind::Block);
  CHECK(readings[0].id == 0);
  CHECK(readings[0].distance == doctest::Approx(1.3).epsilon(1e-3));
  // North: the C block at (5,8) is off the ray and the north wall is 5 m away.
  CHECK(readings[4].kind == HitKind::None);
  CHECK(readings[4].distance == 3.0);

  auto short_sonar = caps::makeSonar(world, r, 16, 1.0);
  CHECK(short_sonar->scan()[0].kind == HitKind::None);
}

TEST_CASE("a sonar sees other robots but not its own body or held block") {
  World world(caps::testing::smallEnvironment());
  const RobotId r = world.addRobot({4.5, 5.0});
  const RobotId other = world.addRobot({4.5, 6.5});
  REQUIRE(world.grab(r, BlockId{0}, 0.35));
  auto sonar = caps::makeSonar(world, r, 4, 3.0);
  const auto readings = sonar->scan();
  CHECK(readings[1].kind == HitKind::Robot);
  CHECK(readings[1].id == other.value);
  CHECK(readings[1].distance == doctest::Approx(1.25).epsilon(1e-3));
  // East passes through the held A block and reaches the B block at (7,5): face at 6.8.
  CHECK(readings[0].kind == HitKind::Block);
  CHECK(readings[0].id == 1);
}

TEST_CASE("a sonar scanned twice in one turn reads the same, and reads anew after a change") {
  World world(caps::testing::smallEnvironment());
  const RobotId r = world.addRobot({3.5, 5.0});  // block A's west face 1.3 m east
  auto sonar = caps::makeSonar(world, r, 16, 3.0);
  const auto first = sonar->scan();
  const auto again = sonar->scan();
  REQUIRE(again.size() == first.size());
  CHECK(again[0].distance == first[0].distance);
  CHECK(again[0].kind == HitKind::Block);

  // A robot added in front of it is seen at once, without a step.
  world.addRobot({4.2, 5.0});
  CHECK(sonar->scan()[0].kind == HitKind::Robot);

  // After it drives west for 2 s the west wall (3.5 m away at first) comes into range.
  const std::uint64_t before = world.version();
  CHECK(first[8].kind == HitKind::None);
  world.commandVelocity(r, {-0.5, 0.0});
  for (int i = 0; i < 20; ++i) {
    world.step();
  }
  CHECK(world.version() != before);
  const auto moved = sonar->scan();
  CHECK(moved[8].kind == HitKind::Wall);
  CHECK(moved[8].distance < 2.8);
}
