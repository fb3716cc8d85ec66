// Checks of the fake world itself, so that the plan tests stand on solid ground.
#include <doctest/doctest.h>

#include <numbers>

#include "fake_world.h"

using namespace collbing;
using namespace collbing::plans;
using namespace collbing::plans::testing;

TEST_CASE("the fake sonar sees block faces, robot discs and walls, but not the held block") {
  Rig rig({6.0, 4.0});
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {8.0, 4.0});
  const std::uint32_t other = rig.world.addRobot({6.0, 5.5});
  const auto rays = rig.sonar.scan();
  REQUIRE(rays.size() == 16);
  CHECK(rays[0].kind == HitKind::Block);
  CHECK(rays[0].id == a);
  CHECK(rays[0].distance == doctest::Approx(1.8));
  CHECK(rays[4].kind == HitKind::Robot);  // pi / 2
  CHECK(rays[4].id == other);
  CHECK(rays[4].distance == doctest::Approx(1.25));
  CHECK(rays[12].kind == HitKind::None);  // -pi / 2: the south wall is 4 m away, range 3
  CHECK(rays[12].distance == doctest::Approx(3.0));
  CHECK(rays[8].kind == HitKind::None);  // pi: the west wall is 6 m away
  rig.me().pos = {1.0, 4.0};
  CHECK(rig.sonar.scan()[8].kind == HitKind::Wall);
  CHECK(rig.sonar.scan()[8].distance == doctest::Approx(1.0));
}

TEST_CASE("the fake prod grabs within reach, carries rigidly and drops in place") {
  Rig rig({6.0, 4.0});
  const std::uint32_t b = rig.world.addBlock(BlockType::B, {6.0, 4.5});
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {6.6, 4.0});
  CHECK_FALSE(rig.prod.grabAt({6.0, 4.5}).has_value());  // B is not allowed
  CHECK(rig.prod.grabAt({6.6, 4.0}) == physics::BlockId{a});
  CHECK(rig.world.block(a).holder == rig.ego);
  rig.movement.setVelocity({0.0, -2.0});  // clamped to 1 m/s
  rig.world.advance();
  CHECK(rig.pos().y == doctest::Approx(3.9));
  CHECK(rig.world.block(a).pos.y == doctest::Approx(3.9));
  CHECK(rig.world.block(a).pos.x == doctest::Approx(6.6));
  CHECK(rig.prod.drop() == physics::BlockId{a});
  rig.world.advance();
  CHECK(rig.world.block(a).pos.y == doctest::Approx(3.9));
  CHECK(rig.world.block(b).pos.y == doctest::Approx(4.5));
}

TEST_CASE("the fake structure status reports the free blocks in its cells") {
  Rig rig;
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {4.5, 10.6});
  rig.world.addBlock(BlockType::A, {4.5, 9.0});  // in front of the row, not in it
  const auto cells = rig.building.occupancy();
  REQUIRE(cells.size() == 4);
  CHECK_FALSE(cells[0].has_value());
  REQUIRE(cells[1].has_value());
  CHECK(cells[1]->block == physics::BlockId{a});
  CHECK(rig.building.nextFreeCell() == 0);
  CHECK(rig.building.topOccupiedCell() == 1);
}
