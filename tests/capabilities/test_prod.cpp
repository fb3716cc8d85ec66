#include <doctest/doctest.h>

#include "collbing/capabilities/simulated.h"
#include "test_world_fixture.h"

using namespace collbing;
using namespace collbing::physics;
using collbing::construction::BlockType;

TEST_CASE("a prod grabs only the block types it allows") {
  World world(caps::testing::smallEnvironment());
  const RobotId ac = world.addRobot({6.5, 5.0});  // touching B at (7,5)
  const RobotId b = world.addRobot({5.0, 4.5});   // touching A at (5,5)
  auto ac_prod = caps::makeACProd(world, ac);
  auto b_prod = caps::makeBProd(world, b);
  CHECK(ac_prod->allows(BlockType::A));
  CHECK(ac_prod->allows(BlockType::C));
  CHECK_FALSE(ac_prod->allows(BlockType::B));
  CHECK(b_prod->allows(BlockType::B));
  CHECK_FALSE(b_prod->allows(BlockType::A));

  CHECK_FALSE(ac_prod->grab().has_value());  // only a B within reach
  CHECK_FALSE(b_prod->grab().has_value());   // only an A within reach
  CHECK_FALSE(b_prod->grabAt({5.0, 5.0}).has_value());
  CHECK_FALSE(ac_prod->held().has_value());
  CHECK_FALSE(world.holder(BlockId{0}).has_value());
  CHECK_FALSE(world.holder(BlockId{1}).has_value());
}

TEST_CASE("a prod grabs the nearest allowed block within reach and holds only one") {
  World world(caps::testing::smallEnvironment());
  const RobotId r = world.addRobot({5.0, 4.5});
  auto prod = caps::makeACProd(world, r);
  const auto got = prod->grab();
  REQUIRE(got.has_value());
  CHECK(*got == BlockId{0});
  CHECK(prod->held() == BlockId{0});
  REQUIRE(prod->heldBlockPosition().has_value());
  CHECK(dist(*prod->heldBlockPosition(), {5.0, 5.0}) < 1e-6);
  CHECK_FALSE(prod->grabAt({5.0, 8.0}).has_value());  // already holding one
  CHECK(prod->drop() == BlockId{0});
  CHECK_FALSE(prod->held().has_value());
  CHECK_FALSE(prod->drop().has_value());
}

TEST_CASE("a block out of the prod's reach is not grabbed") {
  World world(caps::testing::smallEnvironment());
  const RobotId r = world.addRobot({5.0, 4.1});  // gap 0.45 m to A
  auto prod = caps::makeACProd(world, r, 0.35);
  CHECK_FALSE(prod->grab().has_value());
  CHECK_FALSE(prod->grabAt({5.0, 5.0}).has_value());
}

TEST_CASE("a grabbed block follows the prod's robot and stays put when dropped") {
  World world(caps::testing::smallEnvironment());
  const RobotId r = world.addRobot({5.0, 4.5});
  auto prod = caps::makeACProd(world, r);
  auto move = caps::makeMovement(world, r);
  REQUIRE(prod->grab().has_value());
  for (int t = 0; t < 30; ++t) {
    move->moveToward({2.0, 4.5}, 1.0);
    world.step();
  }
  const Vec2 block = *prod->heldBlockPosition();
  CHECK(dist(block, {2.0, 5.0}) < 0.03);
  prod->drop();
  for (int t = 0; t < 10; ++t) {
    move->moveToward({2.0, 3.0}, 1.0);
    world.step();
  }
  CHECK(dist(world.blockPosition(BlockId{0}), block) < 0.005);
}

TEST_CASE("a failing robot drops the block its prod holds") {
  World world(caps::testing::smallEnvironment());
  const RobotId r = world.addRobot({5.0, 4.5});
  auto prod = caps::makeACProd(world, r);
  auto status = caps::makeAgentStatus(world, r);
  REQUIRE(prod->grab().has_value());
  CHECK_FALSE(status->failed());
  world.setFailed(r, true);
  CHECK(status->failed());
  CHECK_FALSE(prod->held().has_value());
  CHECK_FALSE(world.holder(BlockId{0}).has_value());
  CHECK_FALSE(prod->grab().has_value());  // a failed robot cannot grab
}
