#include <doctest/doctest.h>

#include "../physics/construction_env.h"
#include "collbing/app/construction/generator.h"
#include "collbing/app/scenario.h"
#include "collbing/app/simulation.h"
#include "collbing/physics/environment.h"
#include "run_limits.h"

using namespace collbing;
using namespace collbing::app;

namespace {

/// The default scenario with both ACAgents' prods at score 0: nobody bids for A or C blocks.
Scenario withoutACPushers() {
  auto load = loadScenario({});
  REQUIRE(load.scenario.has_value());
  for (auto& a : load.scenario->agents.agents) {
    for (auto& c : a.capabilities) {
      if (c.name == "ACProd") {
        c.score = 0.0;
      }
    }
  }
  return *load.scenario;
}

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
  const Scenario scenario = withoutACPushers();
  RunOptions o;
  o.stall_turns = 1000;
  Simulation sim(scenario, o);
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
  const Scenario scenario = withoutACPushers();
  RunOptions o;
  o.stall_turns = 0;
  o.max_turns = 2500;
  Simulation sim(scenario, o);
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

namespace {
/// A 10 x 10 arena, search area (0, 0)..(10, 10), one A block far from the building.
physics::World quietWorld() {
  physics::EnvironmentDef env = physics::withConstructionZones({});
  env.arena_width = 10;
  env.arena_height = 10;
  env.search_area = {{0, 0}, {10, 10}};
  env.zone(construction::kBuilding).origin = {3, 8};
  env.zone(construction::kBuilding).cell_count = 3;
  env.zone(construction::kBTower).origin = {8, 8};
  env.zone(construction::kCTower).origin = {1, 8};
  env.blocks = {{construction::BlockType::A, {5, 2}, 0.0}};
  return physics::World(env);
}
/// Steps `world` `turns` times, reporting robot 0 searching at the point `at(turn)` each turn;
/// returns the first turn at which the watch says stalled, or 0.
template <class At>
core::Turn firstStall(physics::World& world, app::detail::ProgressWatch& watch, int turns, At at) {
  for (int i = 0; i < turns; ++i) {
    world.step();
    watch.searching(0, at(world.turn()), world.turn());
    if (watch.stalled(world, 0, 0)) {
      return world.turn();
    }
  }
  return 0;
}
}  // namespace

TEST_CASE("a search that still sweeps new squares is progress, going over its own ground is not") {
  physics::World world = quietWorld();
  app::detail::ProgressWatch watch(world, 100);
  watch.searchStarted(0);
  // A new 2 m square every 30 turns, 25 squares in all (turns 1..750): never stalled.
  const auto sweep = [](core::Turn t) {
    const int square = std::min<int>(24, static_cast<int>((t - 1) / 30));
    return physics::Vec2{1.0 + 2.0 * (square % 5), 1.0 + 2.0 * (square / 5)};
  };
  CHECK(firstStall(world, watch, 750, sweep) == 0);
  // The sweep is over: the last square was entered at turn 721, stalled 100 turns later.
  CHECK(firstStall(world, watch, 200, sweep) == 821);
  CHECK_FALSE(watch.onlySearching());
}

TEST_CASE(
    "a run in which nothing but searching progresses ends after three passes of one searcher "
    "over the search area, or two windows if longer") {
  // The 10 m x 10 m search area: a pass 4 m wide at 0.8 m/s, 0.1 s turns is 312.5 turns.
  physics::World world = quietWorld();
  app::detail::ProgressWatch watch(world, 100);
  CHECK(watch.searchWindow() == 938);
  CHECK(app::detail::ProgressWatch(world, 1000).searchWindow() == 2000);
  CHECK(app::detail::ProgressWatch(world, 0).searchWindow() == 0);
  // A search that starts over after every 25 squares (30 turns each): always new ground.
  const auto resweep = [&](core::Turn t) {
    const int square = static_cast<int>(((t - 1) / 30) % 25);
    if ((t - 1) % 750 == 0) {
      watch.searchStarted(0);
    }
    return physics::Vec2{1.0 + 2.0 * (square % 5), 1.0 + 2.0 * (square / 5)};
  };
  // Its Find task's states are no work either.
  watch.taskState(core::TaskId{"Find-object-A(n=1)"}, core::TaskState::kSelfInexec, 0, true);
  CHECK(firstStall(world, watch, 400, resweep) == 0);
  watch.taskState(core::TaskId{"Find-object-A(n=1)"}, core::TaskState::kSelfAuctioned, 400, true);
  CHECK(firstStall(world, watch, 2000, resweep) == 938);
  CHECK(watch.onlySearching());
}

TEST_CASE("a task other than a search reaching a new state restarts the search-only bound") {
  physics::World world = quietWorld();
  app::detail::ProgressWatch watch(world, 100);
  const auto resweep = [&](core::Turn t) {
    const int square = static_cast<int>(((t - 1) / 30) % 25);
    if ((t - 1) % 750 == 0) {
      watch.searchStarted(0);
    }
    return physics::Vec2{1.0 + 2.0 * (square % 5), 1.0 + 2.0 * (square / 5)};
  };
  CHECK(firstStall(world, watch, 500, resweep) == 0);
  watch.taskState(core::TaskId{"Push-object-A(object=0,x=5,y=2)"}, core::TaskState::kSelfAuctioned,
                  500);
  CHECK(firstStall(world, watch, 2000, resweep) == 1438);
  CHECK(watch.onlySearching());
}

TEST_CASE("a search that starts over counts its squares again") {
  physics::World world = quietWorld();
  app::detail::ProgressWatch watch(world, 100);
  const auto corner = [](core::Turn) { return physics::Vec2{1.0, 1.0}; };
  CHECK(firstStall(world, watch, 150, corner) == 101);
  watch.searchStarted(0);
  // The first square of the new search is new (turn 102), then nothing more.
  CHECK(firstStall(world, watch, 150, corner) == 202);
}
