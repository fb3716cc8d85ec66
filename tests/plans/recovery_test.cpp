// Deliver plans recovering from what the physical world does to them: a block that is not where
// it was, against a wall or in a corner, beside or behind a row; another robot, or a dead one,
// in the delivery lane; a crowd at one structure; and, when nothing helps, giving up in bounded
// time so that DEMiR-CF can auction the task again.
#include <doctest/doctest.h>

#include <optional>
#include <set>
#include <string>

#include "fake_world.h"

using namespace collbing;
using namespace collbing::plans;
using namespace collbing::plans::testing;

namespace {

/// Delivers `block` (reported at `reported`) with Push-object-A and checks it lands in `cell`.
void checkDelivered(Rig& rig, std::uint32_t block, Vec2 reported, int cell) {
  auto plan = startDeliver(rig, "Push-object-A", block, reported);
  CHECK(rig.run(*plan, kLongEnough) == PlanStatus::kAchieved);
  CHECK(rig.world.cellOfBlock(StructureKind::Building, block) == cell);
  CHECK(dist(rig.world.block(block).pos, rig.geometry(StructureKind::Building).cellCentre(cell)) <
        0.06);
  CHECK_FALSE(rig.prod.held().has_value());
}

}  // namespace

TEST_CASE("the give-up bounds are named and far below the old 6000 turns") {
  CHECK(kNoProgressTurns == 1200);
  CHECK(kSearchTurns == 2000);
  const PlanSettings s;
  CHECK(s.give_up_turns == kNoProgressTurns);
  CHECK(s.search_turns == kSearchTurns);
}

TEST_CASE("a block in a corner is taken from an open side and delivered") {
  for (const Vec2 corner : {Vec2{0.2, 0.2}, Vec2{11.8, 0.2}, Vec2{0.2, 6.0}}) {
    CAPTURE(corner.x);
    CAPTURE(corner.y);
    Rig rig({6.0, 3.0});
    rig.knowledge.totals = {1, 0, 0};
    const std::uint32_t a = rig.world.addBlock(BlockType::A, corner);
    checkDelivered(rig, a, corner, 0);
  }
}

TEST_CASE("a block beside the end of the building row is delivered without bumping the row") {
  Rig rig({6.0, 3.0});
  rig.knowledge.totals = {2, 0, 0};
  const std::uint32_t placed = rig.world.addBlock(BlockType::A, {4.0, 10.5});
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {3.1, 10.5});  // between C and building
  checkDelivered(rig, a, {3.1, 10.5}, 1);
  CHECK(rig.world.block(placed).shoved < 0.02);
}

TEST_CASE("a block moved away before the robot gets there is found by searching around") {
  Rig rig({6.0, 2.0}, 5);
  rig.knowledge.totals = {1, 0, 0};
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {7.0, 5.0});
  auto plan = startDeliver(rig, "Push-object-A", a, {7.0, 5.0});
  bool moved = false;
  bool searched = false;
  const PlanStatus s = rig.run(*plan, kLongEnough, [&] {
    if (!moved && dist(rig.pos(), {7.0, 5.0}) < 2.5) {
      rig.world.block(a).pos = {10.5, 8.0};  // somebody shoved it 4.6 m away
      moved = true;
    }
    searched = searched || plan->phase() == "search block";
    return false;
  });
  CHECK(moved);
  CHECK(searched);
  CHECK(s == PlanStatus::kAchieved);
  CHECK(rig.world.cellOfBlock(StructureKind::Building, a) == 0);
}

TEST_CASE("a block knocked off the prod while carrying is fetched again from where it fell") {
  Rig rig({6.0, 2.0});
  rig.knowledge.totals = {1, 0, 0};
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {8.0, 4.0});
  auto plan = startDeliver(rig, "Push-object-A", a, {8.0, 4.0});
  int carrying = 0;
  REQUIRE(rig.run(*plan, kLongEnough, [&] {
    carrying = plan->phase() == "carry" ? carrying + 1 : 0;
    return carrying >= 20;
  }) == PlanStatus::kRunning);
  const int drops = rig.prod.drops;
  rig.world.release(rig.ego);
  rig.world.block(a).pos = rig.world.block(a).pos + Vec2{1.2, 0.3};  // knocked aside
  CHECK(rig.run(*plan, kLongEnough) == PlanStatus::kAchieved);
  CHECK(rig.world.cellOfBlock(StructureKind::Building, a) == 0);
  CHECK(rig.prod.drops == drops + 1);  // only the drop into the cell
}

TEST_CASE("a block that cannot be found is reported unreachable once the search time is up") {
  Rig rig({6.0, 2.0});
  rig.knowledge.totals = {1, 0, 0};
  rig.env.settings.search_turns = 500;
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {-50.0, -50.0});  // gone
  auto plan = startDeliver(rig, "Push-object-A", a, {7.0, 5.0});
  int search_from = -1;
  const PlanStatus s = rig.run(*plan, kLongEnough, [&] {
    if (search_from < 0 && plan->phase() == "search block") {
      search_from = rig.turns_run;
    }
    return false;
  });
  CHECK(s == PlanStatus::kUnachievable);
  REQUIRE(search_from > 0);
  // Searching counts from the turn it began (the turn before it shows): exactly 500 + 1 later.
  CHECK(rig.turns_run - search_from == 501);
  CHECK(length(rig.me().vel) == 0.0);
}

TEST_CASE("a block already in its tower cell achieves the push at once and raises the event") {
  Rig rig({6.0, 2.0});
  rig.useProd({BlockType::B});
  rig.knowledge.totals = {1, 2, 0};
  // A robot failed while docking it: it lies in cell 1, but adjacentB was never raised.
  const std::uint32_t b = rig.world.addBlock(BlockType::B, {9.0, 10.5});
  auto plan = startDeliver(rig, "Push-object-B", b, {7.0, 6.0});
  CHECK(plan->tick() == PlanStatus::kAchieved);
  REQUIRE(rig.events.events.size() == 1);
  CHECK(rig.events.events[0].name == "adjacentB");
  CHECK(rig.events.events[0].params ==
        core::TaskParams{
            {"object", std::to_string(b)}, {"x", "9.000"}, {"y", "10.500"}, {"cell", "1"}});
  CHECK(rig.prod.drops == 0);
}

TEST_CASE("a dead robot on the lowest free cell's staging point: the block takes another lane") {
  Rig rig({6.0, 2.0});
  rig.knowledge.totals = {3, 0, 0};
  const std::uint32_t dead = rig.world.addRobot({4.0, 9.2});  // cell 0's staging point
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {7.0, 5.0});
  // Cell 1's staging point is half a metre from the dead robot: cell 2 is the first clear lane.
  checkDelivered(rig, a, {7.0, 5.0}, 2);
  CHECK(dist(rig.world.robot(dead).pos, {4.0, 9.2}) < 1e-9);
}

TEST_CASE("a lane that stays blocked makes the push give up after give_up_turns, block dropped") {
  Rig rig({6.0, 2.0});
  rig.knowledge.totals = {1, 0, 0};  // one A: cell 0 is the only cell of its layer
  rig.env.settings.give_up_turns = 300;
  rig.world.addRobot({4.0, 9.2});  // dead on cell 0's staging point
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {7.0, 5.0});
  auto plan = startDeliver(rig, "Push-object-A", a, {7.0, 5.0});
  bool held = false;
  const PlanStatus s = rig.run(*plan, kLongEnough, [&] {
    held = held || rig.prod.held().has_value();
    return false;
  });
  CHECK(s == PlanStatus::kUnachievable);
  CHECK(held);
  // The way to the waiting point takes well under 300 turns; then 300 turns without progress,
  // besides the time spent pushing the blocker, which does not count (a few pushes per plan).
  CHECK(rig.turns_run > 300);
  CHECK(rig.turns_run < 1200);
  CHECK_FALSE(rig.prod.held().has_value());
  CHECK(length(rig.me().vel) == 0.0);
  CHECK_FALSE(rig.world.cellOfBlock(StructureKind::Building, a).has_value());
}

TEST_CASE("waiting for the gate does not count as no progress") {
  Rig rig({7.0, 6.0});
  rig.useProd({BlockType::B});
  rig.knowledge.totals = {2, 1, 0};
  rig.env.settings.give_up_turns = 200;
  rig.world.addBlock(BlockType::A, {4.0, 10.5});
  const std::uint32_t b = rig.world.addBlock(BlockType::B, {8.5, 10.5});
  auto plan = startDeliver(rig, "Add-object-B", b, {8.5, 10.5});
  CHECK(rig.run(*plan, 1500) == PlanStatus::kRunning);  // gate shut all along: still waiting
  rig.world.addBlock(BlockType::A, {4.5, 10.5});
  CHECK(rig.run(*plan, kLongEnough) == PlanStatus::kAchieved);
  CHECK(rig.world.cellOfBlock(StructureKind::Building, b) == 2);
}

TEST_CASE("a carrier whose gate cell's lane is blocked waits in front of the lane it switched to") {
  // Building cells at x = 4.0 .. 5.5; one A below three B's, so the B layer is cells 1 to 3.
  // Block 0's offset picks cell 1, whose staging point a dead robot holds; cell 2's staging
  // point is half a metre from it, so cell 3 is the clear lane. Until the gate opens the
  // carrier waits 3 m in front of cell 3, not sent back to cell 1 every other turn.
  Rig rig({7.0, 6.0});
  rig.useProd({BlockType::B});
  rig.knowledge.totals = {1, 3, 0};
  const std::uint32_t b = rig.world.addBlock(BlockType::B, {8.5, 10.5});  // id 0, in its tower
  const std::uint32_t dead = rig.world.addRobot({4.5, 9.2});
  auto plan = startDeliver(rig, "Add-object-B", b, {8.5, 10.5});
  CHECK(rig.run(*plan, 1500) == PlanStatus::kRunning);  // gate shut all along
  CHECK(rig.prod.held() == physics::BlockId{b});
  CHECK(std::abs(rig.pos().x - 5.5) < 0.1);
  CHECK(std::abs(rig.pos().y - 7.5) < 0.35);

  rig.world.addBlock(BlockType::A, {4.0, 10.5});  // the A layer is complete
  CHECK(rig.run(*plan, kLongEnough) == PlanStatus::kAchieved);
  CHECK(rig.world.cellOfBlock(StructureKind::Building, b) == 3);
  CHECK(dist(rig.world.robot(dead).pos, {4.5, 9.2}) < 1e-9);
}

TEST_CASE("four robots delivering to the building at once place all four blocks") {
  Rig rig({2.0, 2.0}, 31);
  rig.knowledge.totals = {4, 0, 0};
  Teammate m1(rig, {5.0, 2.0}, {BlockType::A, BlockType::C}, 32);
  Teammate m2(rig, {8.0, 2.0}, {BlockType::A, BlockType::C}, 33);
  Teammate m3(rig, {11.0, 2.0}, {BlockType::A, BlockType::C}, 34);
  const std::vector<Vec2> at{{2.5, 5.0}, {5.0, 6.0}, {7.5, 5.0}, {10.0, 6.0}};
  std::vector<std::uint32_t> blocks;
  for (const Vec2& p : at) {
    blocks.push_back(rig.world.addBlock(BlockType::A, p));
  }
  std::vector<std::unique_ptr<Plan>> plans;
  plans.push_back(startDeliver(rig, "Push-object-A", blocks[0], at[0]));
  for (auto [mate, i] : {std::pair{&m1, 1}, std::pair{&m2, 2}, std::pair{&m3, 3}}) {
    plans.push_back(makePlan("Push-object-A", mate->env));
    plans.back()->start(task("Push-object-A", blockParams(blocks[i], at[i])));
  }
  std::vector<PlanStatus> status(4, PlanStatus::kRunning);
  int turns = 0;
  for (; turns < kLongEnough; ++turns) {
    bool running = false;
    for (std::size_t i = 0; i < 4; ++i) {
      if (status[i] == PlanStatus::kRunning) {
        status[i] = plans[i]->tick();
        running = running || status[i] == PlanStatus::kRunning;
      }
    }
    if (!running) {
      break;
    }
    rig.world.advance();
  }
  CHECK(turns < 2500);
  std::set<int> cells;
  for (std::size_t i = 0; i < 4; ++i) {
    CAPTURE(i);
    CHECK(status[i] == PlanStatus::kAchieved);
    const auto c = rig.world.cellOfBlock(StructureKind::Building, blocks[i]);
    REQUIRE(c.has_value());
    cells.insert(*c);
    CHECK(dist(rig.world.block(blocks[i]).pos,
               rig.geometry(StructureKind::Building).cellCentre(*c)) < 0.06);
  }
  CHECK(cells == std::set<int>{0, 1, 2, 3});
}

TEST_CASE("a block half docked with a dead robot behind it is taken by its corner, pulled out") {
  // A robot that died docking leaves its block 0.4 m out of its cell and stands right behind
  // it (seeds 4 and 25 of the seed's design): the open side is taken, the ends lie on the row.
  Rig rig({6.0, 3.0});
  rig.knowledge.totals = {4, 0, 0};
  const std::uint32_t placed = rig.world.addBlock(BlockType::A, {4.0, 10.5});  // cell 0
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {4.5, 10.1});       // cell 1, 0.4 out
  const std::uint32_t dead = rig.world.addRobot({4.5, 9.56});
  auto plan = startDeliver(rig, "Push-object-A", a, {4.5, 10.1});
  bool regripped = false;
  const PlanStatus s = rig.run(*plan, kLongEnough, [&] {
    regripped = regripped || plan->phase() == "regrip";
    return false;
  });
  CHECK(s == PlanStatus::kAchieved);
  CHECK(regripped);
  // Cells 1 and 2 have their staging points within 0.7 m of the dead robot: cell 3 it is.
  CHECK(rig.world.cellOfBlock(StructureKind::Building, a) == 3);
  CHECK(rig.world.block(placed).shoved < 0.02);
  CHECK(dist(rig.world.robot(dead).pos, {4.5, 9.56}) < 1e-9);
}

TEST_CASE("a dead robot on the block's open side: the block is taken from another side") {
  // Run r06 seed 4: the A/C robot died holding the block, on the side facing the building.
  Rig rig({6.0, 3.0});
  rig.knowledge.totals = {1, 0, 0};
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {6.0, 6.0});
  rig.world.addRobot({6.0, 5.47});
  checkDelivered(rig, a, {6.0, 6.0}, 0);
}

TEST_CASE("a block lost near its destination is found by searching the destination's front first") {
  // Run r12 seed 6: a robot died docking the block, 0.3 m out of its cell and far from where
  // the block had been found; the rings around that spot would take most of the search time.
  Rig rig({6.0, 2.0});
  rig.knowledge.totals = {2, 0, 0};
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {4.5, 10.2});
  auto plan = startDeliver(rig, "Push-object-A", a, {9.0, 2.5});
  int found_after = -1;
  const PlanStatus s = rig.run(*plan, kLongEnough, [&] {
    if (found_after < 0 && plan->phase() == "approach") {
      found_after = rig.turns_run;
    }
    return false;
  });
  CHECK(s == PlanStatus::kAchieved);
  CHECK(rig.world.cellOfBlock(StructureKind::Building, a) == 0);
  CAPTURE(found_after);
  CHECK(found_after > 0);
  CHECK(found_after < 400);
}

TEST_CASE(
    "a push-aside puts its block down where no robot stands within 1.3 m, not beside another "
    "dead robot") {
  Rig rig({6.0, 2.0});
  rig.knowledge.totals = {1, 0, 0};  // one A: cell 0 is the only cell of its layer
  const std::uint32_t blocker = rig.world.addRobot({4.0, 9.2});  // dead on cell 0's staging point
  // The blocker is pushed east from (3.38, 9.35); the first put-down point, a metre behind that
  // and 2.2 m further out, is (2.38, 7.15): this dead robot stands 0.45 m from it.
  const std::uint32_t beside = rig.world.addRobot({2.4, 7.6});
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {7.0, 5.0});
  auto plan = startDeliver(rig, "Push-object-A", a, {7.0, 5.0});
  std::optional<Vec2> robot_at;  // where the carrier stood when it put the block down
  std::optional<Vec2> block_at;
  rig.run(*plan, kLongEnough, [&] {
    if (plan->phase() == "push aside" && rig.prod.drops == 1) {
      robot_at = rig.pos();
      block_at = rig.world.block(a).pos;
    }
    return robot_at.has_value();
  });
  REQUIRE(robot_at.has_value());
  // The carrier drops the block within 0.2 m of the put-down point.
  CHECK(dist(*robot_at, rig.world.robot(beside).pos) >= 1.3 - 0.2);
  CHECK(dist(*robot_at, rig.world.robot(blocker).pos) >= 1.3 - 0.2);
  // Room for a robot (0.5 m) between the block (half of 0.4 m) and the dead robot (a radius).
  CHECK(dist(*block_at, rig.world.robot(beside).pos) >= 0.2 + 0.5 + 0.25);
}

TEST_CASE(
    "a carrier that reaches the staging point holding its block by its side regrips it in the "
    "open before docking, and the neighbouring cell's block is not shoved") {
  Rig rig({6.0, 2.0});
  rig.knowledge.totals = {2, 0, 0};
  const std::uint32_t placed = rig.world.addBlock(BlockType::A, {4.0, 10.5});  // cell 0
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {7.0, 5.0});
  auto plan = startDeliver(rig, "Push-object-A", a, {7.0, 5.0});
  // On its way the block slips to the prod's side: 0.3 m along the row from the robot's centre
  // (askew: more than 0.25 m).
  bool slipped = false;
  bool regripped = false;
  const PlanStatus s = rig.run(*plan, kLongEnough, [&] {
    if (!slipped && plan->phase() == "carry") {
      rig.me().held_offset = {0.3, 0.36};
      slipped = true;
    }
    regripped = regripped || (slipped && plan->phase() == "regrip");
    return false;
  });
  CHECK(s == PlanStatus::kAchieved);
  CHECK(slipped);
  CHECK(regripped);
  CHECK(rig.prod.drops == 2);  // the regrip's and the dock's
  CHECK(rig.world.cellOfBlock(StructureKind::Building, a) == 1);
  CHECK(dist(rig.world.block(a).pos, rig.geometry(StructureKind::Building).cellCentre(1)) < 0.06);
  CHECK(rig.world.block(placed).shoved < 0.02);
  CHECK(rig.world.cellOfBlock(StructureKind::Building, placed) == 0);
}

TEST_CASE(
    "after a regrip a robot on the way to the block's open side does not make the carrier take "
    "it from another side: it waits for the robot to give way and takes it straight") {
  // Run r60 seed 3 of the middle layout, central (ac9@5100..5650): the regrip spot lies about
  // 4 m out, where idle robots keep clear of the rows; each of three regrips found one on the
  // way in to the open side, took the block from the row's end again, and docked it held by
  // its side: the robot's body shoved the neighbouring cell's block behind the row.
  Rig rig({6.0, 2.0});
  rig.knowledge.totals = {2, 0, 0};
  const std::uint32_t placed = rig.world.addBlock(BlockType::A, {4.0, 10.5});  // cell 0
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {7.0, 5.0});
  auto plan = startDeliver(rig, "Push-object-A", a, {7.0, 5.0});
  bool slipped = false;
  std::optional<std::uint32_t> idle;
  int idle_turns = 0;
  std::optional<Vec2> regrip_grip;
  const PlanStatus s = rig.run(*plan, kLongEnough, [&] {
    if (!slipped && plan->phase() == "carry") {
      rig.me().held_offset = {0.3, 0.36};  // slipped to the prod's side (askew)
      slipped = true;
    }
    if (slipped && !idle && rig.prod.drops == 1) {
      // Put down by the regrip: an idle robot stands on the way in to the open side, 0.6 m
      // beyond the stand-off point, and steps away a little later.
      idle = rig.world.addRobot(rig.world.block(a).pos + Vec2{0.0, -(0.25 + 0.2 + 0.04 + 0.6)});
    }
    if (idle && ++idle_turns == 40) {
      rig.world.removeRobot(*idle);
    }
    if (idle && !regrip_grip && rig.prod.held()) {
      regrip_grip = *rig.prod.heldBlockPosition() - rig.pos();
    }
    return false;
  });
  CHECK(s == PlanStatus::kAchieved);
  REQUIRE(regrip_grip.has_value());
  CHECK(std::abs(regrip_grip->x) < 0.06);  // taken from the open side: straight in front
  CHECK(regrip_grip->y > 0.4);
  CHECK(rig.prod.drops == 2);  // the regrip's and the dock's: no second regrip
  CHECK(rig.world.cellOfBlock(StructureKind::Building, a) == 1);
  CHECK(rig.world.block(placed).shoved < 0.02);
}

TEST_CASE(
    "a regrip in front of a structure that faces a nearby wall puts the block down nearer the row, "
    "with room to take it from the open side") {
  // Run s12 seed 9 of the scattered layout: the building faced a wall 4.2 m away; put down
  // 3.3 m out, the block's open side lay against the wall and it was taken from the row's end
  // again. Here the building faces the south wall 3.5 m away.
  Rig rig({6.0, 1.5});
  StructureDef facing_wall = row({4.0, 3.5}, 4);
  rig.world.setStructure(StructureKind::Building, facing_wall);
  rig.knowledge.totals = {2, 0, 0};
  const std::uint32_t placed = rig.world.addBlock(BlockType::A, {4.0, 3.5});  // cell 0
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {8.0, 1.6});
  auto plan = startDeliver(rig, "Push-object-A", a, {8.0, 1.6});
  bool slipped = false;
  std::optional<double> put_down_out;
  std::optional<Vec2> regrip_grip;
  const PlanStatus s = rig.run(*plan, kLongEnough, [&] {
    if (!slipped && plan->phase() == "carry") {
      rig.me().held_offset = {0.3, 0.36};  // slipped to the prod's side (askew)
      slipped = true;
    }
    if (slipped && !put_down_out && rig.prod.drops == 1) {
      put_down_out = 3.5 - rig.pos().y;
    }
    if (put_down_out && !regrip_grip && rig.prod.held()) {
      regrip_grip = *rig.prod.heldBlockPosition() - rig.pos();
    }
    return false;
  });
  CHECK(s == PlanStatus::kAchieved);
  REQUIRE(put_down_out.has_value());
  CHECK(std::abs(*put_down_out - 2.0) < 0.2);  // not 3.3 m out, where the wall is
  REQUIRE(regrip_grip.has_value());
  CHECK(std::abs(regrip_grip->x) < 0.06);  // taken again from the open side
  CHECK(rig.prod.drops == 2);              // the regrip's and the dock's
  CHECK(rig.world.cellOfBlock(StructureKind::Building, a) == 1);
  CHECK(rig.world.block(placed).shoved < 0.02);
}
