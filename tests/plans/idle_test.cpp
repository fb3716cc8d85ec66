#include <doctest/doctest.h>

#include <algorithm>
#include <string>

#include "fake_world.h"

using namespace collbing;
using namespace collbing::plans;
using namespace collbing::plans::testing;

namespace {

/// Distance from `p` to the segment through a row's cell centres.
double distanceToRow(const StructureDef& s, Vec2 p) {
  const Vec2 a = s.cellCentre(0);
  const Vec2 b = s.cellCentre(s.cell_count - 1);
  const double t = std::clamp(physics::dot(p - a, b - a) / physics::dot(b - a, b - a), 0.0, 1.0);
  return dist(p, a + (b - a) * t);
}

}  // namespace

TEST_CASE("the idle plan moves a robot standing near a structure out of its delivery lane") {
  struct Case {
    std::string what;
    Vec2 start;
    StructureKind kind;
  };
  for (const Case& c : {Case{"in front of the building", {4.8, 9.3}, StructureKind::Building},
                        Case{"beside the B tower", {10.0, 10.0}, StructureKind::BTower},
                        Case{"in front of the C tower", {2.0, 8.5}, StructureKind::CTower}}) {
    CAPTURE(c.what);
    Rig rig(c.start);
    auto plan = makeIdlePlan(rig.env);
    REQUIRE(plan);
    plan->start(task("idle"));
    CHECK(rig.run(*plan, 600) == PlanStatus::kRunning);
    const StructureDef& s = rig.geometry(c.kind);
    CHECK(physics::dot(rig.pos() - s.origin, s.approach_normal) > 0.0);  // on the open side
    for (const StructureKind k :
         {StructureKind::Building, StructureKind::BTower, StructureKind::CTower}) {
      CHECK(distanceToRow(rig.geometry(k), rig.pos()) >= 3.0 - 1e-9);
    }
    // Once clear, it stands still.
    const Vec2 at = rig.pos();
    rig.run(*plan, 30);
    CHECK(dist(rig.pos(), at) < 1e-6);
    CHECK(plan->estimateRemaining() == 0);
  }
}

TEST_CASE("the idle plan leaves a robot far from every structure where it is") {
  Rig rig({6.0, 3.0});
  auto plan = makeIdlePlan(rig.env);
  plan->start(task("idle"));
  CHECK(rig.run(*plan, 100) == PlanStatus::kRunning);
  CHECK(dist(rig.pos(), {6.0, 3.0}) < 1e-9);
}

TEST_CASE("the idle plan leaves placed blocks alone while it moves away") {
  Rig rig({4.6, 9.6});
  const std::uint32_t a0 = rig.world.addBlock(BlockType::A, {4.0, 10.5});
  const std::uint32_t a1 = rig.world.addBlock(BlockType::A, {4.5, 10.5});
  auto plan = makeIdlePlan(rig.env);
  plan->start(task("idle"));
  rig.run(*plan, 600);
  CHECK(rig.pos().y < 10.5 - 3.0);
  CHECK(rig.world.block(a0).shoved < 0.02);
  CHECK(rig.world.block(a1).shoved < 0.02);
}

TEST_CASE("the idle plan takes a robot from behind a row around it to the open side") {
  Rig rig({4.75, 11.5});
  for (const double x : {4.0, 4.5, 5.0, 5.5}) {
    rig.world.addBlock(BlockType::A, {x, 10.5});
  }
  auto plan = makeIdlePlan(rig.env);
  plan->start(task("idle"));
  rig.run(*plan, 1500);
  CHECK(rig.pos().y < 10.5);
  CHECK(distanceToRow(rig.geometry(StructureKind::Building), rig.pos()) >= 3.0 - 1e-9);
  for (std::uint32_t i = 0; i < 4; ++i) {
    CHECK(rig.world.block(i).shoved == 0.0);
  }
}

TEST_CASE("halting the idle plan stops the robot") {
  Rig rig({4.8, 9.3});
  auto plan = makeIdlePlan(rig.env);
  plan->start(task("idle"));
  rig.run(*plan, 5);
  REQUIRE(length(rig.me().vel) > 0.0);
  plan->halt();
  CHECK(length(rig.me().vel) == 0.0);
}

TEST_CASE("idle robots standing shoulder to shoulder spread out to leave a passage") {
  Rig rig({6.0, 4.0});
  Teammate mate(rig, {6.6, 4.0}, {BlockType::A, BlockType::C}, 9);
  auto mine = makeIdlePlan(rig.env);
  auto theirs = makeIdlePlan(mate.env);
  mine->start(task("idle"));
  theirs->start(task("idle"));
  for (int i = 0; i < 300; ++i) {
    mine->tick();
    theirs->tick();
    rig.world.advance();
  }
  // Centres 1.6 m apart at least (within a few centimetres of the give-way step): a robot
  // carrying a block fits between them. Both stay out of the structures' clearance.
  CHECK(dist(rig.pos(), rig.world.robot(mate.id).pos) > 1.55);
  for (const Vec2 p : {rig.pos(), rig.world.robot(mate.id).pos}) {
    CHECK(distanceToRow(rig.geometry(StructureKind::Building), p) >= 3.7);
  }
  // And then they stand still.
  const Vec2 at = rig.pos();
  mine->tick();
  theirs->tick();
  rig.world.advance();
  CHECK(length(rig.me().vel) == 0.0);
  CHECK(dist(rig.pos(), at) < 1e-9);
}

TEST_CASE("an idle robot leaving a lane waits beside a robot standing where it would wait") {
  // A dead robot stands on the spot straight out from B tower cell 1 where the idle robot would
  // wait (4.2 m out); the idle robot waits 1.6 m along the row instead of pressing against it.
  Rig rig({9.0, 7.4});
  const std::uint32_t dead = rig.world.addRobot({9.0, 6.3});
  auto plan = makeIdlePlan(rig.env);
  plan->start(task("idle"));
  CHECK(rig.run(*plan, 600) == PlanStatus::kRunning);
  CHECK(dist(rig.pos(), rig.world.robot(dead).pos) > 1.45);
  CHECK(distanceToRow(rig.geometry(StructureKind::BTower), rig.pos()) >= 3.7);
  CHECK(dist(rig.world.robot(dead).pos, {9.0, 6.3}) < 0.05);
}
