#include <doctest/doctest.h>

#include "collbing/capabilities/simulated.h"
#include "test_world_fixture.h"

using namespace collbing;
using namespace collbing::physics;
using collbing::construction::BlockType;

TEST_CASE("the blob finder marks an object once and nobody identifies it again") {
  World world(caps::testing::smallEnvironment());
  const RobotId first = world.addRobot({4.0, 4.0});
  const RobotId second = world.addRobot({6.0, 4.0});
  auto finder1 = caps::makeBlobFinder(world, first);
  auto finder2 = caps::makeBlobFinder(world, second);

  const auto hit = finder1->identify({4.85, 5.1}, BlockType::A);  // a point on A's face
  REQUIRE(hit.has_value());
  CHECK(hit->block == BlockId{0});
  CHECK(hit->type == BlockType::A);
  CHECK(hit->newly_identified);
  CHECK(world.identified(BlockId{0}));

  const auto again = finder2->identify({5.0, 5.0}, BlockType::A);
  REQUIRE(again.has_value());
  CHECK(again->type == BlockType::A);
  CHECK_FALSE(again->newly_identified);
  CHECK_FALSE(finder1->identify({5.0, 5.0}, BlockType::A)->newly_identified);
}

TEST_CASE("the blob finder reports the type but does not mark an undesired object") {
  World world(caps::testing::smallEnvironment());
  const RobotId r = world.addRobot({6.0, 4.0});
  auto finder = caps::makeBlobFinder(world, r);
  const auto hit = finder->identify({7.0, 5.0}, BlockType::A);
  REQUIRE(hit.has_value());
  CHECK(hit->type == BlockType::B);
  CHECK_FALSE(hit->newly_identified);
  CHECK_FALSE(world.identified(BlockId{1}));
}

TEST_CASE("the blob finder sees nothing out of range or where there is no object") {
  World world(caps::testing::smallEnvironment());
  const RobotId r = world.addRobot({1.0, 1.0});
  auto finder = caps::makeBlobFinder(world, r, 3.0, 0.3);
  CHECK_FALSE(finder->identify({5.0, 5.0}, BlockType::A).has_value());  // 5.7 m away
  CHECK_FALSE(finder->identify({2.0, 2.0}, BlockType::A).has_value());  // nothing there
  CHECK_FALSE(world.identified(BlockId{0}));
}
