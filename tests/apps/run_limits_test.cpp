#include <doctest/doctest.h>

#include "collbing/app/generator.h"
#include "collbing/app/scenario.h"
#include "collbing/app/simulation.h"

using namespace collbing;
using namespace collbing::app;

namespace {

Scenario generated(int robots, std::uint64_t seed) {
  auto load = loadScenario({});
  REQUIRE(load.scenario.has_value());
  GeneratorOptions o;
  o.robots = robots;
  o.seed = seed;
  o.placement = Placement::kRandom;
  auto g = generateScenario(o);
  REQUIRE(g.scenario.has_value());
  load.scenario->environment = g.scenario->environment;
  load.scenario->agents = g.scenario->agents;
  return *load.scenario;
}

}  // namespace

TEST_CASE(
    "the default turn limit grows with the blocks and the arena and shrinks with the "
    "constructors") {
  const auto load = loadScenario({});
  REQUIRE(load.scenario.has_value());
  CHECK(defaultMaxTurns(*load.scenario) == 20000);
  // 14 blocks, 28.3 m, 8 constructors: 20000 x 2 x 1.414 x 0.5 = 28284 -> 29000.
  CHECK(defaultMaxTurns(generated(12, 1)) == 29000);
  // 35 blocks, 44.7 m, 20 constructors: 20000 x 5 x 2.236 x 0.2 = 44721 -> 45000.
  CHECK(defaultMaxTurns(generated(30, 1)) == 45000);
  // 70 blocks, 63.2 m, 40 constructors: 20000 x 10 x 3.162 x 0.1 = 63246 -> 64000.
  CHECK(defaultMaxTurns(generated(60, 1)) == 64000);
  // Fewer blocks than the default never lower the limit below 20000.
  Scenario small = *load.scenario;
  small.environment.blocks.resize(3);
  CHECK(defaultMaxTurns(small) == 20000);
}

TEST_CASE("a run whose blocks nobody can push ends early naming the blocks and the robots") {
  // Both ACAgents keep their prod with score 0: nobody bids for A or C blocks. The B blocks go
  // to their tower, then nothing more can happen.
  auto load = loadScenario({});
  REQUIRE(load.scenario.has_value());
  for (auto& a : load.scenario->agents.agents) {
    for (auto& c : a.capabilities) {
      if (c.name == "ACProd") {
        c.score = 0.0;
      }
    }
  }
  RunOptions o;
  o.stall_turns = 1000;
  Simulation sim(*load.scenario, o);
  const RunSummary s = sim.run();
  CHECK_FALSE(s.completed);
  CHECK(s.turns < 3000);
  CHECK(s.reason.rfind("no progress for 1000 turns (", 0) == 0);
  CHECK(s.reason.find("7 of 7 blocks not in place: A block 0 at (3.0, 6.0), A block 1 at (10.0, "
                      "9.0)") != std::string::npos);
  CHECK(s.reason.find("; robots that can move them: ac1 idle, ac2 idle, b1 idle, b2 idle") !=
        std::string::npos);
}

TEST_CASE("the no-progress window can be switched off") {
  auto load = loadScenario({});
  REQUIRE(load.scenario.has_value());
  for (auto& a : load.scenario->agents.agents) {
    for (auto& c : a.capabilities) {
      if (c.name == "ACProd") {
        c.score = 0.0;
      }
    }
  }
  RunOptions o;
  o.stall_turns = 0;
  o.max_turns = 2500;
  Simulation sim(*load.scenario, o);
  const RunSummary s = sim.run();
  CHECK(s.turns == 2500);
  CHECK(s.reason ==
        "the mission did not complete within 2500 turns (7 of 7 blocks not yet in "
        "place)");
}

TEST_CASE("a run that becomes impossible names the blocks left and the failed robots") {
  const auto load = loadScenario({});
  REQUIRE(load.scenario.has_value());
  RunOptions o;
  o.failures = {{"ac1", 100, {}}, {"ac2", 100, {}}};
  Simulation sim(*load.scenario, o);
  const RunSummary s = sim.run();
  CHECK_FALSE(s.completed);
  CHECK(s.turns == 110);
  CHECK(s.reason ==
        "no living robot can push A or C blocks (none has ACProd). 7 of 7 blocks not in place: "
        "A block 0 at (3.0, 6.0), A block 1 at (10.0, 9.0) not found, A block 2 at (16.5, 13.0) "
        "not found, C block 5 at (8.5, 4.0) not found, C block 6 at (13.0, 10.5) not found; "
        "robots that can move them: ac1 failed, ac2 failed");
}
