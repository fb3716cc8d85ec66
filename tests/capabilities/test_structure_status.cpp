#include <doctest/doctest.h>

#include "collbing/capabilities/simulated.h"
#include "test_world_fixture.h"

using namespace collbing;
using namespace collbing::physics;
using collbing::construction::BlockType;

TEST_CASE("structure status reports top occupied and next free cells as blocks arrive") {
  EnvironmentDef env = caps::testing::smallEnvironment();
  env.blocks.push_back({BlockType::A, {2.0, 9.0}, 0.0});  // building cell 0 (id 3)
  env.blocks.push_back({BlockType::B, {3.0, 9.0}, 0.0});  // building cell 2 (id 4)
  World world(env);
  auto building = caps::makeStructureStatus(world, construction::kBuilding, "BuildingStatus");
  auto b_tower = caps::makeStructureStatus(world, construction::kBTower, "ObjectBTowerStatus");
  CHECK(building->name() == "BuildingStatus");
  CHECK(b_tower->name() == "ObjectBTowerStatus");
  CHECK(building->cellCount() == 4);
  CHECK(building->cellCentre(3) == Vec2{3.5, 9.0});
  CHECK(building->approachNormal() == Vec2{0.0, -1.0});
  CHECK(building->topOccupiedCell() == 2);
  CHECK(building->nextFreeCell() == 1);
  REQUIRE(building->occupant(2).has_value());
  CHECK(building->occupant(2)->block == BlockId{4});
  CHECK(building->occupant(2)->type == BlockType::B);
  CHECK_FALSE(building->occupant(1).has_value());
  CHECK_FALSE(b_tower->topOccupiedCell().has_value());
  CHECK(b_tower->nextFreeCell() == 0);
}

TEST_CASE("a block pushed onto a cell is observed there once it is released") {
  World world(caps::testing::smallEnvironment());
  const RobotId r = world.addRobot({5.0, 4.5});
  auto prod = caps::makeACProd(world, r);
  auto move = caps::makeMovement(world, r);
  auto building = caps::makeStructureStatus(world, construction::kBuilding, "BuildingStatus");
  REQUIRE(prod->grab() == BlockId{0});
  // Steer the block (0.5 m north of the robot) onto cell 1 at (2.5, 9).
  const Vec2 cell = building->cellCentre(1);
  for (int t = 0; t < 120; ++t) {
    const Vec2 offset = *prod->heldBlockPosition() - world.robotPosition(r);
    move->moveToward(cell - offset, 1.0);
    world.step();
  }
  CHECK_FALSE(building->occupant(1).has_value());  // still held
  prod->drop();
  REQUIRE(building->occupant(1).has_value());
  CHECK(building->occupant(1)->block == BlockId{0});
  CHECK(building->topOccupiedCell() == 1);
  CHECK(building->nextFreeCell() == 0);
}

TEST_CASE("a full structure has no next free cell") {
  EnvironmentDef env = caps::testing::smallEnvironment();
  env.blocks.push_back({BlockType::C, {8.5, 9.0}, 0.0});
  World world(env);
  auto c_tower = caps::makeStructureStatus(world, construction::kCTower, "ObjectCTowerStatus");
  CHECK(c_tower->name() == "ObjectCTowerStatus");
  CHECK(c_tower->topOccupiedCell() == 0);
  CHECK_FALSE(c_tower->nextFreeCell().has_value());
}

TEST_CASE("the clock counts turns") {
  World world(caps::testing::smallEnvironment());
  auto clock = caps::makeClock(world);
  CHECK(clock->turns() == 0);
  world.step();
  world.step();
  CHECK(clock->turns() == 2);
}
