// The allocator registry: names, descriptions, the baseline, and runs by name.
#include <doctest/doctest.h>

#include "application.h"
#include "collbing/app/allocators.h"
#include "collbing/app/scenario.h"
#include "collbing/app/simulation.h"
#include "collbing/capabilities/agents_config.h"

using namespace collbing;
using app::AllocatorRegistry;

TEST_CASE("the registry lists every built-in allocator once, with a description") {
  const auto& reg = AllocatorRegistry::builtin();
  const auto names = reg.names();
  REQUIRE(!names.empty());
  CHECK(names.front() == "demircf");  // the default of RunOptions and of sweeps
  for (const auto& e : reg.entries()) {
    CAPTURE(e.name);
    CHECK(!e.description.empty());
    CHECK(static_cast<bool>(e.make));
    CHECK(reg.find(e.name) == &e);
  }
  CHECK(reg.find("greedy") == nullptr);
  CHECK(reg.baseline() == "central");
}

TEST_CASE("namesText joins the names with commas and the last separator") {
  AllocatorRegistry reg;
  reg.add({"a", "first", nullptr, {}});
  reg.add({"b", "second", nullptr, {}});
  reg.add({"c", "third", nullptr, {}});
  CHECK(reg.namesText() == "a, b or c");
  CHECK(reg.namesText(", ") == "a, b, c");
  CHECK(reg.baseline().empty());
}

TEST_CASE("every registered allocator runs the default scenario for 200 turns") {
  auto load = app::loadScenario(app::ScenarioFiles{});
  REQUIRE(load.scenario);
  for (const auto& name : AllocatorRegistry::builtin().names()) {
    CAPTURE(name);
    app::RunOptions o;
    o.allocator = name;
    o.max_turns = 200;
    app::Simulation sim(*load.scenario, o);
    const auto s = sim.run();
    CHECK(s.turns == 200);
    CHECK(s.allocator == name);
    CHECK(!s.completed);
  }
}

TEST_CASE("the agents file's allocator settings are checked against the registry") {
  caps::AgentsConfig agents;
  agents.allocators = {{"cbba", {{"bundleSize", "3"}, {"discount", "0.9"}}, 4}, {"cbba2", {}, 5}};
  auto d = AllocatorRegistry::builtin().check(agents, "a.xml");
  CHECK(d.str() ==
        "a.xml:5: <allocator>: unknown allocator 'cbba2' (expected demircf, central or cbba)\n");
  agents.allocators = {
      {"cbba",
       {{"bundleSize", "2.5"}, {"discount", "1.5"}, {"heartbeat", "ten"}, {"rounds", "1"}},
       7},
      {"central", {{"x", "1"}}, 8}};
  d = AllocatorRegistry::builtin().check(agents, "a.xml");
  CHECK(d.str() ==
        "a.xml:7: <allocator name=\"cbba\">: bundleSize=\"2.5\" must be a whole number\n"
        "a.xml:7: <allocator name=\"cbba\">: discount=\"1.5\" is outside [1e-06, 1]\n"
        "a.xml:7: <allocator name=\"cbba\">: heartbeat=\"ten\" is not a number\n"
        "a.xml:7: <allocator name=\"cbba\">: unknown setting 'rounds' (expected bundleSize, "
        "reward, discount, heartbeat, silence, hold)\n"
        "a.xml:8: <allocator name=\"central\">: unknown setting 'x' (expected none)\n");
}

TEST_CASE(
    "DEMiR-CF's rough-schedule bounds are read from the agents file and checked at their line") {
  const std::string xml =
      "<agents>\n"
      "  <allocator name=\"demircf\" scheduleTasks=\"8\" scheduleAgents=\"4\"/>\n"
      "  <agent name=\"s1\" type=\"SearcherAgent\" x=\"1\" y=\"1\"/>\n"
      "</agents>\n";
  const auto good =
      app::detail::parseAgentsOf(*app::detail::makeApplication("construction"), xml, "a.xml");
  REQUIRE(good.agents.has_value());
  CHECK(AllocatorRegistry::builtin().check(*good.agents, "a.xml").str().empty());
  const auto& entry = *AllocatorRegistry::builtin().find("demircf");
  CHECK(AllocatorRegistry::value(entry, *good.agents, "scheduleTasks") == 8.0);
  CHECK(AllocatorRegistry::value(entry, *good.agents, "scheduleAgents") == 4.0);
  CHECK(AllocatorRegistry::value(entry, caps::AgentsConfig{}, "scheduleTasks") == 0.0);
  CHECK(AllocatorRegistry::value(entry, caps::AgentsConfig{}, "scheduleAgents") == 0.0);
  const std::string bad_xml =
      "<agents>\n"
      "  <agent name=\"s1\" type=\"SearcherAgent\" x=\"1\" y=\"1\"/>\n"
      "  <allocator name=\"demircf\" scheduleTasks=\"-1\" scheduleAgents=\"2.5\"/>\n"
      "</agents>\n";
  const auto bad =
      app::detail::parseAgentsOf(*app::detail::makeApplication("construction"), bad_xml, "b.xml");
  REQUIRE(bad.agents.has_value());
  CHECK(AllocatorRegistry::builtin().check(*bad.agents, "b.xml").str() ==
        "b.xml:3: <allocator name=\"demircf\">: scheduleAgents=\"2.5\" must be a whole number\n"
        "b.xml:3: <allocator name=\"demircf\">: scheduleTasks=\"-1\" is outside [0, 1e+06]\n");
}

TEST_CASE("an allocator setting takes the agents file's value, else its default") {
  const auto& entry = *AllocatorRegistry::builtin().find("cbba");
  caps::AgentsConfig agents;
  CHECK(AllocatorRegistry::value(entry, agents, "bundleSize") == 2.0);
  agents.allocators = {{"cbba", {{"bundleSize", "4"}}, 3}};
  CHECK(AllocatorRegistry::value(entry, agents, "bundleSize") == 4.0);
  CHECK(AllocatorRegistry::value(entry, agents, "discount") == 0.95);
}

TEST_CASE("CBBA completes the default scenario with and without loss, and a failure") {
  auto load = app::loadScenario(app::ScenarioFiles{});
  REQUIRE(load.scenario);
  app::RunOptions o;
  o.allocator = "cbba";
  const auto plain = app::Simulation(*load.scenario, o).run();
  CHECK(plain.completed);
  CHECK(plain.overlaps == 0);
  CHECK(plain.messages_lost == 0);
  o.loss = 0.3;
  o.failures = {{"ac1", 400, 900}};
  const auto hard = app::Simulation(*load.scenario, o).run();
  CHECK(hard.completed);
  CHECK(hard.robots_failed == 1);
  // Same inputs, same run.
  CHECK(app::Simulation(*load.scenario, o).run().trace_hash == hard.trace_hash);
}

TEST_CASE("a bundle of one changes how CBBA runs the mission") {
  auto load = app::loadScenario(app::ScenarioFiles{});
  REQUIRE(load.scenario);
  app::RunOptions o;
  o.allocator = "cbba";
  o.max_turns = 600;
  const auto two = app::Simulation(*load.scenario, o).run();
  load.scenario->agents.allocators = {{"cbba", {{"bundleSize", "1"}}, 1}};
  const auto one = app::Simulation(*load.scenario, o).run();
  CHECK(one.trace_hash != two.trace_hash);
}
