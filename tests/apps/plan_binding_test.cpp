// Binding leaf goals to plans at load: unknown plans, parameters a plan needs that the goal
// lacks, and declared types that cannot feed the plan's are refused with file:line.
#include "collbing/app/plan_binding.h"

#include <doctest/doctest.h>

#include "collbing/app/scenario.h"
#include "collbing/organization/model_io.h"
#include "construction/plans.h"

using namespace collbing;
using namespace collbing::app;

namespace {

/// Problems of binding `xml` (a goal model of one leaf under a root) to `plans`, as text.
std::string bind(const std::string& xml, const plans::PlanRegistry& plans) {
  core::Diagnostics d;
  const auto model = org::parseGoalModel(xml, "g.xml", d);
  REQUIRE_MESSAGE(model.has_value(), d.str());
  checkPlanBindings(*model, plans, d);
  return d.str();
}

/// A registry with one plan, Carry, that reads item (integer), x (number), and note (text,
/// optional).
const plans::PlanRegistry& carryPlans() {
  static const plans::PlanRegistry r = [] {
    plans::PlanRegistry reg;
    reg.add({"Carry",
             "carries an item",
             {{"item", plans::ParamType::kInteger, true, ""},
              {"x", plans::ParamType::kNumber, true, ""},
              {"note", plans::ParamType::kText, false, ""}},
             [](const plans::PlanEnv& env) { return plans::makeIdlePlan(env); }});
    return reg;
  }();
  return r;
}

std::string carryGoal(const std::string& params) {
  return "<goalModel root=\"Root\">\n"
         "  <goal name=\"Root\">\n"
         "    <goal name=\"Carry\">\n" +
         params +
         "    </goal>\n"
         "  </goal>\n"
         "</goalModel>\n";
}

}  // namespace

TEST_CASE("the default goal model feeds every built-in plan") {
  core::Diagnostics d;
  const auto model = org::parseGoalModel(builtinConfig("CollBingGoals.xml"), "goals.xml", d);
  REQUIRE(model.has_value());
  checkPlanBindings(*model, construction::planRegistry(), d);
  CHECK(d.str().empty());
}

TEST_CASE(
    "a goal declaring every parameter its plan requires, untyped or of fitting types, binds") {
  CHECK(
      bind(carryGoal("<parameter name=\"item\"/><parameter name=\"x\"/>\n"), carryPlans()).empty());
  CHECK(bind(carryGoal("<parameter name=\"item\" type=\"integer\"/>"
                       "<parameter name=\"x\" type=\"integer\"/>"
                       "<parameter name=\"note\" type=\"number\"/><parameter name=\"extra\"/>\n"),
             carryPlans())
            .empty());
}

TEST_CASE("a leaf goal no plan achieves is refused at the goal's line, naming the plans") {
  CHECK(bind(carryGoal(""), plans::PlanRegistry()) ==
        "g.xml:3: no plan achieves leaf goal 'Carry' (plans: none)\n");
  plans::PlanRegistry two;
  two.add(
      {"Fetch", "fetches", {}, [](const plans::PlanEnv& env) { return plans::makeIdlePlan(env); }});
  two.add(
      {"Drop", "drops", {}, [](const plans::PlanEnv& env) { return plans::makeIdlePlan(env); }});
  CHECK(bind(carryGoal(""), two) ==
        "g.xml:3: no plan achieves leaf goal 'Carry' (plans: Fetch, Drop)\n");
}

TEST_CASE("a goal lacking a parameter its plan requires is refused at the goal's line") {
  CHECK(bind(carryGoal("<parameter name=\"item\"/>\n"), carryPlans()) ==
        "g.xml:3: goal 'Carry' has no parameter 'x', which its plan reads (a number)\n");
}

TEST_CASE("a goal parameter of a type that cannot feed its plan is refused at its own line") {
  CHECK(bind(carryGoal("<parameter name=\"item\" type=\"number\"/>\n"
                       "<parameter name=\"x\" type=\"text\"/>\n"),
             carryPlans()) ==
        "g.xml:4: parameter 'item' of goal 'Carry' has type 'number', but its plan reads an "
        "integer\n"
        "g.xml:5: parameter 'x' of goal 'Carry' has type 'text', but its plan reads a number\n");
}

TEST_CASE("a goal parameter of a type plans do not know is refused, naming the known types") {
  CHECK(bind(carryGoal("<parameter name=\"item\"/><parameter name=\"x\" type=\"Leg\"/>\n"),
             carryPlans()) ==
        "g.xml:4: parameter 'x' of goal 'Carry' has type 'Leg', but its plan reads a number "
        "(types: number, integer, text)\n");
}

TEST_CASE("the scenario loader refuses a goal model that cannot feed the built-in plans") {
  const auto load = loadScenario({"", "", "", "tests/apps/data/goals-push-without-y.xml", "", ""});
  CHECK_FALSE(load.scenario.has_value());
  CHECK(load.diagnostics.str() ==
        "tests/apps/data/goals-push-without-y.xml:23: goal 'Push-object-A' has no parameter 'y', "
        "which its plan reads (a number)\n");
}
