// GMoDS specification model: structure queries, trigDeps and the validity checks.
#include <doctest/doctest.h>

#include "collbing/organization/goal_model.h"
#include "collbing/organization/model_io.h"
#include "conformance.h"

using namespace collbing;
using namespace collbing::org;
using namespace collbing::org::testing;

namespace {

core::Diagnostics problems(const std::string& xml) {
  core::Diagnostics diags;
  auto model = parseGoalModel(xml, "bad.xml", diags);
  CHECK_FALSE(model.has_value());
  return diags;
}

}  // namespace

TEST_CASE("a nested goal model builds a tree with the root first") {
  GoalModel m = modelFrom(R"(<goalModel name="m">
    <goal name="Root" type="or">
      <goal name="A"><parameter name="p"/></goal>
      <goal name="B" type="and"><goal name="B1"/></goal>
    </goal></goalModel>)");
  CHECK(m.name() == "m");
  CHECK(m.goal(m.root()).name == "Root");
  CHECK(m.goal(m.root()).decomposition == Decomposition::kOr);
  REQUIRE(m.find("B1").has_value());
  CHECK(m.goal(*m.goal(*m.find("B1")).parent).name == "B");
  CHECK(m.goal(*m.find("A")).params == std::vector<std::string>{"p"});
  CHECK(m.leaves().size() == 2);
  CHECK(m.commonAncestor(*m.find("A"), *m.find("B1")) == m.root());
}

TEST_CASE("trigDeps holds the direct and transitive triggerers of a goal") {
  GoalModel m = modelFrom(R"(<goalModel>
    <goal name="Root" type="and">
      <goal name="Load"><trigger event="load" target="Find"><parameter name="n"/></trigger></goal>
      <goal name="Part" type="and">
        <goal name="Find"><parameter name="n"/>
          <trigger event="found" target="Push"><parameter name="o"/></trigger></goal>
        <goal name="Push"><parameter name="o"/></goal>
      </goal>
    </goal></goalModel>)");
  const SpecId load = *m.find("Load");
  const SpecId find = *m.find("Find");
  const SpecId push = *m.find("Push");
  CHECK(m.trigDeps(find) == std::vector<SpecId>{load});
  auto deps = m.trigDeps(push);
  CHECK(deps == std::vector<SpecId>{std::min(load, find), std::max(load, find)});
  CHECK(m.trigDeps(load).empty());
  CHECK(m.isTriggered(push));
  CHECK_FALSE(m.isTriggered(*m.find("Part")));
}

TEST_CASE("a cross-tree trigger is rejected with its file and line") {
  auto diags = problems(R"(<goalModel>
  <goal name="Root" type="and">
    <goal name="Plan"><trigger event="mk" target="Area"><parameter name="k"/></trigger></goal>
    <goal name="Area" type="and"><parameter name="k"/>
      <goal name="Inner"/>
      <goal name="Item"/>
    </goal>
    <goal name="Other">
      <trigger event="e" target="Item"/>
    </goal>
  </goal></goalModel>)");
  INFO(diags.str());
  CHECK(diags.mentions("bad.xml:9: cross-tree trigger"));
  CHECK(diags.size() == 1);
}

TEST_CASE("a precedes cycle is rejected with its file and line") {
  auto diags = problems(R"(<goalModel>
  <goal name="Root" type="and">
    <goal name="A"><precedes target="B"/></goal>
    <goal name="B"><precedes target="C"/></goal>
    <goal name="C"><precedes target="A"/></goal>
  </goal></goalModel>)");
  INFO(diags.str());
  CHECK(diags.mentions("bad.xml:5: precedes cycle: A -> B -> C -> A"));
}

TEST_CASE("an unreachable goal is rejected with its file and line") {
  auto diags = problems(R"(<goalModel>
  <goal name="Root" type="and">
    <goal name="Start"/>
    <goal name="X"><trigger event="x" target="Y"/></goal>
    <goal name="Y"><trigger event="y" target="X"/></goal>
  </goal></goalModel>)");
  INFO(diags.str());
  CHECK(diags.mentions("bad.xml:4: goal 'X' is unreachable"));
  CHECK(diags.mentions("bad.xml:5: goal 'Y' is unreachable"));
}

TEST_CASE("a trigger cycle with an entry point is valid") {
  GoalModel m = modelFrom(R"(<goalModel>
  <goal name="Root" type="and">
    <goal name="Start"><trigger event="go" target="X"/></goal>
    <goal name="X"><trigger event="x" target="Y"/></goal>
    <goal name="Y"><trigger event="y" target="X"/></goal>
  </goal></goalModel>)");
  CHECK(m.positiveTriggerCount() == 3);
  const auto deps = m.trigDeps(*m.find("X"));
  CHECK(deps.size() == 3);  // Start, X and Y may all create more X
}

TEST_CASE("a triggered or preceded root is rejected") {
  auto diags = problems(R"(<goalModel>
  <goal name="Root" type="and">
    <goal name="A">
      <trigger event="again" target="Root"/>
      <precedes target="Root"/>
    </goal>
  </goal></goalModel>)");
  INFO(diags.str());
  CHECK(diags.mentions("bad.xml:4: the root goal 'Root' may not be triggered"));
  CHECK(diags.mentions("bad.xml:5: the root goal 'Root' may not be preceded"));
}

TEST_CASE("every problem of a model is reported, not just the first") {
  auto diags = problems(R"(<goalModel>
  <goal name="Root" type="maybe">
    <goal name="A" auctioned="perhaps"><precedes target="Nowhere"/></goal>
    <goal name="A"/>
    <goal name="B"><trigger event="e" target="Ghost"/><colour/></goal>
  </goal></goalModel>)");
  INFO(diags.str());
  CHECK(diags.mentions("bad.xml:2: type='maybe'"));
  CHECK(diags.mentions("bad.xml:3: auctioned='perhaps' must be true or false"));
  CHECK(diags.mentions("bad.xml:4: goal 'A' is declared twice (first at line 3)"));
  CHECK(diags.mentions("bad.xml:5: unexpected <colour>"));
  CHECK(diags.mentions("bad.xml:5: trigger 'e' refers to unknown goal 'Ghost'"));
  CHECK(diags.mentions("bad.xml:3: precedes refers to unknown goal 'Nowhere'"));
}

TEST_CASE("precedes between a goal and its own ancestor is rejected") {
  auto diags = problems(R"(<goalModel>
  <goal name="Root" type="and">
    <goal name="P" type="and"><precedes target="C"/><goal name="C"/></goal>
  </goal></goalModel>)");
  CHECK(diags.mentions("bad.xml:3: 'P' precedes 'C', but one is an ancestor of the other"));
}

TEST_CASE("a model built in code reports several top-level goals") {
  GoalModelBuilder b("two roots");
  b.addGoal("R1", "", Decomposition::kAnd, {}, {"code", 1});
  b.addGoal("R2", "", Decomposition::kAnd, {}, {"code", 2});
  core::Diagnostics diags;
  CHECK_FALSE(b.build(diags).has_value());
  CHECK(diags.mentions("code:2: goal 'R2' has no parent, but 'R1' is already the root"));
}

TEST_CASE("goal parameters keep the type and the line they are declared with") {
  GoalModel m = modelFrom(R"(<goalModel>
    <goal name="Root">
      <goal name="A">
        <parameter name="x" type="number"/>
        <parameter name="tag"/>
      </goal>
    </goal></goalModel>)");
  const GoalSpec& a = m.goal(*m.find("A"));
  REQUIRE(a.param_specs.size() == 2);
  CHECK(a.param("x")->type == "number");
  CHECK(a.param("x")->where.line == 4);
  CHECK(a.param("tag")->type.empty());
  CHECK(a.param("tag")->where.line == 5);
  CHECK(a.param("y") == nullptr);
}

TEST_CASE("a type given for a parameter the goal does not declare is reported") {
  GoalModelBuilder b("m");
  b.addGoal("Root", "", Decomposition::kAnd, {"p"}, {"m.xml", 1});
  b.setParameterType("Root", "q", "number", {"m.xml", 2});
  core::Diagnostics diags;
  CHECK_FALSE(b.build(diags).has_value());
  CHECK(diags.str() ==
        "m.xml:2: type given for parameter 'q', which goal 'Root' does not declare\n");
}
