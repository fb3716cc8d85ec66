#include "collbing/app/scenario.h"

#include <doctest/doctest.h>

#include <cstdio>
#include <fstream>

using namespace collbing::app;

namespace {
std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = "/tmp/collbing_scenario_test_" + name;
  std::ofstream(path) << text;
  return path;
}
}  // namespace

TEST_CASE("the built-in scenario loads and matches the files in configs") {
  const auto builtin = loadScenario({});
  REQUIRE_MESSAGE(builtin.scenario.has_value(), builtin.diagnostics.str());
  ScenarioFiles files{"configs/CollBingEnvironment.xml",    "configs/CollBing-Agents.xml",
                      "configs/CollBing-CostFunctions.xml", "configs/CollBingGoals.xml",
                      "configs/CollBingRoles.xml",          ""};
  const auto from_files = loadScenario(files);
  REQUIRE_MESSAGE(from_files.scenario.has_value(), from_files.diagnostics.str());
  CHECK(builtin.scenario->agents.agents.size() == 6);
  CHECK(builtin.scenario->environment.blocks.size() == 7);
  CHECK(from_files.scenario->costs.by_goal == builtin.scenario->costs.by_goal);
  CHECK(from_files.scenario->goals.size() == builtin.scenario->goals.size());
}

TEST_CASE("a cost-function file naming a goal the goal model lacks is an error") {
  const auto costs = writeTemp("costs.xml", R"(<cost-functions>
  <cost-function type="RandomCost">
    <task name="Find-object-A"/><task name="Find-object-B"/><task name="Find-object-C"/>
    <task name="Find-object-Z"/>
  </cost-function>
  <cost-function type="DistanceToObjectCost">
    <task name="Push-object-A"/><task name="Push-object-B"/><task name="Push-object-C"/>
    <task name="Add-object-B"/><task name="Add-object-C"/>
  </cost-function>
</cost-functions>)");
  const auto load = loadScenario({"", "", costs, "", "", ""});
  CHECK_FALSE(load.scenario.has_value());
  CHECK(load.diagnostics.mentions(costs + ":4: goal 'Find-object-Z' is not in the goal model"));
}

TEST_CASE("an auctioned goal without a cost function is reported at the goal's line") {
  const auto costs = writeTemp("costs2.xml", R"(<cost-functions>
  <cost-function type="RandomCost"><task name="Find-object-A"/></cost-function>
</cost-functions>)");
  const auto load = loadScenario({"", "", costs, "", "", ""});
  CHECK_FALSE(load.scenario.has_value());
  CHECK(load.diagnostics.mentions("goal 'Push-object-A' is auctioned but " + costs +
                                  " gives it no cost function"));
}

TEST_CASE("problems in several files are all reported") {
  const auto env = writeTemp("env.xml", "<environment>\n  <arena width=\"-3\"");
  const auto agents = writeTemp("agents.xml", "<agents><agent name=\"x\" type=\"Robot\"/>");
  const auto load = loadScenario({env, agents, "", "", "", ""});
  CHECK_FALSE(load.scenario.has_value());
  CHECK(load.diagnostics.mentions(env + ":"));
  CHECK(load.diagnostics.mentions(agents + ":"));
}
