// The foraging application: its built-in scenario loads and completes, its environment file
// speaks of food, ore and a nest, its oracle counts items in the nest, and a team without a
// HeavyGripper cannot finish.
#include <doctest/doctest.h>

#include "application.h"
#include "collbing/app/simulation.h"
#include "collbing/physics/world.h"

using namespace collbing;
using namespace collbing::app;

namespace {

Scenario foragingScenario() {
  ScenarioFiles files;
  files.application = "foraging";
  auto load = loadScenario(files);
  REQUIRE_MESSAGE(load.scenario.has_value(), load.diagnostics.str());
  return *load.scenario;
}

constexpr std::string_view kSmallNest = R"(<environment>
  <arena width="10" height="10"/>
  <blocks size="0.3">
    <block type="food" x="2" y="2"/>
    <block type="ore" x="5" y="1.5"/>
    <block type="%" x="7" y="7"/>
  </blocks>
  <nest x="5" y="1.5" cellSize="1" cells="2"/>
</environment>)";

}  // namespace

TEST_CASE(
    "the built-in foraging scenario has four food and three ore items and one nest of seven "
    "cells") {
  const Scenario s = foragingScenario();
  CHECK(s.environment.kinds == std::vector<std::string>{"food", "ore"});
  CHECK(s.environment.count(physics::ObjectKind{0}) == 4);
  CHECK(s.environment.count(physics::ObjectKind{1}) == 3);
  REQUIRE(s.environment.zones.size() == 1);
  CHECK(s.environment.zones[0].name == "nest");
  CHECK(s.environment.zones[0].def.cell_count == 7);  // one cell per item
  CHECK(s.environment.zones[0].def.cell_size == 1.2);
  CHECK(s.agents.agents.size() == 6);
}

TEST_CASE("the foraging environment file knows only food and ore, and names the line") {
  const auto app = detail::makeApplication("foraging");
  std::string xml(kSmallNest);
  xml.replace(xml.find('%'), 1, "gold");
  const auto load = physics::parseEnvironment(xml, "nest.xml", app->environmentVocabulary());
  CHECK(load.diagnostics.str() ==
        "nest.xml:6: <block>: unknown block type 'gold' (expected food or ore)\n");
}

TEST_CASE("the foraging oracle counts the items lying in the nest") {
  const auto app = detail::makeApplication("foraging");
  std::string xml(kSmallNest);
  xml.replace(xml.find('%'), 1, "food");
  const auto load = physics::parseEnvironment(xml, "nest.xml", app->environmentVocabulary());
  REQUIRE(load.environment.has_value());
  const physics::World world(*load.environment);
  const detail::MissionState m = app->check(world);
  CHECK_FALSE(m.complete);
  CHECK(m.placed == 1);  // the ore item at (5, 1.5) lies in cell 0
  CHECK(m.missing == "2 of 3 items not in the nest");
}

TEST_CASE("the default foraging run carries every item into the nest") {
  const RunSummary s = Simulation(foragingScenario(), RunOptions{}).run();
  CHECK(s.completed);
  CHECK(s.turns == 961);
  CHECK(s.items_done == 7);
}

TEST_CASE("a foraging team that loses both HeavyGrippers cannot finish, and says why") {
  RunOptions o;
  o.failures = {*parseFailure("h1@1", nullptr), *parseFailure("h2@1", nullptr)};
  const RunSummary s = Simulation(foragingScenario(), o).run();
  CHECK_FALSE(s.completed);
  CHECK(s.reason == "3 ore items left and no living robot has a HeavyGripper");
}

TEST_CASE("the foraging scenarios under configs/foraging load with the foraging application") {
  struct Case {
    const char* environment;
    const char* agents;
    int food, ore, cells, robots;
  };
  for (const Case& c : {Case{"configs/foraging/scattered-environment.xml", "", 4, 3, 7, 6},
                        Case{"configs/foraging/big-scattered-environment.xml",
                             "configs/foraging/team12-agents.xml", 8, 4, 12, 12},
                        Case{"configs/foraging/big-clusters-environment.xml",
                             "configs/foraging/team12-agents.xml", 8, 4, 12, 12}}) {
    CAPTURE(c.environment);
    ScenarioFiles files;
    files.application = "foraging";
    files.environment = c.environment;
    files.agents = c.agents;
    const auto load = loadScenario(files);
    REQUIRE_MESSAGE(load.scenario.has_value(), load.diagnostics.str());
    const Scenario& s = *load.scenario;
    CHECK(s.environment.count(physics::ObjectKind{0}) == c.food);
    CHECK(s.environment.count(physics::ObjectKind{1}) == c.ore);
    REQUIRE(s.environment.zones.size() == 1);
    CHECK(s.environment.zones[0].def.cell_count == c.cells);
    CHECK(static_cast<int>(s.agents.agents.size()) == c.robots);
  }
}
