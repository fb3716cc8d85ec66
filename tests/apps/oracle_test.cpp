#include "collbing/app/construction/oracle.h"

#include <doctest/doctest.h>

#include "../physics/construction_env.h"
#include "collbing/physics/environment.h"

using namespace collbing;

namespace {
/// A 10 x 10 arena with a 3-cell building at y = 8 and the given blocks.
physics::World worldWith(std::vector<physics::BlockDef> blocks) {
  physics::EnvironmentDef env = physics::withConstructionZones({});
  env.arena_width = 10;
  env.arena_height = 10;
  env.zone(construction::kBuilding).origin = {3, 8};
  env.zone(construction::kBuilding).cell_count = 3;
  env.zone(construction::kBTower).origin = {8, 8};
  env.zone(construction::kCTower).origin = {1, 8};
  env.blocks = std::move(blocks);
  return physics::World(env);
}
physics::BlockDef block(construction::BlockType t, double x, double y) {
  return {t, {x, y}, 0.0};
}
}  // namespace

TEST_CASE("the oracle calls a tower complete only with every block in order on the building") {
  using construction::BlockType;
  auto done = worldWith({block(BlockType::A, 3.0, 8.0), block(BlockType::B, 3.5, 8.0),
                         block(BlockType::C, 4.0, 8.0)});
  const auto ok = app::checkMission(done);
  CHECK(ok.complete);
  CHECK(ok.placed == 3);
  CHECK(ok.missing.empty());
}

TEST_CASE("the oracle rejects a tower with a B below an A") {
  using construction::BlockType;
  auto w = worldWith({block(BlockType::B, 3.0, 8.0), block(BlockType::A, 3.5, 8.0),
                      block(BlockType::C, 4.0, 8.0)});
  const auto c = app::checkMission(w);
  CHECK_FALSE(c.complete);
  CHECK(c.placed == 1);
}

TEST_CASE("the oracle counts a block off the site and a gap as unfinished") {
  using construction::BlockType;
  auto off = worldWith({block(BlockType::A, 3.0, 8.0), block(BlockType::B, 3.5, 8.0),
                        block(BlockType::C, 5.0, 3.0)});
  CHECK_FALSE(app::checkMission(off).complete);
  CHECK(app::checkMission(off).placed == 2);
  auto gap = worldWith({block(BlockType::A, 3.0, 8.0), block(BlockType::B, 4.0, 8.0)});
  CHECK(app::checkMission(gap).placed == 1);
  CHECK(app::checkMission(gap).missing == "1 of 2 blocks not yet in place");
}
