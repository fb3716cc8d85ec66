// The shared initial snapshot (docs/performance.md, "Loading and memory per robot"): replicas
// that load the same scenario read one immutable tree and task list, copy an instance or a task
// when they first change it, and end in the same state as replicas that load eagerly.
#include <memory>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "collbing/core/demircf.h"
#include "collbing/organization/control_component.h"
#include "collbing/organization/goal_tree.h"
#include "collbing/organization/model_io.h"

using namespace collbing;
using namespace collbing::org;

namespace {

GoalModel goals() {
  core::Diagnostics diags;
  auto model = loadGoalModel("configs/CollBingGoals.xml", diags);
  INFO(diags.str());
  REQUIRE(model.has_value());
  return *model;
}

RoleModel roles() {
  core::Diagnostics diags;
  auto model = loadRoleModel("configs/CollBingRoles.xml", diags);
  INFO(diags.str());
  REQUIRE(model.has_value());
  return *model;
}

const GoalTree::Options kMerge{.merge_duplicates = true};

/// loadA(1..3), loadB(1), loadC(1).
EventList loadEvents() {
  EventList out;
  for (const char* n : {"1", "2", "3"}) {
    out.push_back({"loadA", {{"n", n}}});
  }
  out.push_back({"loadB", {{"n", "1"}}});
  out.push_back({"loadC", {{"n", "1"}}});
  return out;
}

/// A tree after initialize(), the load events and Load-scenario's achievement, built eagerly.
GoalTree loadedEagerly(const GoalModel& model) {
  GoalTree t(model, kMerge);
  t.initialize();
  const InstanceId load = *t.findLabel("Load-scenario[1]");
  for (const auto& [event, params] : loadEvents()) {
    REQUIRE(t.raise(load, event, params).ok());
  }
  REQUIRE(t.achieve(load).ok());
  return t;
}

/// loadEvents() as runs.
EventRuns loadRuns() {
  return {{"loadA", "n", 1, 3}, {"loadB", "n", 1, 1}, {"loadC", "n", 1, 1}};
}

bool sameChanges(const TreeChanges& a, const TreeChanges& b) {
  return a.added == b.added && a.removed == b.removed && a.created == b.created &&
         a.error == b.error;
}

}  // namespace

TEST_CASE("a tree that adopts a snapshot reads every untouched goal from it") {
  const GoalModel model = goals();
  const GoalTree eager = loadedEagerly(model);
  const GoalTree::Snapshot snapshot = eager.freeze();
  GoalTree one(model, kMerge);
  GoalTree two(model, kMerge);
  one.adopt(snapshot);
  two.adopt(snapshot);
  CHECK(GoalTree::sameState(one, eager));
  CHECK(one.size() == eager.size());
  CHECK(one.changes() == eager.changes());
  CHECK(one.ownInstances() == 0);
  CHECK(one.holds(snapshot));
  const InstanceId find_a2 = *one.findLabel("Find-object-A[2]");
  CHECK(toString(one.instance(find_a2).state) == toString(GoalState::kActive));
  CHECK(&one.instance(find_a2) == &two.instance(find_a2));  // the snapshot's, not a copy
  CHECK(one.count(*model.find("Find-object-A")) == 3);
  std::vector<int> numbers;
  one.forEachOfSpec(*model.find("Find-object-A"), [&](const InstanceGoal& g) {
    numbers.push_back(g.number);
    return true;
  });
  CHECK(numbers == std::vector<int>{1, 2, 3});
  CHECK(one.activeLeaves() == eager.activeLeaves());
}

TEST_CASE("a replica's change to a shared goal is not seen by another replica") {
  const GoalModel model = goals();
  GoalTree eager = loadedEagerly(model);
  const GoalTree::Snapshot snapshot = eager.freeze();
  GoalTree one(model, kMerge);
  GoalTree two(model, kMerge);
  one.adopt(snapshot);
  two.adopt(snapshot);
  const InstanceId find_a1 = *one.findLabel("Find-object-A[1]");
  // The searcher found A1: Push-object-A is created under Construct-A-objects (copied out of
  // the snapshot with it), and Find-object-A[1] is achieved, in one replica only.
  const Params found{{"object", "7"}, {"x", "1.5"}, {"y", "2"}};
  CHECK(sameChanges(one.raise(find_a1, "foundA", found), eager.raise(find_a1, "foundA", found)));
  CHECK(sameChanges(one.achieve(find_a1), eager.achieve(find_a1)));
  CHECK(GoalTree::sameState(one, eager));
  CHECK(one.changes() == eager.changes());
  CHECK(one.ownInstances() == 3);  // Find-object-A[1], its parent and the new Push-object-A
  CHECK(toString(one.instance(find_a1).state) == toString(GoalState::kAchieved));
  CHECK(toString(two.instance(find_a1).state) == toString(GoalState::kActive));
  CHECK(toString(snapshot->instances[find_a1].state) == toString(GoalState::kActive));
  CHECK(two.ownInstances() == 0);
  CHECK(two.size() + 1 == one.size());
  CHECK(two.count(*model.find("Push-object-A")) == 0);
  CHECK(one.count(*model.find("Push-object-A")) == 1);
  CHECK(GoalTree::sameState(two, loadedEagerly(model)));
}

TEST_CASE("materialising goals on first touch gives the state eager loading gives") {
  const GoalModel model = goals();
  GoalTree eager = loadedEagerly(model);
  GoalTree lazy(model, kMerge);
  lazy.adopt(eager.freeze());
  const auto both = [&](auto&& op) {
    const TreeChanges a = op(eager);
    const TreeChanges b = op(lazy);
    CHECK(sameChanges(a, b));
    CHECK(GoalTree::sameState(eager, lazy));
    CHECK(eager.changes() == lazy.changes());
  };
  const SpecId push_b = *model.find("Push-object-B");
  const Params b1{{"object", "3"}, {"x", "4"}, {"y", "5"}};
  both([&](GoalTree& t) { return t.create(push_b, b1); });  // learned from another robot
  both([&](GoalTree& t) { return t.create(push_b, b1); });  // a duplicate: merged
  both([&](GoalTree& t) { return t.markAchieved(*t.findLabel("Find-object-B[1]")); });
  both([&](GoalTree& t) { return t.fail(*t.findLabel("Find-object-C[1]")); });
  both([&](GoalTree& t) {
    return t.raise(*t.findLabel("Push-object-B[1]"), "adjacentB",
                   {{"object", "3"}, {"x", "4"}, {"y", "5"}, {"cell", "1"}});
  });
  CHECK(lazy.find(push_b, b1) == eager.find(push_b, b1));
  CHECK(lazy.inState(GoalState::kAchieved) == eager.inState(GoalState::kAchieved));
  CHECK(lazy.labels(GoalState::kActive) == eager.labels(GoalState::kActive));
  GoalTree copied = lazy;
  copied.materialize();
  CHECK(copied.ownInstances() == copied.size());
  CHECK(GoalTree::sameState(copied, eager));
}

namespace {

struct Clock : core::Clock {
  core::Turn turn = 0;
  core::Turn now() const override { return turn; }
};
struct Silent : core::MessageOutput {
  int sent = 0;
  void broadcast(core::Message) override { ++sent; }
};
struct UnitCost : core::CostFunction {
  double getCost(const core::Task&, const core::CostContext&) const override { return 1.0; }
};
struct Runner : ExecutionComponent {
  std::vector<core::Task> started;
  void start(const core::Task& task, const Params&) override { started.push_back(task); }
  void stop(const core::Task&) override {}
  core::Turn estimate(const core::Task&) override { return 100; }
};

/// One robot's replica and DEMiR-CF instance; `loads` null: it loads eagerly.
struct Replica {
  Clock clock;
  Silent radio;
  UnitCost cost;
  Runner runner;
  ControlComponent control;
  core::DEMiRCF demircf;
  Replica(const std::string& name, const GoalModel& g, const RoleModel& r,
          std::shared_ptr<SharedLoads> loads)
      : control(core::AgentId{name}, g, r, r.possesses("SearcherAgent"), runner,
                ControlConfig{.loads = std::move(loads)}),
        demircf(core::AgentId{name}, control.capabilities(), core::TimingConfig{},
                core::DEMiRCF::Dependencies{control, radio, clock, cost}) {
    control.attach(demircf);
    control.initialize();  // Load-scenario goes straight to the runner (every robot runs it)
  }
  /// What the Load-scenario plan does: its events in one go, then achieved.
  void load() {
    REQUIRE(runner.started.size() == 1);
    const core::TaskId id = runner.started.front().id;
    CHECK(control.raiseEvents(id, loadEvents()));
    CHECK(control.achieved(id));
  }
  /// The same by runs; returns the run indexes `before` was called with, in order.
  std::vector<std::size_t> loadByRuns(const EventRuns& runs) {
    REQUIRE(runner.started.size() == 1);
    const core::TaskId id = runner.started.front().id;
    std::vector<std::size_t> before;
    CHECK(control.raiseEvents(id, runs, [&](std::size_t k) { before.push_back(k); }));
    CHECK(control.achieved(id));
    return before;
  }
  std::vector<std::string> tasks() const {
    std::vector<std::string> out;
    for (const auto& v : demircf.tasks()) {
      out.push_back(v.task.id.value + " " + std::string(core::nameOf(v.state)) +
                    (v.local ? " local" : ""));
    }
    return out;
  }
};

}  // namespace

TEST_CASE("replicas that load alike share one snapshot and end where eager loading ends") {
  const GoalModel g = goals();
  const RoleModel r = roles();
  auto loads = std::make_shared<SharedLoads>();
  Replica eager("eager", g, r, nullptr);
  Replica one("one", g, r, loads);
  Replica two("two", g, r, loads);
  eager.load();
  one.load();
  two.load();
  CHECK(loads->built() == 1);
  CHECK(GoalTree::sameState(one.control.goalTree(), eager.control.goalTree()));
  CHECK(one.control.goalTree().ownInstances() == 0);
  CHECK(one.tasks() == eager.tasks());
  CHECK(one.tasks().size() == 6);  // Load-scenario and the five Find goals
  CHECK(one.control.problems().empty());
  const core::TaskId find_a1{"Find-object-A(n=1)"};
  CHECK(one.control.instanceOf(find_a1) == eager.control.instanceOf(find_a1));

  // Another robot reports Find-object-A(n=1) achieved; only "one" hears it.
  const core::Task a1 = one.control.taskOf(*one.control.instanceOf(find_a1));
  one.control.taskAchievedByOther(a1);
  eager.control.taskAchievedByOther(a1);
  one.control.flush();
  eager.control.flush();
  CHECK(GoalTree::sameState(one.control.goalTree(), eager.control.goalTree()));
  const InstanceId i = *one.control.instanceOf(find_a1);
  CHECK(toString(one.control.goalTree().instance(i).state) == toString(GoalState::kAchieved));
  CHECK(toString(two.control.goalTree().instance(i).state) == toString(GoalState::kActive));
  CHECK(two.demircf.taskState(find_a1) == core::TaskState::kAvailable);
  CHECK(two.control.goalTree().ownInstances() == 0);
}

TEST_CASE("a replica whose tree is not the fresh one loads eagerly, not from the snapshot") {
  const GoalModel g = goals();
  const RoleModel r = roles();
  auto loads = std::make_shared<SharedLoads>();
  Replica one("one", g, r, loads);
  Replica other("other", g, r, loads);
  Replica eager("eager", g, r, nullptr);
  // "other" learned a Push-object-A from a message before loading: its tree differs.
  core::Task push;
  push.id = core::TaskId{"Push-object-A(object=1,x=0,y=0)"};
  push.kind = "Push-object-A";
  push.params = {{"object", "1"}, {"x", "0"}, {"y", "0"}};
  other.control.taskDiscovered(push);
  eager.control.taskDiscovered(push);
  one.load();
  other.load();
  eager.load();
  CHECK(loads->built() == 2);  // the second origin gets its own entry
  CHECK(GoalTree::sameState(other.control.goalTree(), eager.control.goalTree()));
  CHECK(other.tasks() == eager.tasks());
}

TEST_CASE("event runs expand to their events in order, an empty run to none") {
  CHECK(expand(loadRuns()) == loadEvents());
  CHECK(expand({{"loadA", "n", 1, 0}}).empty());
  CHECK(expand({{"loadB", "n", 4, 5}}) ==
        EventList{{"loadB", {{"n", "4"}}}, {"loadB", {{"n", "5"}}}});
}

TEST_CASE("replicas that load by runs share one snapshot and end where eager loading ends") {
  const GoalModel g = goals();
  const RoleModel r = roles();
  auto loads = std::make_shared<SharedLoads>();
  Replica eager("eager", g, r, nullptr);
  Replica one("one", g, r, loads);
  Replica two("two", g, r, loads);
  eager.load();
  CHECK(one.loadByRuns(loadRuns()) == std::vector<std::size_t>{0, 1, 2});
  CHECK(two.loadByRuns(loadRuns()) == std::vector<std::size_t>{0, 1, 2});
  CHECK(loads->built() == 1);
  CHECK(GoalTree::sameState(one.control.goalTree(), eager.control.goalTree()));
  CHECK(GoalTree::sameState(two.control.goalTree(), eager.control.goalTree()));
  CHECK(one.control.goalTree().ownInstances() == 0);
  CHECK(one.tasks() == eager.tasks());
  CHECK(two.tasks() == eager.tasks());
  CHECK(one.control.problems().empty());
}

TEST_CASE("a replica without shared loads raises the events of runs one by one, as a list") {
  const GoalModel g = goals();
  const RoleModel r = roles();
  Replica by_list("list", g, r, nullptr);
  Replica by_runs("runs", g, r, nullptr);
  by_list.load();
  CHECK(by_runs.loadByRuns(loadRuns()) == std::vector<std::size_t>{0, 1, 2});
  CHECK(GoalTree::sameState(by_runs.control.goalTree(), by_list.control.goalTree()));
  CHECK(by_runs.control.goalTree().ownInstances() == by_list.control.goalTree().ownInstances());
  CHECK(by_runs.tasks() == by_list.tasks());
}

TEST_CASE("a load asked for by runs is not taken for other runs") {
  const GoalModel g = goals();
  const RoleModel r = roles();
  auto loads = std::make_shared<SharedLoads>();
  Replica one("one", g, r, loads);
  Replica fewer("fewer", g, r, loads);
  Replica eager("eager", g, r, nullptr);
  one.loadByRuns(loadRuns());
  const EventRuns two_a{{"loadA", "n", 1, 2}, {"loadB", "n", 1, 1}, {"loadC", "n", 1, 1}};
  fewer.loadByRuns(two_a);
  eager.loadByRuns(two_a);
  CHECK(loads->built() == 2);
  CHECK(GoalTree::sameState(fewer.control.goalTree(), eager.control.goalTree()));
  CHECK(fewer.tasks() == eager.tasks());
}
