// The allocator registry: names, descriptions, the baseline, and runs by name.
#include <doctest/doctest.h>

#include "collbing/app/allocators.h"
#include "collbing/app/scenario.h"
#include "collbing/app/simulation.h"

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
