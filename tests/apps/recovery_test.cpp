// Physical recovery: small hand-made scenarios run through the whole application (Box2D,
// DEMiR-CF, the plans) in which a block lies where the plans must work around something: a
// wall, a corner, the gap behind the building row; a dead robot in a delivery lane; four
// constructors at one structure. Each must build its tower within a stated number of turns.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "allocator.h"  // Refusals (apps/src)
#include "collbing/app/scenario.h"
#include "collbing/app/simulation.h"

using namespace collbing;
using namespace collbing::app;
using collbing::app::detail::kRefusalRetryTurns;
using collbing::app::detail::Refusals;

namespace {

/// A 10 m x 10 m arena with the rows along the north side 1.5 m from the wall (delivered to
/// from the south) and the A blocks given as XML elements; the search area is the whole arena.
std::string environment(const std::string& blocks) {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<environment name="recovery" seed="1">
  <arena width="10" height="10" wallThickness="0.5"/>
  <blocks size="0.4" groundFriction="0.6">
)" + blocks +
         R"(  </blocks>
  <building x="4.0" y="8.5" cells="4"/>
  <bTower x="7.5" y="8.5" cells="1"/>
  <cTower x="1.5" y="8.5" cells="1"/>
</environment>
)";
}

/// Agents: the default timing and sensors, and `agents` as XML elements.
std::string agentsFile(const std::string& agents) {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<agents>
  <timing auctionTimeout="25" bidTimeout="10" confirmTimeout="5" achievedTaskCycle="15"
          execMsgCycle="5" commsTimeout="10"/>
  <communication range="0" loss="0"/>
  <sensors sonarRays="16" sonarRange="3" blobFinderRange="3" prodReach="0.35"/>
)" + agents +
         "</agents>\n";
}

const std::string kTwoRobots = R"(  <agent name="searcher1" type="SearcherAgent" x="3.0" y="2.0"/>
  <agent name="ac1" type="ACAgent" x="6.0" y="2.0"/>
)";

/// Runs the scenario and returns its summary.
RunSummary runScenario(const std::string& name, const std::string& env, const std::string& agents,
                       RunOptions options) {
  const auto dir = std::filesystem::temp_directory_path() / "collbing-recovery-test";
  std::filesystem::create_directories(dir);
  const auto env_path = dir / (name + "-environment.xml");
  const auto agents_path = dir / (name + "-agents.xml");
  std::ofstream(env_path) << env;
  std::ofstream(agents_path) << agents;
  ScenarioFiles files;
  files.environment = env_path.string();
  files.agents = agents_path.string();
  const auto load = loadScenario(files);
  INFO(load.diagnostics.str());
  REQUIRE(load.scenario.has_value());
  Simulation sim(*load.scenario, options);
  return sim.run();
}

RunOptions within(core::Turn turns) {
  RunOptions o;
  o.max_turns = turns;
  return o;
}

}  // namespace

TEST_CASE("a block against the south wall is pulled out and placed") {
  const RunSummary s = runScenario("wall", environment(R"(    <block type="A" x="5.0" y="0.2"/>
)"),
                                   agentsFile(kTwoRobots), within(2500));
  INFO(s.reason);
  CHECK(s.completed);
  CHECK(s.items_done == 1);
}

TEST_CASE("a block in the south-west corner is pulled out and placed") {
  const RunSummary s = runScenario("corner", environment(R"(    <block type="A" x="0.2" y="0.2"/>
)"),
                                   agentsFile(kTwoRobots), within(2500));
  INFO(s.reason);
  CHECK(s.completed);
  CHECK(s.items_done == 1);
}

TEST_CASE("a block in the gap behind the building row is fetched and placed") {
  const RunSummary s = runScenario("behind", environment(R"(    <block type="A" x="3.0" y="4.0"/>
    <block type="A" x="4.75" y="9.4"/>
)"),
                                   agentsFile(kTwoRobots), within(4000));
  INFO(s.reason);
  CHECK(s.completed);
  CHECK(s.items_done == 2);
}

TEST_CASE("a robot dead on the staging point of cell 0 costs a lane, not the tower") {
  // searcher2 stands on cell 0's staging point (1.3 m in front of it) and fails at once.
  const RunSummary s = runScenario(
      "dead", environment(R"(    <block type="A" x="2.0" y="4.0"/>
    <block type="A" x="5.0" y="4.0"/>
    <block type="A" x="8.0" y="4.0"/>
)"),
      agentsFile(kTwoRobots + R"(  <agent name="searcher2" type="SearcherAgent" x="4.0" y="7.2"/>
)"),
      [] {
        RunOptions o = within(5000);
        o.failures = {{"searcher2", 1, {}}};
        return o;
      }());
  INFO(s.reason);
  CHECK(s.completed);
  CHECK(s.items_done == 3);
  CHECK(s.robots_failed == 1);
}

TEST_CASE("a robot dead on the only lane is pushed aside and the block placed") {
  // One A: cell 0 is the only cell of its layer, and searcher2 dies on its staging point (1.3 m
  // in front of it), so the constructor must push it out of the lane (run r06 seed 4: the push
  // gave up when the robot, having put its block down, ran into it on the way to the blocker).
  const RunSummary s = runScenario(
      "dead-only-lane", environment(R"(    <block type="A" x="5.0" y="3.0"/>
)"),
      agentsFile(kTwoRobots + R"(  <agent name="searcher2" type="SearcherAgent" x="4.0" y="7.2"/>
)"),
      [] {
        RunOptions o = within(4000);
        o.failures = {{"searcher2", 1, {}}};
        return o;
      }());
  INFO(s.reason);
  CHECK(s.completed);
  CHECK(s.items_done == 1);
  CHECK(s.robots_failed == 1);
}

TEST_CASE("a refused task may be taken again kRefusalRetryTurns after the refusal") {
  // When every capable robot has refused a task once, nobody would do it again (run r06 seed 9:
  // the one constructor left refused Push-object-C once and the run stalled).
  CHECK(kRefusalRetryTurns == 600);
  Refusals r;
  const core::TaskId t{"Push-object-C(object=6)"};
  const core::TaskId u{"Push-object-A(object=1)"};
  r.add(t, 1000);
  r.add(u, 1300);
  CHECK(r.refused(t, 1000));
  CHECK(r.refused(t, 1599));
  CHECK(r.expire(1599).empty());
  CHECK_FALSE(r.refused(t, 1600));
  CHECK(r.expire(1600) == std::vector<core::TaskId>{t});
  CHECK(r.expire(1700).empty());  // forgotten once expired
  CHECK(r.refused(u, 1700));
  CHECK(r.expire(1900) == std::vector<core::TaskId>{u});
  CHECK_FALSE(r.refused(core::TaskId{"other"}, 0));
}

TEST_CASE("four constructors at one building place four blocks") {
  const RunSummary s =
      runScenario("crowd", environment(R"(    <block type="A" x="2.0" y="5.0"/>
    <block type="A" x="4.0" y="5.5"/>
    <block type="A" x="6.0" y="5.0"/>
    <block type="A" x="8.0" y="5.5"/>
)"),
                  agentsFile(R"(  <agent name="searcher1" type="SearcherAgent" x="5.0" y="1.0"/>
  <agent name="ac1" type="ACAgent" x="2.0" y="2.5"/>
  <agent name="ac2" type="ACAgent" x="4.0" y="2.5"/>
  <agent name="ac3" type="ACAgent" x="6.0" y="2.5"/>
  <agent name="ac4" type="ACAgent" x="8.0" y="2.5"/>
)"),
                  within(3000));
  INFO(s.reason);
  CHECK(s.completed);
  CHECK(s.items_done == 4);
  CHECK(s.overlaps == 0);
}

namespace {

/// The default scenario with `allocator`, `seed`, `loss` and the failures `fails`.
RunSummary runDefault(const std::string& allocator, std::uint64_t seed, double loss,
                      std::vector<FailureSpec> fails) {
  const auto load = loadScenario({});
  REQUIRE(load.scenario.has_value());
  RunOptions o;
  o.allocator = allocator;
  o.seed = seed;
  o.loss = loss;
  o.failures = std::move(fails);
  Simulation sim(*load.scenario, o);
  return sim.run();
}

}  // namespace

TEST_CASE("runs of the seed's design that stalled near dead robots complete") {
  struct Row {
    const char* allocator;
    std::uint64_t seed;
    double loss;
    std::vector<FailureSpec> fails;
  };
  const std::vector<Row> rows{
      // A dead constructor in the building's lanes; the block put down to push it lay on the
      // point beside it the pusher had to reach.
      {"cbba", 10, 0.0, {{"ac2", 841, {}}}},
      // A robot died docking the last A block: the block 0.3-0.4 m out of its cell, the dead
      // robot right behind it (taken by its corner from a diagonal).
      {"central", 25, 0.0, {{"ac2", 1017, {}}}},
      {"cbba", 4, 0.75, {{"ac1", 1358, {}}}},
      // A B block dropped in a lane by a robot that died docking it.
      {"demircf", 14, 0.75, {{"b2", 1340, {}}}},
  };
  for (const Row& r : rows) {
    const RunSummary s = runDefault(r.allocator, r.seed, r.loss, r.fails);
    INFO(std::string(r.allocator) << " seed " << r.seed << " loss " << r.loss << ": " << s.turns
                                  << " turns; " << s.reason);
    CHECK(s.completed);
    CHECK(s.items_done == 7);
  }
}

TEST_CASE(
    "a run of the seed's design whose finder died with its report completes: the block is "
    "reported again") {
  // ac1 found B block 4 at turn 133 and died at 134, before its report reached anyone: the
  // searchers skipped the claimed block and swept to the turn limit. Reported again at 1831.
  const std::vector<FailureSpec> fails{{"ac1", 134, {}}, {"searcher2", 340, {}}};
  const RunSummary s = runDefault("demircf", 22, 0.5, fails);
  INFO(s.turns << " turns; " << s.reason);
  CHECK(s.completed);
  CHECK(s.items_done == 7);
}
