#include <doctest/doctest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "fake_world.h"

using namespace collbing;
using namespace collbing::plans;
using namespace collbing::plans::testing;

namespace {

/// The position a found event reports.
Vec2 reported(const RaisedEvent& e) {
  return {std::stod(e.params.at("x")), std::stod(e.params.at("y"))};
}

}  // namespace

namespace {

/// Runs Find-object-A with one unidentified A at `offset` from the robot and checks the report.
void checkReportsAt(Vec2 offset) {
  CAPTURE(offset.x);
  CAPTURE(offset.y);
  Rig rig({6.0, 4.0});
  rig.knowledge.totals = {1, 0, 0};
  rig.world.addBlock(BlockType::B, {1.0, 1.0});  // so that the A's id is not 0
  const Vec2 at = rig.pos() + offset;
  const std::uint32_t a = rig.world.addBlock(BlockType::A, at);
  auto plan = rig.make("Find-object-A");
  plan->start(task("Find-object-A", {{"n", "1"}}));

  CHECK(rig.run(*plan, 5) == PlanStatus::kAchieved);
  REQUIRE(rig.events.events.size() == 1);
  const RaisedEvent& e = rig.events.events[0];
  CHECK(e.name == "foundA");
  CHECK(e.params.size() == 3);
  CHECK(e.params.at("object") == std::to_string(a));
  CHECK(dist(reported(e), at) < 0.15);
  CHECK(rig.world.block(a).identified);
}

}  // namespace

TEST_CASE("find-object-A reports an A in view with its id and centre, and is achieved") {
  // Face on to a sonar ray (rays every 22.5 degrees), and one between rays.
  for (const Vec2 offset : {Vec2{2.0, 0.0}, Vec2{0.0, -1.5}, Vec2{-0.7, 1.9}}) {
    checkReportsAt(offset);
  }
}

// PLAN BUG (reported): FindObjectPlan takes the block's centre to be the first sonar hit point
// plus half a block along that ray. That holds only for a ray meeting a face square on; for a ray
// meeting the face obliquely, or near a corner, the guess is off by up to the blob finder's
// tolerance (0.3 m): 0.153 m at (1.3, 1.1), 0.157 m at (-1.6, -0.5), 0.286 m at (-2.1, 1.1); over
// a grid of blocks 0.8..2.5 m away, 40 % of the reports are more than 0.15 m off.
TEST_CASE("find-object-A reports the centre of a block seen obliquely within 0.15 m" *
          doctest::may_fail()) {
  for (const Vec2 offset : {Vec2{1.3, 1.1}, Vec2{-1.6, -0.5}, Vec2{-2.1, 1.1}}) {
    checkReportsAt(offset);
  }
}

TEST_CASE("find-object-B and find-object-C report blocks of their own type") {
  for (const BlockType type : {BlockType::B, BlockType::C}) {
    const std::string letter(construction::blockTypeName(type));
    CAPTURE(letter);
    Rig rig({6.0, 4.0});
    rig.knowledge.totals = {1, 1, 1};
    rig.world.addBlock(BlockType::A, {6.0, 5.5});  // an A in view is not what is sought
    const std::uint32_t b = rig.world.addBlock(type, {7.5, 4.0});
    auto plan = rig.make("Find-object-" + letter);
    plan->start(task("Find-object-" + letter, {{"n", "1"}}));
    CHECK(rig.run(*plan, 5) == PlanStatus::kAchieved);
    REQUIRE(rig.events.events.size() == 1);
    CHECK(rig.events.events[0].name == "found" + letter);
    CHECK(rig.events.events[0].params.at("object") == std::to_string(b));
    CHECK(dist(reported(rig.events.events[0]), {7.5, 4.0}) < 0.15);
    CHECK_FALSE(rig.world.block(0).identified);
  }
}

TEST_CASE("find-object-A ignores B, C and identified A blocks, and keeps searching") {
  Rig rig({6.0, 4.0});
  rig.knowledge.totals = {2, 1, 1};
  rig.knowledge.founds = {1, 0, 0};
  const std::uint32_t b = rig.world.addBlock(BlockType::B, {8.0, 4.0});
  const std::uint32_t c = rig.world.addBlock(BlockType::C, {6.0, 6.0});
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {4.5, 3.0});
  rig.world.block(a).identified = true;    // someone else found this one
  rig.knowledge.covered_blocks.insert(a);  // and its Push-object-A is known
  auto plan = rig.make("Find-object-A");
  plan->start(task("Find-object-A", {{"n", "2"}}));

  const Vec2 start = rig.pos();
  double farthest = 0.0;
  const PlanStatus s = rig.run(*plan, 300, [&] {
    farthest = std::max(farthest, dist(rig.pos(), start));
    return false;
  });
  CHECK(s == PlanStatus::kRunning);
  CHECK(rig.events.events.empty());
  CHECK_FALSE(rig.world.block(b).identified);
  CHECK_FALSE(rig.world.block(c).identified);
  CHECK(farthest > 1.0);  // it wanders rather than standing still
  CHECK(plan->estimateRemaining() > 0);
}

TEST_CASE(
    "find-object-A reports again, where it saw it, an identified A that no task it knows of "
    "covers once kReportAgainTurns have passed since it first saw it") {
  Rig rig({6.0, 4.0});
  rig.knowledge.totals = {1, 0, 0};
  rig.world.addBlock(BlockType::B, {1.0, 1.0});  // so that the A's id is not 0
  const Vec2 at{8.0, 4.0};
  const std::uint32_t a = rig.world.addBlock(BlockType::A, at);
  rig.world.block(a).identified = true;  // its finder died with the report
  auto plan = rig.make("Find-object-A");
  plan->start(task("Find-object-A", {{"n", "1"}}));

  // In view from the first turn: watched, not yet reported.
  CHECK(rig.run(*plan, kReportAgainTurns) == PlanStatus::kRunning);
  CHECK(rig.events.events.empty());
  CHECK(rig.run(*plan, 1) == PlanStatus::kAchieved);
  REQUIRE(rig.events.events.size() == 1);
  const RaisedEvent& e = rig.events.events[0];
  CHECK(e.name == "foundA");
  CHECK(e.turn == kReportAgainTurns);
  CHECK(e.params.at("object") == std::to_string(a));
  CHECK(dist(reported(e), at) < 0.15);
}

TEST_CASE(
    "find-object-A does not report an identified A again once a task it knows of covers it, "
    "however long it watched it uncovered") {
  Rig rig({6.0, 4.0});
  rig.knowledge.totals = {1, 0, 0};
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {8.0, 4.0});
  rig.world.block(a).identified = true;
  auto plan = rig.make("Find-object-A");
  plan->start(task("Find-object-A", {{"n", "1"}}));

  CHECK(rig.run(*plan, kReportAgainTurns - 10) == PlanStatus::kRunning);
  rig.knowledge.covered_blocks.insert(a);  // the report reached this robot late
  CHECK(rig.run(*plan, 3 * kReportAgainTurns) == PlanStatus::kRunning);
  CHECK(rig.events.events.empty());
}

TEST_CASE("find-object-A is achieved at once, raising nothing, when every A is already found") {
  Rig rig({6.0, 4.0});
  rig.knowledge.totals = {2, 0, 0};
  rig.knowledge.founds = {2, 0, 0};
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {7.5, 4.0});
  auto plan = rig.make("Find-object-A");
  plan->start(task("Find-object-A", {{"n", "2"}}));
  CHECK(plan->tick() == PlanStatus::kAchieved);
  CHECK(rig.events.events.empty());
  CHECK_FALSE(rig.world.block(a).identified);
  CHECK(length(rig.me().vel) == 0.0);
}

TEST_CASE("find-object-A becomes achieved while searching once the team has found every A") {
  Rig rig({6.0, 4.0});
  rig.knowledge.totals = {1, 0, 0};
  auto plan = rig.make("Find-object-A");
  plan->start(task("Find-object-A", {{"n", "1"}}));
  CHECK(rig.run(*plan, 50) == PlanStatus::kRunning);
  rig.knowledge.founds = {1, 0, 0};  // another robot reported it
  CHECK(rig.run(*plan, 2) == PlanStatus::kAchieved);
  CHECK(rig.events.events.empty());
  CHECK(length(rig.me().vel) == 0.0);
}

TEST_CASE("find-object-A wanders the search area until it finds a distant A") {
  Rig rig({2.0, 2.0}, 11);
  rig.knowledge.totals = {1, 0, 0};
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {10.0, 7.0});
  auto plan = rig.make("Find-object-A");
  plan->start(task("Find-object-A", {{"n", "1"}}));
  bool inside = true;
  const PlanStatus s = rig.run(*plan, 5000, [&] {
    const Vec2 p = rig.pos();
    inside = inside && p.x > 0.0 && p.x < 12.0 && p.y > 0.0 && p.y < 12.0;
    return false;
  });
  CHECK(s == PlanStatus::kAchieved);
  CHECK(inside);
  REQUIRE(rig.events.events.size() == 1);
  CHECK(rig.events.events[0].params.at("object") == std::to_string(a));
  // Within the blob finder's tolerance (0.3 m): the sweep sees blocks up to 2.7 m beside its
  // path, often by one oblique ray (see the may_fail case above); the delivery plan measures the
  // block again when it gets there.
  CHECK(dist(reported(rig.events.events[0]), {10.0, 7.0}) < 0.3);
  CHECK(rig.world.block(a).shoved < 0.05);  // found by looking, not by bumping into it
}

TEST_CASE("find-object-A sweeps the whole search area: an A at its edge is found in one pass") {
  // The search area (x 1..11, y 1..8) is 5 x 4 squares of 2 m: one pass is about 20 squares,
  // some 45 m, under 600 turns at cruise speed. Blocks at the edges and in the corners are
  // found within that, from any start.
  for (const Vec2 at :
       {Vec2{1.2, 1.2}, Vec2{10.8, 1.2}, Vec2{10.8, 7.8}, Vec2{1.2, 7.8}, Vec2{6.0, 7.9}}) {
    for (const Vec2 start : {Vec2{6.0, 4.5}, Vec2{1.5, 7.5}, Vec2{10.5, 1.5}}) {
      CAPTURE(at.x);
      CAPTURE(at.y);
      CAPTURE(start.x);
      CAPTURE(start.y);
      Rig rig(start, 13);
      rig.knowledge.totals = {1, 0, 0};
      rig.world.addBlock(BlockType::A, at);
      auto plan = rig.make("Find-object-A");
      plan->start(task("Find-object-A", {{"n", "1"}}));
      CHECK(rig.run(*plan, 900) == PlanStatus::kAchieved);
    }
  }
}

TEST_CASE("one searcher finds the last block anywhere in a 12-robot arena within 3000 turns") {
  // The generated 12-robot arena (28.3 m square, search area 1..27.3 m) with one searcher left
  // for the last block (run r12 seed 3: a C near the south-east corner was never found; the
  // searcher's sweep left pockets of unvisited squares and revisited others). One pass of the
  // sweep must see every point of the area within the run's no-progress window (3000 turns).
  const Rect arena{{0.0, 0.0}, {28.3, 28.3}};
  const Rect area{{1.0, 1.0}, {27.3, 27.3}};
  for (const Vec2 at : {Vec2{25.6, 3.9}, Vec2{1.3, 1.3}, Vec2{27.0, 27.0}, Vec2{1.4, 26.8},
                        Vec2{14.0, 1.2}, Vec2{27.1, 14.0}, Vec2{12.7, 13.3}}) {
    for (const Vec2 start : {Vec2{6.0, 8.2}, Vec2{14.0, 26.0}, Vec2{26.0, 2.0}}) {
      CAPTURE(at.x);
      CAPTURE(at.y);
      CAPTURE(start.x);
      CAPTURE(start.y);
      Rig rig(start, 17, arena, area);
      rig.knowledge.totals = {0, 0, 1};
      const std::uint32_t c = rig.world.addBlock(BlockType::C, at);
      auto plan = rig.make("Find-object-C");
      plan->start(task("Find-object-C", {{"n", "1"}}));
      CHECK(rig.run(*plan, 3000) == PlanStatus::kAchieved);
      CHECK(rig.world.block(c).identified);
    }
  }
}

TEST_CASE(
    "find-object-B(n) steps round an obstacle in its way instead of passing the square over") {
  // Generated scenario r12, 8 obstacles, middle layout, random placement, seed 1: B block 8 at
  // (11.6, 2.7) lies between two obstacles in sector 1 of 4. The searcher heading west for that
  // square's centre (11, 3) met the tall box square on and stalled, and a stalled leg used to
  // count as the square's sweep: every pass gave the square up so and the block was never seen
  // (stalled at turn 9228). A stalled leg now steps aside and tries again.
  const Rect arena{{0.0, 0.0}, {28.3, 28.3}};
  const Rect area{{1.0, 1.0}, {27.3, 27.3}};
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    CAPTURE(seed);
    Rig rig({19.06, 3.99}, seed, arena, area);
    rig.world.addObstacle({{13.98, 2.30}, {15.31, 4.71}});
    rig.world.addObstacle({{8.61, 2.07}, {9.87, 3.77}});
    rig.knowledge.totals = {0, 4, 0};
    const std::uint32_t b = rig.world.addBlock(BlockType::B, {11.58, 2.71});
    auto plan = rig.make("Find-object-B");
    plan->start(task("Find-object-B", {{"n", "1"}}));
    rig.run(*plan, 1500, [&] { return !rig.events.events.empty(); });
    REQUIRE(rig.events.events.size() == 1);
    CHECK(rig.events.events[0].name == "foundB");
    CHECK(rig.events.events[0].params.at("object") == std::to_string(b));
    CHECK(dist(reported(rig.events.events[0]), {11.58, 2.71}) < 0.3);
    CHECK(rig.world.block(b).shoved == 0.0);  // seen, not bumped into
  }
}

TEST_CASE("halting find-object-A stops the robot") {
  Rig rig({6.0, 4.0});
  rig.knowledge.totals = {1, 0, 0};
  auto plan = rig.make("Find-object-A");
  plan->start(task("Find-object-A", {{"n", "1"}}));
  rig.run(*plan, 20);
  REQUIRE(length(rig.me().vel) > 0.1);
  plan->halt();
  const Vec2 at = rig.pos();
  for (int i = 0; i < 10; ++i) {
    rig.world.advance();
  }
  CHECK(dist(rig.pos(), at) < 1e-9);
}

TEST_CASE(
    "find-object-A(n) reports every A in its own sector, leaves the other sector's A, and "
    "is achieved once its sector is swept") {
  // Two A's to find: the search area (x 1..11, y 1..8) is cut into two sectors side by side,
  // x 1..6 for n = 1 and x 6..11 for n = 2.
  Rig rig({3.0, 4.0}, 5);
  rig.knowledge.totals = {2, 0, 0};
  const std::uint32_t near = rig.world.addBlock(BlockType::A, {2.0, 2.0});
  const std::uint32_t far = rig.world.addBlock(BlockType::A, {5.0, 7.2});
  const std::uint32_t other = rig.world.addBlock(BlockType::A, {9.0, 4.0});
  auto plan = rig.make("Find-object-A");
  plan->start(task("Find-object-A", {{"n", "1"}}));
  CHECK(rig.run(*plan, 1500) == PlanStatus::kAchieved);
  REQUIRE(rig.events.events.size() == 2);
  std::vector<std::string> objects;
  for (const auto& e : rig.events.events) {
    CHECK(e.name == "foundA");
    objects.push_back(e.params.at("object"));
  }
  std::sort(objects.begin(), objects.end());
  CHECK(objects == std::vector<std::string>{std::to_string(near), std::to_string(far)});
  CHECK_FALSE(rig.world.block(other).identified);
  CHECK(rig.pos().x < 6.5);  // it never left its sector
}

TEST_CASE("find-object-A(n) whose sector holds no A sweeps on and claims an A in another sector") {
  Rig rig({8.0, 4.0}, 5);
  rig.knowledge.totals = {2, 0, 0};
  const std::uint32_t a = rig.world.addBlock(BlockType::A, {2.0, 2.0});
  auto plan = rig.make("Find-object-A");
  plan->start(task("Find-object-A", {{"n", "2"}}));
  CHECK(rig.run(*plan, 1500) == PlanStatus::kAchieved);
  REQUIRE(rig.events.events.size() == 1);
  CHECK(rig.events.events[0].params.at("object") == std::to_string(a));
  CHECK(rig.world.block(a).identified);
}

TEST_CASE("find-object-A(n) passing an A of another sector on its way leaves it unclaimed") {
  // n = 2's sector is x 6..11; the robot starts at x 2, beside an A of sector 1.
  Rig rig({2.0, 4.0}, 5);
  rig.knowledge.totals = {2, 0, 0};
  const std::uint32_t passed = rig.world.addBlock(BlockType::A, {2.0, 5.5});
  auto plan = rig.make("Find-object-A");
  plan->start(task("Find-object-A", {{"n", "2"}}));
  CHECK(rig.run(*plan, 100, [&] { return rig.pos().x > 6.0; }) == PlanStatus::kRunning);
  CHECK(rig.pos().x > 6.0);
  CHECK(rig.events.events.empty());
  CHECK_FALSE(rig.world.block(passed).identified);
}

TEST_CASE(
    "find-object-A(n) claims an A of the next sector that lies in a square of its own sweep") {
  // The sweep's squares are 4 m from x 1: x 5..9 belongs to sector 2 (x 6..11), whose centre it
  // holds, so sector 1 never drives through it. An A at x 5.2 lies in sector 1, 0.8 m from the
  // border: sector 2's sweep passes it and reports it with its own A.
  Rig rig({8.0, 4.0}, 5);
  rig.knowledge.totals = {2, 0, 0};
  const std::uint32_t border = rig.world.addBlock(BlockType::A, {5.2, 4.0});
  const std::uint32_t own = rig.world.addBlock(BlockType::A, {9.5, 2.0});
  auto plan = rig.make("Find-object-A");
  plan->start(task("Find-object-A", {{"n", "2"}}));
  CHECK(rig.run(*plan, 1500) == PlanStatus::kAchieved);
  REQUIRE(rig.events.events.size() == 2);
  std::vector<std::string> objects;
  for (const auto& e : rig.events.events) {
    objects.push_back(e.params.at("object"));
  }
  std::sort(objects.begin(), objects.end());
  CHECK(objects == std::vector<std::string>{std::to_string(border), std::to_string(own)});
}
