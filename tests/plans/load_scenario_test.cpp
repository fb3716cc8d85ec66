#include <doctest/doctest.h>

#include <string>

#include "collbing/plans/registry.h"
#include "fake_world.h"

using namespace collbing;
using namespace collbing::plans;
using namespace collbing::plans::testing;

TEST_CASE("the plan registry knows every leaf goal of the object construction application") {
  for (const char* goal :
       {"Load-scenario", "Find-object-A", "Find-object-B", "Find-object-C", "Push-object-A",
        "Push-object-B", "Push-object-C", "Add-object-B", "Add-object-C", "Replace-object-A",
        "Replace-object-B", "Replace-object-C"}) {
    CAPTURE(goal);
    const PlanEntry* info = construction::planRegistry().find(goal);
    REQUIRE(info != nullptr);
    CHECK(info->name == goal);
    CHECK_FALSE(info->description.empty());
  }
  CHECK(construction::planRegistry().entries().size() == 12);
  CHECK(construction::planRegistry().find("Fly-away") == nullptr);
  Rig rig;
  CHECK(rig.make("Fly-away") == nullptr);
  CHECK(rig.make("Push-object-A") != nullptr);
}

TEST_CASE("load-scenario raises one loadX event per object, numbered 1 to total, and is achieved") {
  Rig rig;
  rig.knowledge.totals = {3, 2, 1};
  auto plan = rig.make("Load-scenario");
  REQUIRE(plan);
  plan->start(task("Load-scenario"));
  CHECK(plan->tick() == PlanStatus::kAchieved);

  REQUIRE(rig.events.events.size() == 6);
  CHECK(rig.events.count("loadA") == 3);
  CHECK(rig.events.count("loadB") == 2);
  CHECK(rig.events.count("loadC") == 1);
  for (const char* name : {"loadA", "loadB", "loadC"}) {
    int expect = 1;
    for (const auto& e : rig.events.events) {
      if (e.name != name) {
        continue;
      }
      CAPTURE(name);
      CHECK(e.params == core::TaskParams{{"n", std::to_string(expect)}});
      ++expect;
    }
  }
}

TEST_CASE("load-scenario raises its events once even when ticked again") {
  Rig rig;
  rig.knowledge.totals = {2, 1, 1};
  auto plan = rig.make("Load-scenario");
  plan->start(task("Load-scenario"));
  CHECK(plan->tick() == PlanStatus::kAchieved);
  CHECK(plan->tick() == PlanStatus::kAchieved);
  CHECK(rig.events.events.size() == 4);
  CHECK(plan->estimateRemaining() > 0);
}

TEST_CASE("load-scenario with no objects raises nothing and is achieved") {
  Rig rig;
  auto plan = rig.make("Load-scenario");
  plan->start(task("Load-scenario"));
  CHECK(plan->tick() == PlanStatus::kAchieved);
  CHECK(rig.events.events.empty());
}
