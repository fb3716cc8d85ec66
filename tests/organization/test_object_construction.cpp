// The object construction application's goal model (configs/CollBingGoals.xml) driven
// through a whole mission by hand-fed events.
#include <doctest/doctest.h>

#include "collbing/organization/goal_tree.h"
#include "collbing/organization/model_io.h"
#include "conformance.h"

using namespace collbing;
using namespace collbing::org;
using namespace collbing::org::testing;

namespace {

GoalModel loadConfig() {
  core::Diagnostics diags;
  auto model = loadGoalModel("configs/CollBingGoals.xml", diags);
  INFO(diags.str());
  REQUIRE(model.has_value());
  return *model;
}

std::vector<InstanceId> ofSpec(const GoalTree& tree, const std::string& name) {
  std::vector<InstanceId> out;
  const SpecId s = *tree.model().find(name);
  for (const auto& g : tree.instances()) {
    if (g.spec == s) {
      out.push_back(g.id);
    }
  }
  return out;
}

bool allIn(const GoalTree& tree, const std::string& name, GoalState state) {
  for (InstanceId i : ofSpec(tree, name)) {
    if (tree.instance(i).state != state) {
      return false;
    }
  }
  return true;
}

bool anyIn(const GoalTree& tree, const std::string& name, GoalState state) {
  for (InstanceId i : ofSpec(tree, name)) {
    if (tree.instance(i).state == state) {
      return true;
    }
  }
  return false;
}

/// The invariants of the application, checked after every event.
void checkOrdering(const GoalTree& tree) {
  if (anyIn(tree, "Add-object-B", GoalState::kActive)) {
    CHECK(allIn(tree, "Push-object-A", GoalState::kAchieved));
    CHECK(allIn(tree, "Find-object-A", GoalState::kAchieved));
  }
  // Add-object-C waits for the A layer only (its plan waits at the gate for the B's).
  if (anyIn(tree, "Add-object-C", GoalState::kActive)) {
    CHECK(allIn(tree, "Push-object-A", GoalState::kAchieved));
    CHECK(allIn(tree, "Find-object-A", GoalState::kAchieved));
  }
  if (anyIn(tree, "Find-object-A", GoalState::kActive)) {
    CHECK(allIn(tree, "Load-scenario", GoalState::kAchieved));
  }
}

}  // namespace

TEST_CASE("the application goal model loads from configs with its goals, triggers and precedes") {
  GoalModel m = loadConfig();
  CHECK(m.goal(m.root()).name == "Construct-objects");
  CHECK(m.size() == 16);
  CHECK(m.positiveTriggerCount() == 11);
  CHECK(m.precedes().size() == 5);
  CHECK_FALSE(m.goal(*m.find("Load-scenario")).auctioned);
  CHECK(m.goal(*m.find("Push-object-A")).auctioned);
}

TEST_CASE(
    "the object construction mission reaches Construct-objects achieved and never "
    "activates an Add-object-B before every Push-object-A is achieved") {
  GoalTree tree(loadConfig());
  auto c = tree.initialize();
  CHECK(labelsOf(tree, c.added) == "Load-scenario[1]");
  check(tree, {.triggered = "Construct-A-objects[1] Construct-B-objects[1] Construct-C-objects[1]",
               .active = "Construct-objects[1] Load-scenario[1]"});

  // Load-scenario: two A objects, one B, one C.
  raise(tree, "Load-scenario[1]", "loadA", {{"n", "1"}});
  raise(tree, "Load-scenario[1]", "loadA", {{"n", "2"}});
  raise(tree, "Load-scenario[1]", "loadB", {{"n", "1"}});
  c = raise(tree, "Load-scenario[1]", "loadC", {{"n", "1"}});
  CHECK(c.added.empty());  // held back until Load-scenario is final
  c = achieve(tree, "Load-scenario[1]");
  CHECK(labelsOf(tree, c.added) ==
        "Find-object-A[1] Find-object-A[2] Find-object-B[1] Find-object-C[1]");
  checkOrdering(tree);

  // B is found and pushed next to the building first: Add-object-B must wait for the As.
  raise(tree, "Find-object-B[1]", "foundB", {{"object", "B1"}, {"x", "4"}, {"y", "1"}});
  achieve(tree, "Find-object-B[1]");
  raise(tree, "Push-object-B[1]", "adjacentB",
        {{"object", "B1"}, {"x", "4"}, {"y", "1"}, {"cell", "0"}});
  c = achieve(tree, "Push-object-B[1]");
  CHECK(c.added.empty());
  CHECK(toString(tree.instance(id(tree, "Add-object-B[1]")).state) == "Triggered");
  CHECK(tree.instance(id(tree, "Add-object-B[1]")).params.at("cell") == "0");
  checkOrdering(tree);

  raise(tree, "Find-object-A[1]", "foundA", {{"object", "A1"}, {"x", "1"}, {"y", "2"}});
  achieve(tree, "Find-object-A[1]");
  checkOrdering(tree);
  c = achieve(tree, "Push-object-A[1]");
  CHECK(c.added.empty());  // Find-object-A[2] may still find another A
  checkOrdering(tree);
  raise(tree, "Find-object-A[2]", "foundA", {{"object", "A2"}, {"x", "3.5"}, {"y", "7"}});
  c = achieve(tree, "Find-object-A[2]");
  CHECK(c.added.empty());
  checkOrdering(tree);
  c = achieve(tree, "Push-object-A[2]");
  CHECK(labelsOf(tree, c.added) == "Add-object-B[1]");
  CHECK(toString(tree.instance(id(tree, "Construct-A-objects[1]")).state) == "Achieved");
  checkOrdering(tree);

  // C is pushed next to the building before B is added: with the A layer complete,
  // Add-object-C is active at once (its plan waits at the gate for the B).
  raise(tree, "Find-object-C[1]", "foundC", {{"object", "C1"}, {"x", "9"}, {"y", "9"}});
  achieve(tree, "Find-object-C[1]");
  raise(tree, "Push-object-C[1]", "adjacentC",
        {{"object", "C1"}, {"x", "9"}, {"y", "9"}, {"cell", "1"}});
  c = achieve(tree, "Push-object-C[1]");
  CHECK(c.added.empty());  // made by the adjacentC event
  CHECK(toString(tree.instance(id(tree, "Add-object-C[1]")).state) == "Active");
  checkOrdering(tree);
  c = achieve(tree, "Add-object-B[1]");
  CHECK(c.added.empty());
  checkOrdering(tree);
  achieve(tree, "Add-object-C[1]");

  CHECK(tree.finished());
  CHECK(toString(tree.instance(0).state) == "Achieved");
  check(tree, {.achieved = "Construct-objects[1] Load-scenario[1] Construct-A-objects[1] "
                           "Construct-B-objects[1] Construct-C-objects[1] Find-object-A[1] "
                           "Find-object-A[2] Push-object-A[1] Push-object-A[2] Find-object-B[1] "
                           "Push-object-B[1] Add-object-B[1] Find-object-C[1] Push-object-C[1] "
                           "Add-object-C[1]"});
}

TEST_CASE(
    "a placed A knocked out after its layer is achieved gets an active Replace-object-A, and the "
    "mission is achieved only once it is put back") {
  GoalTree tree(loadConfig());
  tree.initialize();
  raise(tree, "Load-scenario[1]", "loadA", {{"n", "1"}});
  raise(tree, "Load-scenario[1]", "loadB", {{"n", "1"}});
  achieve(tree, "Load-scenario[1]");
  raise(tree, "Find-object-A[1]", "foundA", {{"object", "1"}, {"x", "1"}, {"y", "2"}});
  achieve(tree, "Find-object-A[1]");
  achieve(tree, "Push-object-A[1]");
  CHECK(toString(tree.instance(id(tree, "Construct-A-objects[1]")).state) == "Achieved");
  raise(tree, "Find-object-B[1]", "foundB", {{"object", "2"}, {"x", "4"}, {"y", "1"}});
  achieve(tree, "Find-object-B[1]");
  raise(tree, "Push-object-B[1]", "adjacentB",
        {{"object", "2"}, {"x", "4"}, {"y", "1"}, {"cell", "0"}});
  achieve(tree, "Push-object-B[1]");

  // The B carrier, waiting at the gate, sees the A out of its cell: the root's trigger makes the
  // re-placement, active at once although Construct-A-objects is achieved.
  auto c = raise(tree, "Add-object-B[1]", "displacedA",
                 {{"object", "1"}, {"x", "1.500"}, {"y", "9.600"}});
  CHECK(labelsOf(tree, c.added) == "Replace-object-A[1]");
  const auto& replace = tree.instance(id(tree, "Replace-object-A[1]"));
  CHECK(replace.params == Params{{"object", "1"}, {"x", "1.500"}, {"y", "9.600"}});
  CHECK(tree.instance(*replace.parent).spec == tree.model().root());

  // The B is docked before the A is back (it could not be: the plans' gate), the mission waits.
  c = achieve(tree, "Add-object-B[1]");
  CHECK(c.added.empty());
  CHECK_FALSE(tree.finished());
  CHECK(toString(tree.instance(0).state) == "Active");
  achieve(tree, "Replace-object-A[1]");
  CHECK(tree.finished());
  CHECK(toString(tree.instance(0).state) == "Achieved");
}
