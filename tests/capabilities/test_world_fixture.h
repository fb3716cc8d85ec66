// A small world shared by the capability tests.
#pragma once

#include "../physics/construction_env.h"
#include "collbing/capabilities/simulated.h"
#include "collbing/physics/world.h"

namespace collbing::caps::testing {

/// 10 m x 10 m arena; A at (5,5), B at (7,5), C at (5,8). Building of 4 cells along y = 9 from
/// x = 2, B tower at (7,9), C tower at (8.5,9); all delivered from the south.
inline physics::EnvironmentDef smallEnvironment() {
  using construction::BlockType;
  physics::EnvironmentDef env = physics::withConstructionZones({});
  env.arena_width = 10.0;
  env.arena_height = 10.0;
  env.blocks = {{BlockType::A, {5.0, 5.0}, 0.0},
                {BlockType::B, {7.0, 5.0}, 0.0},
                {BlockType::C, {5.0, 8.0}, 0.0}};
  env.zone(construction::kBuilding) = {{2.0, 9.0}, {1.0, 0.0}, 0.5, 4, {0.0, -1.0}};
  env.zone(construction::kBTower) = {{7.0, 9.0}, {1.0, 0.0}, 0.5, 1, {0.0, -1.0}};
  env.zone(construction::kCTower) = {{8.5, 9.0}, {1.0, 0.0}, 0.5, 1, {0.0, -1.0}};
  return env;
}

}  // namespace collbing::caps::testing

namespace collbing::caps {

/// The construction prods: A and C, or B.
inline std::unique_ptr<Prod> makeACProd(physics::World& world, RobotId robot, double reach = 0.35) {
  return makeProd(world, robot, {construction::BlockType::A, construction::BlockType::C}, reach);
}
inline std::unique_ptr<Prod> makeBProd(physics::World& world, RobotId robot, double reach = 0.35) {
  return makeProd(world, robot, {construction::BlockType::B}, reach);
}

}  // namespace collbing::caps
