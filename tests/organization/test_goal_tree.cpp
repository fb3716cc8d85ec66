// Scripted GMoDS conformance tests: a model, a sequence of events and the expected content of
// every state set after each event.
#include <doctest/doctest.h>

#include "collbing/organization/goal_tree.h"
#include "conformance.h"

using namespace collbing::org;
using namespace collbing::org::testing;

namespace {

const char* kFetchModel = R"(<goalModel name="fetch">
  <goal name="Root" type="and">
    <goal name="Search">
      <trigger event="found" target="Fetch"><parameter name="item"/></trigger>
    </goal>
    <goal name="Fetch"><parameter name="item"/></goal>
    <goal name="Report"><precedes target="Nothing"/></goal>
    <goal name="Nothing"/>
  </goal>
</goalModel>)";

const char* kPrecedesModel = R"(<goalModel name="precedes">
  <goal name="Root" type="and">
    <goal name="Search">
      <trigger event="found" target="Fetch"><parameter name="item"/></trigger>
    </goal>
    <goal name="Fetch"><parameter name="item"/><precedes target="Report"/></goal>
    <goal name="Report"/>
  </goal>
</goalModel>)";

}  // namespace

TEST_CASE(
    "a trigger with parameters creates a parameterized instance and many instances of one "
    "goal coexist") {
  GoalTree tree(modelFrom(kPrecedesModel));
  auto c = tree.initialize();
  CHECK(labelsOf(tree, c.added) == "Search[1]");
  check(tree, {.triggered = "Report[1]", .active = "Root[1] Search[1]"});

  c = raise(tree, "Search[1]", "found", {{"item", "a"}});
  CHECK(labelsOf(tree, c.added) == "Fetch[1]");
  CHECK(tree.instance(id(tree, "Fetch[1]")).params == Params{{"item", "a"}});
  c = raise(tree, "Search[1]", "found", {{"item", "b"}});
  CHECK(labelsOf(tree, c.added) == "Fetch[2]");
  CHECK(tree.instance(id(tree, "Fetch[2]")).params == Params{{"item", "b"}});
  check(tree, {.triggered = "Report[1]", .active = "Root[1] Search[1] Fetch[1] Fetch[2]"});
}

TEST_CASE(
    "precedes releases only when every related instance, and every instance that could "
    "still be triggered, is final") {
  GoalTree tree(modelFrom(kPrecedesModel));
  tree.initialize();
  raise(tree, "Search[1]", "found", {{"item", "a"}});
  auto c = achieve(tree, "Fetch[1]");
  CHECK(labelsOf(tree, c.removed) == "Fetch[1]");
  CHECK(c.added.empty());
  // Search[1] could still trigger more Fetch goals: Report stays held back.
  check(tree, {.triggered = "Report[1]", .active = "Root[1] Search[1]", .achieved = "Fetch[1]"});

  raise(tree, "Search[1]", "found", {{"item", "b"}});
  c = achieve(tree, "Search[1]");
  CHECK(c.added.empty());
  check(tree,
        {.triggered = "Report[1]", .active = "Root[1] Fetch[2]", .achieved = "Search[1] Fetch[1]"});

  c = achieve(tree, "Fetch[2]");
  CHECK(labelsOf(tree, c.added) == "Report[1]");
  check(tree, {.active = "Root[1] Report[1]", .achieved = "Search[1] Fetch[1] Fetch[2]"});

  achieve(tree, "Report[1]");
  check(tree, {.achieved = "Root[1] Search[1] Fetch[1] Fetch[2] Report[1]"});
  CHECK(tree.finished());
}

TEST_CASE("a failed predecessor releases the goal it precedes") {
  GoalTree tree(modelFrom(R"(<goalModel>
    <goal name="Root" type="or">
      <goal name="First"><precedes target="Second"/></goal>
      <goal name="Second"/>
    </goal></goalModel>)"));
  tree.initialize();
  check(tree, {.triggered = "Second[1]", .active = "Root[1] First[1]"});
  auto c = fail(tree, "First[1]");
  CHECK(labelsOf(tree, c.added) == "Second[1]");
  check(tree, {.active = "Root[1] Second[1]", .failed = "First[1]"});
}

TEST_CASE(
    "an AND goal is achieved when all its children are and waits while its triggerers "
    "are active") {
  GoalTree tree(modelFrom(kPrecedesModel));
  tree.initialize();
  achieve(tree, "Search[1]");
  // No Fetch was ever triggered; Search is final, so Report may go and then Root completes.
  check(tree, {.active = "Root[1] Report[1]", .achieved = "Search[1]"});
  achieve(tree, "Report[1]");
  check(tree, {.achieved = "Root[1] Search[1] Report[1]"});
}

TEST_CASE("an AND goal fails when one child fails and the other children are obviated") {
  GoalTree tree(modelFrom(R"(<goalModel>
    <goal name="Root" type="and"><goal name="A"/><goal name="B"/>
      <goal name="C"><precedes target="D"/></goal><goal name="D"/></goal>
    </goalModel>)"));
  auto c = tree.initialize();
  CHECK(labelsOf(tree, c.added) == "A[1] B[1] C[1]");
  c = fail(tree, "A[1]");
  CHECK(labelsOf(tree, c.removed) == "A[1] B[1] C[1]");
  check(tree, {.failed = "Root[1] A[1]", .obviated = "B[1] C[1] D[1]"});
  CHECK(tree.finished());
}

TEST_CASE("an OR goal is achieved by one child and obviates its siblings") {
  GoalTree tree(modelFrom(R"(<goalModel>
    <goal name="Root" type="or"><goal name="A"/><goal name="B"/></goal></goalModel>)"));
  tree.initialize();
  auto c = achieve(tree, "B[1]");
  CHECK(labelsOf(tree, c.removed) == "A[1] B[1]");
  check(tree, {.achieved = "Root[1] B[1]", .obviated = "A[1]"});
}

TEST_CASE("an OR goal fails only when every child has failed") {
  GoalTree tree(modelFrom(R"(<goalModel>
    <goal name="Root" type="or"><goal name="A"/><goal name="B"/></goal></goalModel>)"));
  tree.initialize();
  fail(tree, "A[1]");
  check(tree, {.active = "Root[1] B[1]", .failed = "A[1]"});
  fail(tree, "B[1]");
  check(tree, {.failed = "Root[1] A[1] B[1]"});
}

TEST_CASE("nested AND and OR goals complete bottom-up") {
  GoalTree tree(modelFrom(R"(<goalModel>
    <goal name="Root" type="and">
      <goal name="X" type="or"><goal name="X1"/><goal name="X2"/></goal>
      <goal name="Y"/>
    </goal></goalModel>)"));
  tree.initialize();
  fail(tree, "X1[1]");
  check(tree, {.active = "Root[1] X[1] X2[1] Y[1]", .failed = "X1[1]"});
  achieve(tree, "X2[1]");
  check(tree, {.active = "Root[1] Y[1]", .achieved = "X[1] X2[1]", .failed = "X1[1]"});
  achieve(tree, "Y[1]");
  check(tree, {.achieved = "Root[1] X[1] X2[1] Y[1]", .failed = "X1[1]"});
}

TEST_CASE("an OR goal with triggered children fails once nothing can trigger more") {
  GoalTree tree(modelFrom(R"(<goalModel>
    <goal name="Root" type="or">
      <goal name="Ask" type="and">
        <goal name="Call"><trigger event="answer" target="Try"><parameter name="who"/></trigger></goal>
      </goal>
      <goal name="Try"><parameter name="who"/></goal>
    </goal></goalModel>)"));
  tree.initialize();
  raise(tree, "Call[1]", "answer", {{"who", "x"}});
  fail(tree, "Try[1]");
  // Ask[1] is still active, and Call[1] could still trigger another Try.
  check(tree, {.active = "Root[1] Ask[1] Call[1]", .failed = "Try[1]"});
  fail(tree, "Call[1]");
  check(tree, {.failed = "Root[1] Ask[1] Call[1] Try[1]"});
}

TEST_CASE(
    "a negative trigger removes the instances whose parameters match and an AND parent "
    "counts them as achieved") {
  GoalTree tree(modelFrom(R"(<goalModel>
    <goal name="Root" type="and">
      <goal name="Manage">
        <trigger event="hire" target="Work"><parameter name="who"/></trigger>
        <negativeTrigger event="fire" target="Work"><parameter name="who"/></negativeTrigger>
      </goal>
      <goal name="Work"><parameter name="who"/></goal>
    </goal></goalModel>)"));
  tree.initialize();
  raise(tree, "Manage[1]", "hire", {{"who", "ann"}});
  raise(tree, "Manage[1]", "hire", {{"who", "bob"}});
  auto c = raise(tree, "Manage[1]", "fire", {{"who", "carl"}});
  CHECK(c.removed.empty());
  c = raise(tree, "Manage[1]", "fire", {{"who", "ann"}});
  CHECK(labelsOf(tree, c.removed) == "Work[1]");
  check(tree, {.active = "Root[1] Manage[1] Work[2]", .removed = "Work[1]"});
  achieve(tree, "Manage[1]");
  achieve(tree, "Work[2]");
  check(tree, {.achieved = "Root[1] Manage[1] Work[2]", .removed = "Work[1]"});
}

TEST_CASE(
    "parameters are inherited from the parent and precedes acts only inside the same "
    "parameterized subtree") {
  GoalTree tree(modelFrom(R"(<goalModel>
    <goal name="Root" type="and">
      <goal name="Plan">
        <trigger event="area" target="Area"><parameter name="zone"/></trigger>
      </goal>
      <goal name="Area" type="and">
        <parameter name="zone"/>
        <goal name="Survey"><parameter name="zone"/><precedes target="Map"/></goal>
        <goal name="Map"><parameter name="zone"/></goal>
      </goal>
    </goal></goalModel>)"));
  tree.initialize();
  raise(tree, "Plan[1]", "area", {{"zone", "north"}});
  auto c = raise(tree, "Plan[1]", "area", {{"zone", "south"}});
  CHECK(labelsOf(tree, c.added) == "Survey[2]");
  const auto& survey = tree.instance(id(tree, "Survey[2]"));
  CHECK(survey.params == Params{{"zone", "south"}});
  CHECK(survey.inherited.count("zone") == 1);
  check(tree, {.triggered = "Map[1] Map[2]",
               .active = "Root[1] Plan[1] Area[1] Area[2] Survey[1] Survey[2]"});
  c = achieve(tree, "Survey[1]");
  CHECK(labelsOf(tree, c.added) == "Map[1]");
  CHECK(tree.instance(id(tree, "Map[1]")).params == Params{{"zone", "north"}});
  check(tree, {.triggered = "Map[2]",
               .active = "Root[1] Plan[1] Area[1] Area[2] Map[1] Survey[2]",
               .achieved = "Survey[1]"});
}

TEST_CASE("an event is refused unless the raising goal is active and declares it") {
  GoalTree tree(modelFrom(kFetchModel));
  tree.initialize();
  auto c = tree.raise(id(tree, "Search[1]"), "lost", {});
  CHECK_FALSE(c.ok());
  CHECK(c.error.find("not declared") != std::string::npos);
  achieve(tree, "Search[1]");
  c = tree.raise(id(tree, "Search[1]"), "found", {{"item", "a"}});
  CHECK_FALSE(c.ok());
  c = tree.achieve(id(tree, "Search[1]"));
  CHECK_FALSE(c.ok());
}

TEST_CASE("an event declared on an ancestor may be raised by its descendants") {
  GoalTree tree(modelFrom(R"(<goalModel>
    <goal name="Root" type="and">
      <goal name="Explore" type="and">
        <trigger event="found" target="Fetch"><parameter name="item"/></trigger>
        <goal name="Look"/>
      </goal>
      <goal name="Fetch"><parameter name="item"/></goal>
    </goal></goalModel>)"));
  tree.initialize();
  auto c = raise(tree, "Look[1]", "found", {{"item", "z"}});
  CHECK(labelsOf(tree, c.added) == "Fetch[1]");
}

TEST_CASE("merging duplicates keeps one instance per goal and parameters") {
  GoalTree tree(modelFrom(kPrecedesModel), GoalTree::Options{.merge_duplicates = true});
  tree.initialize();
  raise(tree, "Search[1]", "found", {{"item", "a"}});
  auto c = raise(tree, "Search[1]", "found", {{"item", "a"}});
  CHECK(c.created.empty());
  achieve(tree, "Fetch[1]");
  c = raise(tree, "Search[1]", "found", {{"item", "a"}});
  CHECK(c.created.empty());  // an achieved duplicate is not re-created
  check(tree, {.triggered = "Report[1]", .active = "Root[1] Search[1]", .achieved = "Fetch[1]"});
}

TEST_CASE(
    "an instance learned from outside is placed under the matching parent and can be "
    "marked achieved even while held back") {
  GoalTree tree(modelFrom(kPrecedesModel), GoalTree::Options{.merge_duplicates = true});
  tree.initialize();
  const SpecId fetch = *tree.model().find("Fetch");
  auto c = tree.create(fetch, {{"item", "q"}});
  REQUIRE(c.ok());
  CHECK(labelsOf(tree, c.added) == "Fetch[1]");
  c = tree.create(fetch, {{"item", "q"}});
  CHECK(c.created.empty());
  c = tree.markAchieved(id(tree, "Report[1]"));  // Triggered, but another robot did it
  REQUIRE(c.ok());
  c = tree.markAchieved(id(tree, "Report[1]"));  // a second copy changes nothing
  CHECK(c.added.empty());
  CHECK(c.removed.empty());
  check(tree, {.active = "Root[1] Search[1] Fetch[1]", .achieved = "Report[1]"});
}

TEST_CASE("a goal triggered under a finished parent is obviated") {
  GoalTree tree(modelFrom(R"(<goalModel>
    <goal name="Root" type="and">
      <goal name="Part" type="or">
        <goal name="Quick"/>
        <goal name="Slow"><parameter name="k"/></goal>
      </goal>
      <goal name="Watch"><trigger event="more" target="Slow"><parameter name="k"/></trigger></goal>
    </goal></goalModel>)"));
  tree.initialize();
  achieve(tree, "Quick[1]");
  auto c = raise(tree, "Watch[1]", "more", {{"k", "1"}});
  CHECK(c.added.empty());
  check(tree,
        {.active = "Root[1] Watch[1]", .achieved = "Part[1] Quick[1]", .obviated = "Slow[1]"});
}

TEST_CASE("equal parameters hash alike and a shifted split between name and value does not") {
  using collbing::org::paramsHash;
  CHECK(paramsHash({{"x", "1"}, {"y", "2"}}) == paramsHash({{"y", "2"}, {"x", "1"}}));
  CHECK(paramsHash({{"ab", "c"}}) != paramsHash({{"a", "bc"}}));
  CHECK(paramsHash({{"n", "1"}}) != paramsHash({{"n", "2"}}));
  CHECK(paramsHash({}) != paramsHash({{"", ""}}));
}

TEST_CASE("a partly refused event changes nothing: no trigger, no removal, no settling") {
  // go triggers Fetch (placeable) and Item, whose parent Box has two instances in scope once a
  // second Box is learned from outside: Item cannot be placed, so the whole event is refused.
  GoalTree tree(modelFrom(R"(<goalModel>
    <goal name="Root" type="and">
      <goal name="Watch">
        <trigger event="go" target="Fetch"/>
        <trigger event="go" target="Item"/>
        <negativeTrigger event="go" target="Keep"/>
      </goal>
      <goal name="Fetch"/>
      <goal name="Box" type="and"><goal name="Keep"/><goal name="Item"/></goal>
    </goal></goalModel>)"));
  tree.initialize();
  REQUIRE(tree.create(*tree.model().find("Box"), {}).ok());
  check(tree, {.active = "Root[1] Watch[1] Box[1] Keep[1] Box[2] Keep[2]"});
  const std::size_t before = tree.size();
  const TreeChanges c = tree.raise(id(tree, "Watch[1]"), "go", {});
  CHECK_FALSE(c.ok());
  CHECK(c.error == "cannot place a new Item: 2 instances of Box are in scope of Watch[1]");
  CHECK(c.created.empty());
  CHECK(c.added.empty());
  CHECK(c.removed.empty());
  CHECK(tree.size() == before);
  CHECK(tree.count(*tree.model().find("Fetch")) == 0);
  check(tree, {.active = "Root[1] Watch[1] Box[1] Keep[1] Box[2] Keep[2]"});
}

TEST_CASE("an event's parameters must be exactly those its trigger declares") {
  GoalTree tree(modelFrom(R"(<goalModel>
    <goal name="Root" type="and">
      <goal name="Search">
        <trigger event="found" target="Fetch"><parameter name="item"/><parameter name="x"/></trigger>
        <negativeTrigger event="lost" target="Fetch"><parameter name="item"/></negativeTrigger>
      </goal>
      <goal name="Fetch"><parameter name="item"/><parameter name="x"/></goal>
    </goal></goalModel>)"));
  tree.initialize();
  const InstanceId search = id(tree, "Search[1]");
  TreeChanges c = tree.raise(search, "found", {{"item", "a"}});
  CHECK(c.error == "event found takes the parameters (item, x) (its trigger of Fetch), not (item)");
  c = tree.raise(search, "found", {{"item", "a"}, {"x", "1"}, {"colour", "red"}});
  CHECK(c.error ==
        "event found takes the parameters (item, x) (its trigger of Fetch), not (colour, item, x)");
  c = tree.raise(search, "lost", {});
  CHECK(c.error ==
        "event lost takes the parameters (item) (its negative trigger of Fetch), not ()");
  CHECK(tree.size() == 2);
  c = tree.raise(search, "found", {{"item", "a"}, {"x", "1"}});
  REQUIRE(c.ok());
  CHECK(labelsOf(tree, c.added) == "Fetch[1]");
}
