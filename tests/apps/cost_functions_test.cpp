#include "collbing/app/cost_functions.h"

#include <doctest/doctest.h>

#include <vector>

using namespace collbing;
using namespace collbing::app;

namespace {
core::Task pushAt(double x, double y, const std::string& id = "Push-object-A(object=1)") {
  core::Task t;
  t.id = core::TaskId{id};
  t.kind = "Push-object-A";
  t.params = {{"x", std::to_string(x)}, {"y", std::to_string(y)}, {"object", "1"}};
  return t;
}
core::CostContext at(double x, double y, const char* agent = "ac1") {
  core::CostContext c;
  c.agent = core::AgentId{agent};
  c.location = {x, y};
  return c;
}
}  // namespace

TEST_CASE("distance to object cost is the distance from the agent to the pickup") {
  DistanceToObjectCost cost({{7, 17.5}, 1, 10.0});
  CHECK(cost.getCost(pushAt(3, 4), at(0, 0)) == doctest::Approx(5.0));
}

TEST_CASE("a busy agent pays for finishing its current delivery first") {
  DistanceToObjectCost cost({{10, 0}, 1, 10.0});
  const core::Task current = pushAt(5, 0, "Push-object-A(object=2)");
  core::CostContext c = at(0, 0);
  c.current_task = &current;
  // to the current pickup (5), on to the building (5), then to the new pickup at (10, 5): 5.
  CHECK(cost.getCost(pushAt(10, 5), c) == doctest::Approx(15.0));
}

TEST_CASE("random cost is stable per task and agent and differs between agents") {
  RandomCost cost({{0, 0}, 42, 10.0});
  const auto t = pushAt(1, 1);
  const double a = cost.getCost(t, at(0, 0, "ac1"));
  CHECK(a == cost.getCost(t, at(5, 5, "ac1")));
  CHECK(a != cost.getCost(t, at(0, 0, "ac2")));
  CHECK(a >= 0.0);
  CHECK(a < 10.0);
  RandomCost other_seed({{0, 0}, 43, 10.0});
  CHECK(a != other_seed.getCost(t, at(0, 0, "ac1")));
}

TEST_CASE("the cost-function file maps goals to registered cost functions") {
  const auto load = parseCostMapping(R"(<cost-functions>
  <cost-function type="RandomCost"><task name="Find-object-A"/></cost-function>
  <cost-function type="DistanceToObjectCost"><task name="Push-object-A"/></cost-function>
</cost-functions>)",
                                     "c.xml", CostFunctionRegistry::builtin());
  REQUIRE(load.mapping.has_value());
  CHECK(load.mapping->by_goal.at("Find-object-A") == "RandomCost");
  CHECK(load.mapping->by_goal.at("Push-object-A") == "DistanceToObjectCost");
}

TEST_CASE("an unknown cost function is reported with its file and line") {
  const auto load = parseCostMapping(R"(<cost-functions>
  <cost-function type="RandomCost"><task name="Find-object-A"/></cost-function>
  <cost-function type="TeleportCost"><task name="Push-object-A"/></cost-function>
</cost-functions>)",
                                     "c.xml", CostFunctionRegistry::builtin());
  CHECK_FALSE(load.mapping.has_value());
  REQUIRE(load.diagnostics.size() == 1);
  CHECK(load.diagnostics.items()[0].str().rfind("c.xml:3: unknown cost function 'TeleportCost'",
                                                0) == 0);
}

TEST_CASE("a goal mapped twice and malformed XML are errors with lines") {
  const auto twice = parseCostMapping(R"(<cost-functions>
  <cost-function type="RandomCost"><task name="G"/></cost-function>
  <cost-function type="RandomCost"><task name="G"/></cost-function>
</cost-functions>)",
                                      "c.xml", CostFunctionRegistry::builtin());
  CHECK(twice.diagnostics.mentions("c.xml:3: goal 'G' already has a cost function (line 2)"));
  const auto bad = parseCostMapping("<cost-functions>\n<cost-function", "c.xml",
                                    CostFunctionRegistry::builtin());
  REQUIRE(bad.diagnostics.size() == 1);
  CHECK(bad.diagnostics.mentions("c.xml:2: malformed XML"));
  const auto missing = loadCostMapping("/nonexistent/costs.xml", CostFunctionRegistry::builtin());
  CHECK(missing.diagnostics.mentions("/nonexistent/costs.xml: no such file"));
}

TEST_CASE("a task moved to where its object is now keeps its id and prices the new spot") {
  DistanceToObjectCost cost({{7, 17.5}, 1, 10.0});
  const core::Task found = pushAt(30, 40);
  const core::Task now = withPickupAt(found, {3.0, 4.0});
  CHECK(now.id == found.id);
  CHECK(now.params.at("object") == "1");
  CHECK(now.params.at("x") == "3");
  CHECK(cost.getCost(now, at(0, 0)) == doctest::Approx(5.0));
  // Shortest text that reads back as the same number.
  CHECK(std::stod(withPickupAt(found, {0.1 + 0.2, -1e-9}).params.at("x")) == 0.1 + 0.2);
  core::Task no_pickup;
  no_pickup.params = {{"n", "1"}};
  CHECK(withPickupAt(no_pickup, {1, 2}).params == no_pickup.params);
}

TEST_CASE("getCosts gives every pair exactly the cost getCost gives it") {
  CostMapping mapping;
  mapping.by_goal = {{"Find-object-A", "RandomCost"}, {"Push-object-A", "DistanceToObjectCost"}};
  const TaskCostFunction costs(mapping, CostFunctionRegistry::builtin(), {{0, 0}, 42, 10.0});
  core::Task find_a = pushAt(0, 0, "Find-object-A(n=1)");
  find_a.kind = "Find-object-A";
  core::Task find_b = find_a;
  find_b.id = core::TaskId{"Find-object-A(n=2)"};
  const core::Task push = pushAt(3, 4);
  const std::vector<const core::Task*> tasks = {&find_a, &find_b, &push, &find_a};
  std::vector<core::CostContext> contexts = {at(0, 0, "ac1"), at(1, 2, "searcher2"),
                                             at(-3, 0, "b1")};
  contexts[2].current_task = &find_b;  // busy: RandomCost adds the penalty but for find_b
  std::vector<double> out(tasks.size() * contexts.size());
  costs.getCosts(tasks, contexts, out);
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    for (std::size_t j = 0; j < contexts.size(); ++j) {
      CAPTURE(i);
      CAPTURE(j);
      CHECK(out[i * contexts.size() + j] == costs.getCost(*tasks[i], contexts[j]));
    }
  }
  CHECK(out[0 * 3 + 2] == costs.getCost(find_a, at(0, 0, "b1")) + 10.0);
  CHECK(out[1 * 3 + 2] == costs.getCost(find_b, at(0, 0, "b1")));
  CHECK(out[2 * 3 + 0] == 5.0);
}
