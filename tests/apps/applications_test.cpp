// The application registry and the seam Simulation runs: names, the scenario loader's check of
// the name, and the construction application's answers.
#include <doctest/doctest.h>

#include "application.h"
#include "collbing/app/applications.h"
#include "collbing/app/construction/oracle.h"
#include "collbing/app/scenario.h"
#include "collbing/app/simulation.h"

using namespace collbing;
using app::ApplicationRegistry;
using File = app::detail::Application::ConfigFile;

TEST_CASE(
    "the registry lists construction first, as the default, then foraging, each with a "
    "description") {
  const auto& reg = ApplicationRegistry::builtin();
  REQUIRE(reg.names() == std::vector<std::string>{"construction", "foraging"});
  for (const auto& e : reg.entries()) {
    CAPTURE(e.name);
    CHECK(!e.description.empty());
    CHECK(static_cast<bool>(e.make));
    CHECK(reg.find(e.name) == &e);
  }
  CHECK(reg.find("") == &reg.entries().front());
  CHECK(reg.find("swarm") == nullptr);
}

TEST_CASE("the application namesText joins the names with commas and the last separator") {
  ApplicationRegistry reg;
  CHECK(reg.find("") == nullptr);
  reg.add({"a", "first", nullptr});
  reg.add({"b", "second", nullptr});
  CHECK(reg.namesText() == "a or b");
  CHECK(reg.namesText(", ") == "a, b");
}

TEST_CASE("the scenario loader refuses an unknown application and names the known ones") {
  app::ScenarioFiles files;
  files.application = "swarm";
  const auto load = app::loadScenario(files);
  CHECK_FALSE(load.scenario.has_value());
  CHECK(load.diagnostics.str() ==
        "--app: unknown application 'swarm' (known: construction, foraging)\n");
}

TEST_CASE("a scenario loaded without an application is the construction application's") {
  const auto load = app::loadScenario(app::ScenarioFiles{});
  REQUIRE_MESSAGE(load.scenario.has_value(), load.diagnostics.str());
  CHECK(load.scenario->application == "construction");
}

TEST_CASE("a run naming the construction application is the default run") {
  app::ScenarioFiles named;
  named.application = "construction";
  const auto a = app::loadScenario(app::ScenarioFiles{});
  const auto b = app::loadScenario(named);
  REQUIRE(a.scenario);
  REQUIRE(b.scenario);
  app::RunOptions o;
  o.max_turns = 200;
  const auto sa = app::Simulation(*a.scenario, o).run();
  const auto sb = app::Simulation(*b.scenario, o).run();
  CHECK(sa.turns == 200);
  CHECK(sa.trace_hash == sb.trace_hash);
  CHECK(sa.world_hash == sb.world_hash);
}

TEST_CASE("the construction application's built-in files are the configs/ files") {
  const auto construction = app::detail::makeApplication("construction");
  CHECK(construction->builtinConfig(File::kGoals).name == "<built-in CollBingGoals.xml>");
  CHECK(construction->builtinConfig(File::kGoals).text == app::builtinConfig("CollBingGoals.xml"));
  CHECK(construction->builtinConfig(File::kEnvironment).name ==
        "<built-in CollBingEnvironment.xml>");
  CHECK(construction->builtinConfig(File::kAgents).name == "<built-in CollBing-Agents.xml>");
  CHECK(!construction->builtinConfig(File::kAgents).text.empty());
}

TEST_CASE("a construction search is a Find-object task and nothing else") {
  const auto construction = app::detail::makeApplication("");
  core::Task find;
  find.kind = "Find-object-B";
  core::Task push;
  push.kind = "Push-object-B";
  core::Task load;
  load.kind = "Load-scenario";
  CHECK(construction->isSearch(find));
  CHECK_FALSE(construction->isSearch(push));
  CHECK_FALSE(construction->isSearch(load));
}

TEST_CASE("the construction setup events are loadA, loadB and loadC once per block, in order") {
  const auto load = app::loadScenario(app::ScenarioFiles{});
  REQUIRE(load.scenario);
  const auto events = app::detail::makeApplication("")->setupEvents(*load.scenario);
  std::vector<std::string> got;
  for (const auto& [event, params] : events) {
    got.push_back(event + "(" + params.at("n") + ")");
  }
  CHECK(got == std::vector<std::string>{"loadA(1)", "loadA(2)", "loadA(3)", "loadB(1)", "loadB(2)",
                                        "loadC(1)", "loadC(2)"});
}

TEST_CASE("the construction check is the oracle's verdict") {
  const auto load = app::loadScenario(app::ScenarioFiles{});
  REQUIRE(load.scenario);
  const physics::World world(load.scenario->environment);
  const auto state = app::detail::makeApplication("")->check(world);
  const auto oracle = app::checkMission(world);
  CHECK_FALSE(state.complete);
  CHECK(state.placed == 0);
  CHECK(state.placed == oracle.placed);
  CHECK(state.missing == "7 of 7 blocks not yet in place");
}

TEST_CASE("the construction turn limit scales with blocks, arena and constructors") {
  const auto load = app::loadScenario(app::ScenarioFiles{});
  REQUIRE(load.scenario);
  CHECK(app::detail::makeApplication("")->defaultMaxTurns(*load.scenario) == 20000);
  CHECK(app::defaultMaxTurns(*load.scenario) == 20000);
}
