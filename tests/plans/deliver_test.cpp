// Push-object-A/B/C and Add-object-B/C: fetch a block and deliver it to a structure's next free
// cell.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "fake_world.h"

using namespace collbing;
using namespace collbing::plans;
using namespace collbing::plans::testing;

namespace {

/// Distance from the robot's centre to the row of cells of `kind` (its centre line).
double distanceFromRow(const Rig& rig, StructureKind kind) {
  const StructureDef& s = rig.geometry(kind);
  return physics::dot(rig.pos() - s.origin, s.approach_normal);
}

}  // namespace

TEST_CASE("a push plan delivers its block to the lowest free building cell and backs away") {
  Rig rig({6.0, 2.0});
  rig.knowledge.totals = {2, 0, 0};
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {7.0, 5.0});
  auto plan = startDeliver(rig, "Push-object-A", a, {7.0, 5.0});

  // The block is taken from the building's open side: straight in front of the robot as seen
  // from the building (the robot south of it, as the building is delivered to from the south).
  std::optional<Vec2> grip;
  const PlanStatus s = rig.run(*plan, kLongEnough, [&] {
    if (!grip && rig.prod.held()) {
      grip = *rig.prod.heldBlockPosition() - rig.pos();
    }
    return false;
  });
  CHECK(s == PlanStatus::kAchieved);
  REQUIRE(grip.has_value());
  CHECK(std::abs(grip->x) < 0.06);
  CHECK(grip->y > 0.4);

  CHECK_FALSE(rig.prod.held().has_value());
  CHECK(rig.world.cellOfBlock(StructureKind::Building, a) == 0);
  CHECK(dist(rig.world.block(a).pos, {4.0, 10.5}) < 0.06);
  CHECK(distanceFromRow(rig, StructureKind::Building) > 2.0);  // out of the delivery lane
  CHECK(length(rig.me().vel) == 0.0);
  CHECK(rig.events.events.empty());  // the building raises no drop event
}

TEST_CASE("a push plan puts its block next to the blocks already placed, without bumping them") {
  Rig rig({6.0, 2.0});
  rig.knowledge.totals = {3, 0, 0};
  const std::uint32_t placed = rig.world.addBlock(BlockType::A, {4.0, 10.5});
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {8.0, 4.0});
  auto plan = startDeliver(rig, "Push-object-A", a, {8.0, 4.0});
  CHECK(rig.run(*plan, kLongEnough) == PlanStatus::kAchieved);
  CHECK(rig.world.cellOfBlock(StructureKind::Building, a) == 1);
  CHECK(dist(rig.world.block(a).pos, {4.5, 10.5}) < 0.06);
  CHECK(rig.world.cellOfBlock(StructureKind::Building, placed) == 0);
  CHECK(rig.world.block(placed).shoved < 0.02);
}

TEST_CASE("push-object-B delivers to the B tower and raises adjacentB with the cell") {
  struct Case {
    bool first_taken;
    const char* x;
    const char* cell;
  };
  for (const Case& c : {Case{false, "8.500", "0"}, Case{true, "9.000", "1"}}) {
    CAPTURE(c.cell);
    Rig rig({6.0, 2.0});
    rig.useProd({BlockType::B});
    rig.knowledge.totals = {1, 2, 0};
    if (c.first_taken) {
      rig.world.addBlock(BlockType::B, {8.5, 10.5});
    }
    const std::uint32_t b = rig.world.addBlock(BlockType::B, {5.0, 5.0});
    auto plan = startDeliver(rig, "Push-object-B", b, {5.0, 5.0});
    CHECK(rig.run(*plan, kLongEnough) == PlanStatus::kAchieved);
    CHECK(rig.world.cellOfBlock(StructureKind::BTower, b) == std::stoi(c.cell));
    REQUIRE(rig.events.events.size() == 1);
    CHECK(rig.events.events[0].name == "adjacentB");
    CHECK(rig.events.events[0].params ==
          core::TaskParams{
              {"object", std::to_string(b)}, {"x", c.x}, {"y", "10.500"}, {"cell", c.cell}});
    CHECK(distanceFromRow(rig, StructureKind::BTower) > 2.0);
  }
}

TEST_CASE("push-object-C delivers to the C tower and raises adjacentC with the cell") {
  Rig rig({6.0, 2.0});
  rig.knowledge.totals = {1, 1, 1};
  const std::uint32_t c = rig.world.addBlock(BlockType::C, {3.0, 5.0});
  auto plan = startDeliver(rig, "Push-object-C", c, {3.0, 5.0});
  CHECK(rig.run(*plan, kLongEnough) == PlanStatus::kAchieved);
  CHECK(rig.world.cellOfBlock(StructureKind::CTower, c) == 0);
  REQUIRE(rig.events.events.size() == 1);
  CHECK(rig.events.events[0].name == "adjacentC");
  CHECK(rig.events.events[0].params ==
        core::TaskParams{
            {"object", std::to_string(c)}, {"x", "1.500"}, {"y", "10.500"}, {"cell", "0"}});
}

TEST_CASE("add-object-B holds its block off the building until the A layer is complete") {
  Rig rig({7.0, 6.0});
  rig.useProd({BlockType::B});
  rig.knowledge.totals = {2, 1, 0};
  const std::uint32_t a0 = rig.world.addBlock(BlockType::A, {4.0, 10.5});
  const std::uint32_t b = rig.world.addBlock(BlockType::B, {8.5, 10.5});  // in its tower
  auto plan = startDeliver(rig, "Add-object-B", b, {8.5, 10.5});

  // One A of two is placed: the gate stays shut.
  bool on_building = false;
  PlanStatus s = rig.run(*plan, 1500, [&] {
    on_building = on_building || rig.world.cellOfBlock(StructureKind::Building, b).has_value();
    return false;
  });
  CHECK(s == PlanStatus::kRunning);
  CHECK_FALSE(on_building);
  CHECK(rig.prod.held() == physics::BlockId{b});  // fetched, and waiting with it
  CHECK(rig.world.occupancy(StructureKind::Building)[1] == std::nullopt);
  CHECK(rig.events.events.empty());

  // The second A arrives: the B goes on top of the A layer.
  const std::uint32_t a1 = rig.world.addBlock(BlockType::A, {4.5, 10.5});
  s = rig.run(*plan, kLongEnough);
  CHECK(s == PlanStatus::kAchieved);
  CHECK_FALSE(rig.prod.held().has_value());
  CHECK(rig.world.cellOfBlock(StructureKind::Building, b) == 2);
  CHECK(rig.world.cellOfBlock(StructureKind::Building, a0) == 0);
  CHECK(rig.world.cellOfBlock(StructureKind::Building, a1) == 1);
  CHECK(rig.events.events.empty());  // the building raises no drop event
}

TEST_CASE(
    "carriers of a layer wait for the gate each in front of the cell their block's id picks") {
  // Building cells at x = 4.0, 4.5, 5.0, 5.5 (y = 10.5, delivered from the south); one A below
  // two B's, so the B layer is cells 1 and 2. Block 0 has offset 0 (cell 1, first row, 3 m
  // out), block 1 offset 1 (cell 2, second row, 1.2 m further out): neighbours a metre apart.
  struct Case {
    std::uint32_t block;
    Vec2 spot;
    int cell;
  };
  for (const Case& c : {Case{0, {4.5, 7.5}, 1}, Case{1, {5.0, 6.3}, 2}}) {
    CAPTURE(c.block);
    Rig rig({7.0, 6.0});
    rig.useProd({BlockType::B});
    rig.knowledge.totals = {1, 2, 0};
    rig.world.addBlock(BlockType::B, {8.5, 10.5});  // id 0, in its tower
    rig.world.addBlock(BlockType::B, {9.0, 10.5});  // id 1
    auto plan = startDeliver(rig, "Add-object-B", c.block, rig.world.block(c.block).pos);
    CHECK(rig.run(*plan, 1500) == PlanStatus::kRunning);
    CHECK(rig.prod.held() == physics::BlockId{c.block});
    // In front of its cell, and at its row (the navigator stops within 0.35 m of a point).
    CHECK(std::abs(rig.pos().x - c.spot.x) < 0.1);
    CHECK(std::abs(rig.pos().y - c.spot.y) < 0.35);

    rig.world.addBlock(BlockType::A, {4.0, 10.5});  // the A layer is complete
    CHECK(rig.run(*plan, kLongEnough) == PlanStatus::kAchieved);
    CHECK(rig.world.cellOfBlock(StructureKind::Building, c.block) == c.cell);
  }
}

TEST_CASE("add-object-B takes its block straight off the B tower when the A layer is complete") {
  Rig rig({7.0, 6.0});
  rig.useProd({BlockType::B});
  rig.knowledge.totals = {1, 2, 0};
  rig.world.addBlock(BlockType::A, {4.0, 10.5});
  const std::uint32_t other_b = rig.world.addBlock(BlockType::B, {8.5, 10.5});
  const std::uint32_t b = rig.world.addBlock(BlockType::B, {9.0, 10.5});
  auto plan = startDeliver(rig, "Add-object-B", b, {9.0, 10.5});
  CHECK(rig.run(*plan, kLongEnough) == PlanStatus::kAchieved);
  CHECK(rig.world.cellOfBlock(StructureKind::Building, b) == 1);
  // Its neighbour in the tower stays where it was.
  CHECK(rig.world.cellOfBlock(StructureKind::BTower, other_b) == 0);
  CHECK(rig.world.block(other_b).shoved < 0.02);
}

TEST_CASE("add-object-B counts only A's as the layer below") {
  Rig rig({7.0, 6.0});
  rig.useProd({BlockType::B});
  rig.knowledge.totals = {2, 2, 0};
  rig.world.addBlock(BlockType::A, {4.0, 10.5});
  rig.world.addBlock(BlockType::B, {4.5, 10.5});  // a B where the second A belongs
  const std::uint32_t b = rig.world.addBlock(BlockType::B, {8.5, 10.5});
  auto plan = startDeliver(rig, "Add-object-B", b, {8.5, 10.5});
  bool on_building = false;
  const PlanStatus s = rig.run(*plan, 1500, [&] {
    on_building = on_building || rig.world.cellOfBlock(StructureKind::Building, b).has_value();
    return false;
  });
  CHECK(s == PlanStatus::kRunning);
  CHECK_FALSE(on_building);
}

TEST_CASE("add-object-C waits for the A and B layers and then goes above them") {
  Rig rig({7.0, 6.0});
  rig.knowledge.totals = {1, 1, 1};
  rig.world.addBlock(BlockType::A, {4.0, 10.5});
  const std::uint32_t c = rig.world.addBlock(BlockType::C, {1.5, 10.5});  // in its tower
  auto plan = startDeliver(rig, "Add-object-C", c, {1.5, 10.5});
  bool on_building = false;
  PlanStatus s = rig.run(*plan, 1500, [&] {
    on_building = on_building || rig.world.cellOfBlock(StructureKind::Building, c).has_value();
    return false;
  });
  CHECK(s == PlanStatus::kRunning);
  CHECK_FALSE(on_building);
  CHECK(rig.prod.held() == physics::BlockId{c});

  rig.world.addBlock(BlockType::B, {4.5, 10.5});
  s = rig.run(*plan, kLongEnough);
  CHECK(s == PlanStatus::kAchieved);
  CHECK(rig.world.cellOfBlock(StructureKind::Building, c) == 2);
}

TEST_CASE("halting a push while carrying drops the block where it is and stops the robot") {
  Rig rig({6.0, 2.0});
  rig.knowledge.totals = {1, 0, 0};
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {8.0, 4.0});
  auto plan = startDeliver(rig, "Push-object-A", a, {8.0, 4.0});
  int carrying = 0;
  const PlanStatus s = rig.run(*plan, kLongEnough, [&] {
    carrying = plan->phase() == "carry" ? carrying + 1 : 0;
    return carrying >= 25;  // well on the way to the building
  });
  REQUIRE(s == PlanStatus::kRunning);
  REQUIRE(rig.prod.held() == physics::BlockId{a});
  REQUIRE(length(rig.me().vel) > 0.1);

  plan->halt();
  CHECK_FALSE(rig.prod.held().has_value());
  const Vec2 block_at = rig.world.block(a).pos;
  const Vec2 robot_at = rig.pos();
  for (int i = 0; i < 20; ++i) {
    rig.world.advance();
  }
  CHECK(dist(rig.pos(), robot_at) < 1e-9);
  CHECK(dist(rig.world.block(a).pos, block_at) < 1e-9);
  CHECK_FALSE(rig.world.cellOfBlock(StructureKind::Building, a).has_value());
  CHECK(dist(block_at, {8.0, 4.0}) > 0.5);  // it was dropped on the way, not put back
}

TEST_CASE("halting a push while docking drops the block short of the cell and stops the robot") {
  Rig rig({6.0, 2.0});
  rig.knowledge.totals = {1, 0, 0};
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {8.0, 4.0});
  auto plan = startDeliver(rig, "Push-object-A", a, {8.0, 4.0});
  const PlanStatus s = rig.run(*plan, kLongEnough, [&] {
    return plan->phase() == "dock" && rig.world.block(a).pos.y > 9.8;
  });
  REQUIRE(s == PlanStatus::kRunning);
  plan->halt();
  CHECK_FALSE(rig.prod.held().has_value());
  const Vec2 block_at = rig.world.block(a).pos;
  const Vec2 robot_at = rig.pos();
  for (int i = 0; i < 20; ++i) {
    rig.world.advance();
  }
  CHECK(dist(rig.pos(), robot_at) < 1e-9);
  CHECK(dist(rig.world.block(a).pos, block_at) < 1e-9);
  CHECK(rig.events.events.empty());
}

TEST_CASE("a deliver plan whose prod cannot hold the block type is unachievable") {
  SUBCASE("an AC prod and a B") {
    Rig rig;
    const std::uint32_t b = rig.world.addBlock(BlockType::B, {7.0, 5.0});
    for (const char* goal : {"Push-object-B", "Add-object-B"}) {
      CAPTURE(goal);
      auto plan = startDeliver(rig, goal, b, {7.0, 5.0});
      CHECK(plan->tick() == PlanStatus::kUnachievable);
      CHECK(length(rig.me().vel) == 0.0);
    }
  }
  SUBCASE("a B prod and an A or a C") {
    Rig rig;
    rig.useProd({BlockType::B});
    const std::uint32_t a = rig.world.addBlock(BlockType::A, {7.0, 5.0});
    for (const char* goal : {"Push-object-A", "Push-object-C", "Add-object-C"}) {
      CAPTURE(goal);
      auto plan = startDeliver(rig, goal, a, {7.0, 5.0});
      CHECK(plan->tick() == PlanStatus::kUnachievable);
    }
  }
  SUBCASE("no prod at all") {
    Rig rig;
    rig.env.caps.prod = nullptr;
    const std::uint32_t a = rig.world.addBlock(BlockType::A, {7.0, 5.0});
    auto plan = startDeliver(rig, "Push-object-A", a, {7.0, 5.0});
    CHECK(plan->tick() == PlanStatus::kUnachievable);
  }
}

TEST_CASE("a deliver plan with missing or malformed object, x or y is unachievable") {
  const core::TaskParams good{{"object", "0"}, {"x", "7.000"}, {"y", "5.000"}};
  struct Case {
    const char* what;
    const char* key;
    const char* value;  ///< null: the parameter is left out
  };
  for (const Case& c :
       {Case{"no x", "x", nullptr}, Case{"no y", "y", nullptr},
        Case{"no object", "object", nullptr}, Case{"x not a number", "x", "abc"},
        Case{"y with trailing text", "y", "5.0m"}, Case{"empty object", "object", ""}}) {
    CAPTURE(c.what);
    Rig rig;
    rig.world.addBlock(BlockType::A, {7.0, 5.0});
    core::TaskParams params = good;
    if (c.value == nullptr) {
      params.erase(c.key);
    } else {
      params[c.key] = c.value;
    }
    auto plan = rig.make("Push-object-A");
    plan->start(task("Push-object-A", params));
    CHECK(plan->tick() == PlanStatus::kUnachievable);
    CHECK(length(rig.me().vel) == 0.0);
  }
}

TEST_CASE("a push plan's remaining estimate is positive and shrinks as the robot approaches") {
  Rig rig({10.0, 1.5});
  rig.knowledge.totals = {1, 0, 0};
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {3.0, 4.0});
  auto plan = startDeliver(rig, "Push-object-A", a, {3.0, 4.0});
  const core::Turn first = plan->estimateRemaining();
  CHECK(first > 0);
  core::Turn at_grab = 0;
  bool positive = true;
  const PlanStatus s = rig.run(*plan, kLongEnough, [&] {
    positive = positive && plan->estimateRemaining() > 0;
    if (at_grab == 0 && rig.prod.held()) {
      at_grab = plan->estimateRemaining();
    }
    if (rig.turns_run == 40) {
      CHECK(plan->estimateRemaining() < first);
    }
    return false;
  });
  CHECK(s == PlanStatus::kAchieved);
  CHECK(positive);
  CHECK(at_grab > 0);
  CHECK(at_grab < first);
}

TEST_CASE("a push plan waits while another robot stands at the staging point, then delivers") {
  Rig rig({6.0, 2.0});
  rig.knowledge.totals = {1, 0, 0};
  const std::uint32_t other = rig.world.addRobot({4.0, 9.2});  // cell 0's staging point
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {7.0, 5.0});
  auto plan = startDeliver(rig, "Push-object-A", a, {7.0, 5.0});
  bool on_building = false;
  int carrying = 0;
  PlanStatus s = rig.run(*plan, 2000, [&] {
    on_building = on_building || rig.world.cellOfBlock(StructureKind::Building, a).has_value();
    carrying += plan->phase() == "carry" ? 1 : 0;
    return carrying >= 400;
  });
  CHECK(s == PlanStatus::kRunning);
  CHECK_FALSE(on_building);
  CHECK(rig.prod.held() == physics::BlockId{a});
  CHECK(dist(rig.world.robot(other).pos, {4.0, 9.2}) < 1e-9);  // not shoved aside

  rig.world.removeRobot(other);
  s = rig.run(*plan, kLongEnough);
  CHECK(s == PlanStatus::kAchieved);
  CHECK(rig.world.cellOfBlock(StructureKind::Building, a) == 0);
}

TEST_CASE("a push plan docks into the next free cell when its cell is taken meanwhile") {
  Rig rig({6.0, 2.0});
  rig.knowledge.totals = {2, 0, 0};
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {7.0, 5.0});
  auto plan = startDeliver(rig, "Push-object-A", a, {7.0, 5.0});
  PlanStatus s = rig.run(*plan, kLongEnough, [&] { return plan->phase() == "dock"; });
  REQUIRE(s == PlanStatus::kRunning);
  const std::uint32_t other = rig.world.addBlock(BlockType::A, {4.0, 10.5});  // someone was quicker
  s = rig.run(*plan, kLongEnough);
  CHECK(s == PlanStatus::kAchieved);
  CHECK(rig.world.cellOfBlock(StructureKind::Building, a) == 1);
  CHECK(rig.world.cellOfBlock(StructureKind::Building, other) == 0);
}

TEST_CASE("a push plan holds its block and waits while the structure is full") {
  Rig rig({6.0, 2.0});
  rig.useProd({BlockType::B});
  rig.knowledge.totals = {0, 3, 0};
  rig.world.addBlock(BlockType::B, {8.5, 10.5});
  rig.world.addBlock(BlockType::B, {9.0, 10.5});
  const std::uint32_t b = rig.world.addBlock(BlockType::B, {6.0, 5.0});
  auto plan = startDeliver(rig, "Push-object-B", b, {6.0, 5.0});
  CHECK(rig.run(*plan, 1500) == PlanStatus::kRunning);
  CHECK(rig.prod.held() == physics::BlockId{b});
  CHECK(rig.events.events.empty());
}

TEST_CASE("a push plan finds its block by sonar when the reported position is off") {
  Rig rig({6.0, 2.0});
  rig.knowledge.totals = {1, 0, 0};
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {7.0, 5.0});
  auto plan = startDeliver(rig, "Push-object-A", a, {7.25, 4.8});
  CHECK(rig.run(*plan, kLongEnough) == PlanStatus::kAchieved);
  CHECK(rig.world.cellOfBlock(StructureKind::Building, a) == 0);
}

TEST_CASE("a push plan searches for a block that is no longer where it was reported") {
  Rig rig({6.0, 2.0}, 3);
  rig.knowledge.totals = {1, 0, 0};
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {9.5, 6.5});
  auto plan = startDeliver(rig, "Push-object-A", a, {2.5, 4.0});  // 7 m off
  CHECK(rig.run(*plan, 5000) == PlanStatus::kAchieved);
  CHECK(rig.world.cellOfBlock(StructureKind::Building, a) == 0);
}

TEST_CASE("a block against a wall is taken from another side, regripped and delivered") {
  Rig rig({6.0, 3.0});
  rig.knowledge.totals = {1, 0, 0};
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {7.0, 0.3});  // south face on the wall
  auto plan = startDeliver(rig, "Push-object-A", a, {7.0, 0.3});
  CHECK(rig.run(*plan, kLongEnough) == PlanStatus::kAchieved);
  CHECK(rig.world.cellOfBlock(StructureKind::Building, a) == 0);
  CHECK(dist(rig.world.block(a).pos, {4.0, 10.5}) < 0.06);
}

TEST_CASE("a push plan takes its block from another side when a robot stands on the open side") {
  Rig rig({6.0, 2.0});
  rig.knowledge.totals = {1, 0, 0};
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {7.0, 5.0});
  const std::uint32_t other = rig.world.addRobot({7.0, 4.2});  // right in front of it
  auto plan = startDeliver(rig, "Push-object-A", a, {7.0, 5.0});
  CHECK(rig.run(*plan, kLongEnough) == PlanStatus::kAchieved);
  CHECK(rig.world.cellOfBlock(StructureKind::Building, a) == 0);
  CHECK(dist(rig.world.block(a).pos, {4.0, 10.5}) < 0.06);  // docked straight despite the regrip
  CHECK(dist(rig.world.robot(other).pos, {7.0, 4.2}) < 1e-9);
}

TEST_CASE("two robots pushing at once fill the two lowest cells") {
  Rig rig({3.0, 2.0}, 21);
  rig.knowledge.totals = {2, 0, 0};
  Teammate mate(rig, {9.0, 2.0}, {BlockType::A, BlockType::C}, 22);
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {3.0, 5.0});
  const std::uint32_t b = rig.world.addBlock(BlockType::A, {8.0, 5.0});
  auto mine = startDeliver(rig, "Push-object-A", a, {3.0, 5.0});
  auto theirs = makePlan("Push-object-A", mate.env);
  theirs->start(task("Push-object-A", blockParams(b, {8.0, 5.0})));
  PlanStatus s1 = PlanStatus::kRunning;
  PlanStatus s2 = PlanStatus::kRunning;
  for (int i = 0; i < kLongEnough && (s1 == PlanStatus::kRunning || s2 == PlanStatus::kRunning);
       ++i) {
    if (s1 == PlanStatus::kRunning) {
      s1 = mine->tick();
    }
    if (s2 == PlanStatus::kRunning) {
      s2 = theirs->tick();
    }
    rig.world.advance();
  }
  CHECK(s1 == PlanStatus::kAchieved);
  CHECK(s2 == PlanStatus::kAchieved);
  const auto ca = rig.world.cellOfBlock(StructureKind::Building, a);
  const auto cb = rig.world.cellOfBlock(StructureKind::Building, b);
  REQUIRE(ca.has_value());
  REQUIRE(cb.has_value());
  CHECK(((*ca == 0 && *cb == 1) || (*ca == 1 && *cb == 0)));
  const StructureDef& building = rig.geometry(StructureKind::Building);
  CHECK(dist(rig.world.block(a).pos, building.cellCentre(*ca)) < 0.06);
  CHECK(dist(rig.world.block(b).pos, building.cellCentre(*cb)) < 0.06);
}

// Regression (see navigator_test.cpp): the way to a block lying behind a row of cells needs two
// routing corners.
TEST_CASE("a push plan fetches a block lying behind the building") {
  Rig rig({6.0, 2.0});
  rig.knowledge.totals = {3, 0, 0};
  rig.world.addBlock(BlockType::A, {4.0, 10.5});
  rig.world.addBlock(BlockType::A, {4.5, 10.5});
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {4.75, 11.4});
  auto plan = startDeliver(rig, "Push-object-A", a, {4.75, 11.4});
  bool finite = true;
  const PlanStatus s = rig.run(*plan, 6000, [&] {
    finite = std::isfinite(rig.pos().x) && std::isfinite(rig.pos().y);
    return !finite;
  });
  CHECK(finite);
  CHECK(s == PlanStatus::kAchieved);
  CHECK(rig.world.cellOfBlock(StructureKind::Building, a) == 2);
}

TEST_CASE("a push plan knows its block where it saw it and, once held, where the robot is") {
  Rig rig({6.0, 2.0});
  rig.knowledge.totals = {1, 0, 0};
  // Reported at (8, 4), but it lies half a metre further east.
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {8.5, 4.0});
  auto plan = startDeliver(rig, "Push-object-A", a, {8.0, 4.0});
  const Vec2 somewhere{1.0, 1.0};
  REQUIRE(plan->objectPosition(somewhere).has_value());
  CHECK(dist(*plan->objectPosition(somewhere), {8.0, 4.0}) < 1e-12);  // as the task says
  std::optional<Vec2> seen;
  const PlanStatus s = rig.run(*plan, kLongEnough, [&] {
    if (!rig.prod.held()) {
      seen = plan->objectPosition(somewhere);
    }
    return plan->phase() == "carry";
  });
  REQUIRE(s == PlanStatus::kRunning);
  REQUIRE(seen.has_value());
  CHECK(dist(*seen, {8.5, 4.0}) < 0.15);  // located by its own sensors before the grab
  // Held: the block is wherever the robot is.
  CHECK(dist(*plan->objectPosition(somewhere), somewhere) < 1e-12);
  CHECK_FALSE(rig.make("Find-object-A")->objectPosition(somewhere).has_value());
}
