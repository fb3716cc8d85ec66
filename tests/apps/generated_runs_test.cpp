// Generated scenarios of the completion sweep (configs/experiments/scale.xml) that complete:
// random placement, the run's seed places the robots and blocks, default turn limit.
// The seeds are ones on which both allocators complete at loss 0 and 0.5 today; the sweep's
// table in docs/experiments.md lists those that do not.
#include <doctest/doctest.h>

#include "collbing/app/construction/generator.h"
#include "collbing/app/scenario.h"
#include "collbing/app/simulation.h"

using namespace collbing;
using namespace collbing::app;

namespace {

RunSummary runGenerated(int robots, std::uint64_t seed, const std::string& allocator, double loss,
                        int obstacles = 0, std::vector<FailureSpec> failures = {},
                        StructureLayout layout = StructureLayout::kRow) {
  auto load = loadScenario({});
  REQUIRE(load.scenario.has_value());
  GeneratorOptions o;
  o.robots = robots;
  o.placement = Placement::kRandom;
  o.seed = seed;
  o.obstacles = obstacles;
  o.layout = layout;
  auto g = generateScenario(o);
  REQUIRE(g.scenario.has_value());
  load.scenario->environment = std::move(g.scenario->environment);
  load.scenario->agents = std::move(g.scenario->agents);
  RunOptions ro;
  ro.seed = seed;
  ro.loss = loss;
  ro.allocator = allocator;
  ro.failures = std::move(failures);
  Simulation sim(*load.scenario, ro);
  return sim.run();
}

void checkCompletes(int robots, std::uint64_t seed, const std::string& allocator, double loss,
                    int obstacles = 0) {
  const RunSummary s = runGenerated(robots, seed, allocator, loss, obstacles);
  INFO(robots << " robots, seed " << seed << ", " << allocator << ", loss " << loss << ": "
              << s.turns << " turns; " << s.reason);
  CHECK(s.completed);
  CHECK(s.items_done == 7 * robots / 6);
}

}  // namespace

TEST_CASE("generated 6-robot scenarios complete with DEMiR-CF with and without message loss") {
  for (const std::uint64_t seed : {1u, 5u, 7u}) {
    for (const double loss : {0.0, 0.5}) {
      checkCompletes(6, seed, "demircf", loss);
    }
  }
}

TEST_CASE("generated 6-robot scenarios complete with the central planner") {
  for (const std::uint64_t seed : {1u, 5u, 7u}) {
    checkCompletes(6, seed, "central", 0.0);
  }
}

TEST_CASE("a generated 12-robot scenario (seed 5) completes with DEMiR-CF with and without loss") {
  checkCompletes(12, 5, "demircf", 0.0);
  checkCompletes(12, 5, "demircf", 0.5);
}

TEST_CASE("a generated 12-robot scenario (seed 8) completes with DEMiR-CF with and without loss") {
  checkCompletes(12, 8, "demircf", 0.0);
  checkCompletes(12, 8, "demircf", 0.5);
}

TEST_CASE("generated 12-robot scenarios complete with the central planner") {
  checkCompletes(12, 5, "central", 0.0);
  checkCompletes(12, 8, "central", 0.0);
}

TEST_CASE(
    "generated 12-robot scattered seed 9 completes with the central planner: its building faces "
    "a wall 4.2 m away, and the regrips there take the block from the open side") {
  // Before: the regrips put the block down 3.3 m out, its open side against the wall, took it
  // from the row's end again, and a dock held by the side shoved the last C block behind the
  // row (stall at turn 6850, 13 of 14; configs/experiments/layouts.xml, docs/experiments.md).
  const RunSummary s = runGenerated(12, 9, "central", 0.0, 0, {}, StructureLayout::kScattered);
  INFO(s.turns << " turns; " << s.reason);
  CHECK(s.completed);
  CHECK(s.items_done == 14);
}

TEST_CASE("generated 6-robot scenarios with 4 obstacles complete with every allocator") {
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    for (const char* allocator : {"demircf", "central", "cbba"}) {
      checkCompletes(6, seed, allocator, 0.0, 4);
    }
  }
}

TEST_CASE("generated 6-robot seed 4 with ac1 dead beside the last A block completes") {
  // ac1 dies at turn 1358 holding an A block, on its side facing the building; b2 dies at
  // 1473. The other constructor must take the block from another side past an idle robot
  // (DEMiR-CF at loss 0.75 and CBBA at loss 0 stalled there).
  for (const auto& [allocator, loss] : {std::pair{"demircf", 0.75}, std::pair{"cbba", 0.0}}) {
    const RunSummary s =
        runGenerated(6, 4, allocator, loss, 0, {{"ac1", 1358, {}}, {"b2", 1473, {}}});
    INFO(allocator << ", loss " << loss << ": " << s.turns << " turns; " << s.reason);
    CHECK(s.completed);
    CHECK(s.items_done == 7);
  }
}

TEST_CASE("generated 12-robot runs with a block lost at a tower or loose in its lanes complete") {
  // DEMiR-CF, loss 0.75, two failures each. Seed 6: ac4 dies docking a C block 0.3 m out of
  // the C tower, far from where the block was found (found by searching the tower's front).
  // Seed 4: two loose C blocks lie in each other's lanes (their carriers must not wait).
  const RunSummary six =
      runGenerated(12, 6, "demircf", 0.75, 0, {{"searcher3", 886, {}}, {"ac4", 1355, {}}});
  INFO("seed 6: " << six.turns << " turns; " << six.reason);
  CHECK(six.completed);
  CHECK(six.items_done == 14);
  const RunSummary four =
      runGenerated(12, 4, "demircf", 0.75, 0, {{"ac2", 1358, {}}, {"b2", 1473, {}}});
  INFO("seed 4: " << four.turns << " turns; " << four.reason);
  CHECK(four.completed);
  CHECK(four.items_done == 14);
}
