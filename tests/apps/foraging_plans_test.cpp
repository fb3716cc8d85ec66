// The foraging plans against the fake world of tests/plans (fake_world.h): a kinematic 2-D world
// without Box2D. The rig's building row (4 cells of 0.5 m from (4.0, 10.5), delivered to from
// the south) is zone status 0, which is the foraging nest; food is kind 0 (the rig's A), ore
// kind 1 (its B).
#include <doctest/doctest.h>

#include "fake_world.h"
#include "foraging/plans.h"

using namespace collbing;
using namespace collbing::plans;
using namespace collbing::plans::testing;
using collbing::app::foraging::kFood;
using collbing::app::foraging::kOre;

namespace {

std::unique_ptr<Plan> startCarry(Rig& rig, const std::string& goal, std::uint32_t item,
                                 Vec2 reported) {
  auto plan = app::foraging::planRegistry().make(goal, rig.env);
  REQUIRE(plan != nullptr);
  plan->start(task(goal, blockParams(item, reported)));
  return plan;
}

}  // namespace

TEST_CASE("carry-food fetches its item and lets go of it in its cell of the nest") {
  Rig rig({6.0, 2.0});
  rig.useProd({BlockType::A});
  rig.world.addBlock(BlockType::A, {2.0, 6.0});  // item 0, not this task's
  const std::uint32_t food = rig.world.addBlock(BlockType::A, {7.0, 5.0});
  auto plan = startCarry(rig, "Carry-food", food, {7.0, 5.0});
  CHECK(rig.run(*plan, kLongEnough) == PlanStatus::kAchieved);
  CHECK_FALSE(rig.prod.held().has_value());
  CHECK_FALSE(rig.env.caps.prod->held().has_value());
  // Item 1 of a four-cell nest: cell 1 mod 4 = 1, centre (4.5, 10.5); let go within 0.3 m of it.
  CHECK(rig.world.cellOfBlock(StructureKind::Building, food) == 1);
  CHECK(dist(rig.world.block(food).pos, {4.5, 10.5}) < 0.3);
  CHECK(rig.world.cellOfBlock(StructureKind::Building, 0) == std::nullopt);  // left where it was
  CHECK(rig.events.events.empty());
}

TEST_CASE("carry-ore is unachievable at once for a robot whose prod cannot hold ore") {
  Rig rig({6.0, 2.0});
  rig.useProd({BlockType::A});  // a Gripper only: food
  const std::uint32_t ore = rig.world.addBlock(BlockType::B, {7.0, 5.0});
  auto plan = startCarry(rig, "Carry-ore", ore, {7.0, 5.0});
  CHECK(plan->tick() == PlanStatus::kUnachievable);
  CHECK(rig.world.block(ore).pos.x == 7.0);
  CHECK(rig.world.block(ore).pos.y == 5.0);
}

namespace {

/// Knowledge of a robot that believes `delivered` are in the nest.
class DeliveredKnowledge final : public app::foraging::ForagingKnowledge {
 public:
  int total(physics::ObjectKind) const override { return 0; }
  int found(physics::ObjectKind) const override { return 0; }
  bool covered(physics::ObjectKind, caps::BlockId) const override { return false; }
  std::vector<Item> delivered() const override { return items; }
  std::vector<Item> items;
};

}  // namespace

TEST_CASE("carry-food backs out of the nest along its approach normal before it is achieved") {
  Rig rig({6.0, 2.0});
  rig.useProd({BlockType::A});
  const std::uint32_t food = rig.world.addBlock(BlockType::A, {4.5, 8.0});
  auto plan = startCarry(rig, "Carry-food", food, {4.5, 8.0});
  CHECK(rig.run(*plan, kLongEnough) == PlanStatus::kAchieved);
  CHECK(rig.world.cellOfBlock(StructureKind::Building, food) == 0);
  // Cell half (0.25) + robot radius (0.25) + 0.6 m of clearance south of the row at y 10.5.
  CHECK(rig.world.robot(rig.ego).pos.y < 10.5 - 1.05);
}

TEST_CASE("carry-food is achieved at once when its item already lies in the nest") {
  Rig rig({6.0, 2.0});
  rig.useProd({BlockType::A});
  const std::uint32_t food = rig.world.addBlock(BlockType::A, {4.5, 10.5});  // in cell 1
  auto plan = startCarry(rig, "Carry-food", food, {7.0, 5.0});
  CHECK(plan->tick() == PlanStatus::kAchieved);
  CHECK_FALSE(rig.prod.held().has_value());
}

TEST_CASE("carry-food reports a food item it believes delivered lying outside the nest") {
  Rig rig({6.0, 6.0});
  rig.useProd({BlockType::A});
  DeliveredKnowledge knowledge;
  rig.env.knowledge = &knowledge;
  const std::uint32_t food = rig.world.addBlock(BlockType::A, {8.0, 5.0});
  const std::uint32_t shoved = rig.world.addBlock(BlockType::A, {6.0, 7.0});  // out of the nest
  const std::uint32_t ore = rig.world.addBlock(BlockType::B, {5.0, 6.0});     // ore: not its kind
  knowledge.items = {{shoved, kFood}, {ore, kOre}};
  auto plan = startCarry(rig, "Carry-food", food, {8.0, 5.0});
  CHECK(plan->tick() == PlanStatus::kRunning);
  REQUIRE(rig.events.events.size() == 1);
  CHECK(rig.events.events[0].name == "misplacedFood");
  CHECK(rig.events.events[0].params.at("object") == std::to_string(shoved));
  // Once per plan run.
  CHECK(plan->tick() == PlanStatus::kRunning);
  CHECK(rig.events.events.size() == 1);
}

TEST_CASE("carry-ore reports a delivered food item out of the nest as stray, for Return-food") {
  Rig rig({6.0, 6.0});
  rig.useProd({BlockType::B});
  DeliveredKnowledge knowledge;
  rig.env.knowledge = &knowledge;
  const std::uint32_t ore = rig.world.addBlock(BlockType::B, {8.0, 5.0});
  const std::uint32_t food = rig.world.addBlock(BlockType::A, {6.0, 7.0});  // out of the nest
  knowledge.items = {{food, kFood}};
  auto plan = startCarry(rig, "Carry-ore", ore, {8.0, 5.0});
  CHECK(plan->tick() == PlanStatus::kRunning);
  REQUIRE(rig.events.events.size() == 1);
  CHECK(rig.events.events[0].name == "strayFood");
  CHECK(rig.events.events[0].params.at("object") == std::to_string(food));
}

namespace {

std::unique_ptr<Plan> startFind(Rig& rig, const std::string& goal) {
  auto plan = app::foraging::planRegistry().make(goal, rig.env);
  REQUIRE(plan != nullptr);
  plan->start(task(goal, {{"n", "1"}}));
  return plan;
}

}  // namespace

TEST_CASE("find-food reports again, 200 turns on, an item identified before that no goal covers") {
  Rig rig({2.0, 2.0});
  rig.knowledge.totals = {1, 0, 0};
  rig.world.addBlock(BlockType::B, {10.0, 7.0});  // ore, so that the food's id is not 0
  const std::uint32_t food = rig.world.addBlock(BlockType::A, {3.5, 4.0});
  rig.world.block(food).identified = true;  // its finder failed, or its report was lost
  auto plan = startFind(rig, "Find-food");
  core::Turn first_seen = -1;
  rig.run(*plan, kLongEnough, [&] {
    if (first_seen < 0 && rig.blob_finder.calls > 0) {
      first_seen = rig.world.turn();
    }
    return !rig.events.events.empty();
  });
  REQUIRE(rig.events.events.size() == 1);
  const RaisedEvent& e = rig.events.events[0];
  CHECK(e.name == "foundFood");
  CHECK(e.params.at("object") == std::to_string(food));
  CHECK(e.turn - first_seen >= 200);
  CHECK(std::abs(std::stod(e.params.at("x")) - 3.5) < 0.3);
  CHECK(std::abs(std::stod(e.params.at("y")) - 4.0) < 0.3);
  // Reported once: the rest of the sweep raises nothing more.
  CHECK(rig.run(*plan, kLongEnough) == PlanStatus::kAchieved);
  CHECK(rig.events.events.size() == 1);
}

TEST_CASE("find-food does not report again an identified item a goal it knows of covers") {
  Rig rig({2.0, 2.0});
  rig.knowledge.totals = {1, 0, 0};
  const std::uint32_t food = rig.world.addBlock(BlockType::A, {3.5, 4.0});
  rig.world.block(food).identified = true;
  rig.knowledge.covered_blocks = {food};
  auto plan = startFind(rig, "Find-food");
  CHECK(rig.run(*plan, kLongEnough) == PlanStatus::kAchieved);
  CHECK(rig.events.events.empty());
}

TEST_CASE(
    "carry-food looks round where its item was seen and fetches it from where it was shoved") {
  Rig rig({6.0, 2.0});
  rig.useProd({BlockType::A});
  const std::uint32_t food = rig.world.addBlock(BlockType::A, {8.5, 6.5});
  // Seen at (3, 3), 6.8 m away: out of sonar range there and on a pass along the nest.
  auto plan = startCarry(rig, "Carry-food", food, {3.0, 3.0});
  CHECK(rig.run(*plan, kLongEnough) == PlanStatus::kAchieved);
  CHECK(rig.world.cellOfBlock(StructureKind::Building, food) == 0);
  CHECK(rig.events.events.empty());
}

TEST_CASE("carry-food finds an item shoved far from both the nest and where it was seen") {
  Rig rig({2.0, 6.0});
  rig.useProd({BlockType::A});
  // 7.6 m from where it was seen and 9 m from the nest's open side: only the sweep of the
  // arena's lanes passes within sonar range of it.
  const std::uint32_t food = rig.world.addBlock(BlockType::A, {10.5, 1.5});
  auto plan = startCarry(rig, "Carry-food", food, {3.0, 3.0});
  CHECK(rig.run(*plan, kLongEnough) == PlanStatus::kAchieved);
  CHECK(rig.world.cellOfBlock(StructureKind::Building, food) == 0);
}

TEST_CASE("carry-food whose item is nowhere to be found is unachievable once its search ends") {
  Rig rig({6.0, 2.0});
  rig.useProd({BlockType::A});
  const std::uint32_t food = rig.world.addBlock(BlockType::A, {100.0, 100.0});  // gone
  auto plan = startCarry(rig, "Carry-food", food, {3.0, 3.0});
  CHECK(rig.run(*plan, kLongEnough) == PlanStatus::kUnachievable);
  // Bounded: the search runs at most 2,500 turns (the give-up clock stops during it).
  CHECK(rig.turns_run < 2500 + 400);
  CHECK(rig.turns_run > 600);  // it looked (nest side, ring, lanes): 934 turns in this arena
  CHECK_FALSE(rig.prod.held().has_value());
  CHECK(rig.me().vel.x == 0.0);
  CHECK(rig.me().vel.y == 0.0);
}

TEST_CASE("carry-ore reports a stray food item again once it was back in the nest and out again") {
  Rig rig({6.0, 6.0});
  rig.useProd({BlockType::B});
  DeliveredKnowledge knowledge;
  rig.env.knowledge = &knowledge;
  const std::uint32_t ore = rig.world.addBlock(BlockType::B, {8.0, 5.0});
  const std::uint32_t food = rig.world.addBlock(BlockType::A, {6.0, 7.0});  // out of the nest
  knowledge.items = {{food, kFood}};
  auto plan = startCarry(rig, "Carry-ore", ore, {8.0, 5.0});
  CHECK(plan->tick() == PlanStatus::kRunning);
  CHECK(rig.events.count("strayFood") == 1);
  CHECK(plan->tick() == PlanStatus::kRunning);
  CHECK(rig.events.count("strayFood") == 1);  // still out: not again
  rig.world.block(food).pos = {4.5, 10.5};    // carried back into cell 1
  CHECK(plan->tick() == PlanStatus::kRunning);
  CHECK(rig.events.count("strayFood") == 1);
  rig.world.block(food).pos = {6.0, 7.2};  // shoved out once more
  CHECK(plan->tick() == PlanStatus::kRunning);
  REQUIRE(rig.events.count("strayFood") == 2);
  CHECK(rig.events.events[1].params.at("object") == std::to_string(food));
}
