// The bridge: robots with their own GMoDS/OMACS replicas and DEMiR-CF instances on an
// in-memory bus (messages sent in turn t arrive in turn t+1) complete goal models together.
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <set>

#include <doctest/doctest.h>

#include "collbing/core/demircf.h"
#include "collbing/core/random.h"
#include "collbing/organization/control_component.h"
#include "collbing/organization/model_io.h"
#include "collbing/organization/render.h"
#include "conformance.h"

using namespace collbing;
using namespace collbing::org;
using namespace collbing::org::testing;

namespace {

struct TurnClock : core::Clock {
  core::Turn turn = 0;
  core::Turn now() const override { return turn; }
};

/// Cost: distance to the task's (x, y) when it has one, plus one.
struct PlaceCost : core::CostFunction {
  double getCost(const core::Task& task, const core::CostContext& ctx) const override {
    auto x = task.params.find("x");
    auto y = task.params.find("y");
    if (x == task.params.end() || y == task.params.end()) {
      return 1.0;
    }
    return 1.0 + core::distance(ctx.location,
                                {std::atof(x->second.c_str()), std::atof(y->second.c_str())});
  }
};

struct Team;

/// What a plan does when it finishes a task: raise events, then report achievement.
using Effects = std::function<void(ControlComponent&, const core::Task&)>;

/// A fake plan runner: executes any task in 3 turns, then applies the effects of its kind.
struct FakeExecution : ExecutionComponent {
  const TurnClock* clock = nullptr;
  ControlComponent* control = nullptr;
  const std::map<std::string, Effects>* effects = nullptr;
  std::optional<core::Task> doing;
  core::Turn done_at = 0;
  std::map<std::string, int>* executed = nullptr;  // task id -> completions, team-wide
  std::map<std::string, std::string>* executor = nullptr;
  std::string name;

  void start(const core::Task& task, const Params& params) override {
    CHECK(params == task.params);
    doing = task;
    done_at = clock->now() + 3;
  }
  void stop(const core::Task& task) override {
    if (doing && doing->id == task.id) {
      doing.reset();
    }
  }
  core::Turn estimate(const core::Task& task) override {
    return doing && doing->id == task.id ? done_at : clock->now() + 100;
  }
  void act() {
    if (!doing || clock->now() < done_at) {
      return;
    }
    const core::Task task = *doing;
    doing.reset();
    ++(*executed)[task.id.value];
    (*executor)[task.id.value] = name;
    auto it = effects->find(task.kind);
    if (it != effects->end()) {
      it->second(*control, task);
    }
    CHECK(control->achieved(task.id));
  }
};

struct Radio : core::MessageOutput {
  std::vector<core::Message>* outbox = nullptr;
  void broadcast(core::Message m) override { outbox->push_back(std::move(m)); }
};

struct Robot {
  std::string name;
  core::Vec2 at;
  FakeExecution execution;
  Radio radio;
  std::unique_ptr<ControlComponent> control;
  std::unique_ptr<core::DEMiRCF> demircf;
};

struct Team {
  TurnClock clock;
  PlaceCost cost;
  std::map<std::string, Effects> effects;
  std::vector<std::unique_ptr<Robot>> robots;
  std::vector<core::Message> next;
  std::map<std::string, int> executed;
  std::map<std::string, std::string> executor;
  double loss = 0.0;  ///< Each message is lost for each receiver with this probability.
  core::Rng rng{1};
  std::set<std::string> failed;  ///< Robots that are down: they neither step nor act.

  void add(const std::string& name, const GoalModel& goals, const RoleModel& roles,
           const Possesses& scores, core::Vec2 at) {
    auto r = std::make_unique<Robot>();
    r->name = name;
    r->at = at;
    r->radio.outbox = &next;
    r->execution.clock = &clock;
    r->execution.effects = &effects;
    r->execution.executed = &executed;
    r->execution.executor = &executor;
    r->execution.name = name;
    r->control =
        std::make_unique<ControlComponent>(core::AgentId{name}, goals, roles, scores, r->execution);
    r->demircf = std::make_unique<core::DEMiRCF>(
        core::AgentId{name}, r->control->capabilities(), core::TimingConfig{},
        core::DEMiRCF::Dependencies{*r->control, r->radio, clock, cost});
    r->control->attach(*r->demircf);
    r->execution.control = r->control.get();
    robots.push_back(std::move(r));
  }

  void start() {
    for (auto& r : robots) {
      r->control->initialize();
    }
  }

  /// Every working robot's replica is finished.
  bool allFinished() const {
    for (const auto& r : robots) {
      if (!failed.count(r->name) && !r->control->goalTree().finished()) {
        return false;
      }
    }
    return true;
  }

  /// Runs turns until every replica's root is final; `each` is called after every turn.
  core::Turn run(core::Turn limit, const std::function<void()>& each = {}) {
    while (clock.turn < limit && !allFinished()) {
      ++clock.turn;
      std::vector<core::Message> sent;
      sent.swap(next);
      for (auto& r : robots) {
        if (failed.count(r->name)) {
          continue;
        }
        std::vector<core::Message> inbox;
        for (const auto& m : sent) {
          if (m.sender.value != r->name && !rng.chance(loss)) {
            inbox.push_back(m);
          }
        }
        r->control->step(r->at, inbox);
      }
      for (auto& r : robots) {
        if (!failed.count(r->name)) {
          r->execution.act();
        }
      }
      if (each) {
        each();
      }
    }
    return clock.turn;
  }

  Robot& robot(const std::string& name) {
    for (auto& r : robots) {
      if (r->name == name) {
        return *r;
      }
    }
    FAIL("no robot " << name);
    return *robots.front();
  }

  /// `name` fails as the application's robots do: DEMiR-CF is silenced, the plan dropped.
  void fail(const std::string& name) {
    Robot& r = robot(name);
    failed.insert(name);
    r.demircf->agentFailed();
    if (r.execution.doing) {
      const core::TaskId id = r.execution.doing->id;
      r.execution.doing.reset();
      r.control->executionCanceled(id);
    }
  }
};

const char* kGoals = R"(<goalModel name="relay">
  <goal name="Mission" type="and">
    <goal name="Setup" auctioned="false">
      <trigger event="spawn" target="Search"><parameter name="n"/></trigger>
      <precedes target="Gather"/>
    </goal>
    <goal name="Gather" type="and">
      <precedes target="Assemble"/>
      <goal name="Search"><parameter name="n"/>
        <trigger event="found" target="Carry">
          <parameter name="item"/><parameter name="x"/><parameter name="y"/>
        </trigger>
      </goal>
      <goal name="Carry"><parameter name="item"/><parameter name="x"/><parameter name="y"/></goal>
    </goal>
    <goal name="Assemble"/>
  </goal></goalModel>)";

const char* kRoles = R"(<roleModel name="relay">
  <capability name="Move"/><capability name="Lift"/>
  <role name="Base"><requires capability="Move"/><achieves goal="Setup"/></role>
  <role name="Looker" extends="Base"><achieves goal="Search"/></role>
  <role name="Lifter" extends="Base"><requires capability="Lift"/>
    <achieves goal="Carry"/><achieves goal="Assemble"/></role>
</roleModel>)";

RoleModel rolesFrom(const std::string& xml) {
  core::Diagnostics diags;
  auto m = parseRoleModel(xml, "roles.xml", diags);
  INFO(diags.str());
  REQUIRE(m.has_value());
  return *m;
}

std::size_t countSpec(const GoalTree& tree, const std::string& name, GoalState state) {
  std::size_t n = 0;
  const SpecId s = *tree.model().find(name);
  for (const auto& g : tree.instances()) {
    n += g.spec == s && g.state == state ? 1 : 0;
  }
  return n;
}

std::size_t countSpec(const GoalTree& tree, const std::string& name) {
  std::size_t n = 0;
  const SpecId s = *tree.model().find(name);
  for (const auto& g : tree.instances()) {
    n += g.spec == s ? 1 : 0;
  }
  return n;
}

}  // namespace

namespace {
/// The relay model's plans: Setup spawns Search(1) and Search(2); Search(n) finds item i<n>.
void relayEffects(Team& team) {
  team.effects["Setup"] = [](ControlComponent& c, const core::Task& t) {
    CHECK(c.raiseEvent(t.id, "spawn", {{"n", "1"}}));
    CHECK(c.raiseEvent(t.id, "spawn", {{"n", "2"}}));
  };
  team.effects["Search"] = [](ControlComponent& c, const core::Task& t) {
    const std::string n = t.params.at("n");
    CHECK(c.raiseEvent(t.id, "found", {{"item", "i" + n}, {"x", n}, {"y", "0"}}));
  };
}
}  // namespace

TEST_CASE("a task id is built from the goal name and its parameters in name order") {
  CHECK(makeTaskId("Push-object-A", {{"y", "7"}, {"object", "A2"}, {"x", "3.5"}}).value ==
        "Push-object-A(object=A2,x=3.5,y=7)");
  CHECK(makeTaskId("Load-scenario", {}).value == "Load-scenario");
  CHECK(makeTaskId("G", {{"k", "a,b=c"}}).value == "G(k=a\\,b\\=c)");
}

TEST_CASE(
    "three robots with their own replicas and DEMiR-CF instances complete a goal model "
    "together") {
  const GoalModel goals = modelFrom(kGoals);
  const RoleModel roles = rolesFrom(kRoles);
  Team team;
  relayEffects(team);
  team.add("r1", goals, roles, {{"Move", 1.0}, {"Lift", 1.0}}, {0, 0});
  team.add("r2", goals, roles, {{"Move", 1.0}}, {1, 0});
  team.add("r3", goals, roles, {{"Move", 1.0}, {"Lift", 0.5}}, {2, 0});
  team.start();

  bool ordered = true;
  const core::Turn turns = team.run(400, [&] {
    for (const auto& r : team.robots) {
      const GoalTree& tree = r->control->goalTree();
      if (countSpec(tree, "Assemble", GoalState::kActive) > 0 &&
          countSpec(tree, "Carry", GoalState::kAchieved) != 2) {
        ordered = false;
      }
    }
  });
  INFO("turns: " << turns);
  CHECK(team.allFinished());
  CHECK(ordered);
  for (const auto& r : team.robots) {
    INFO(r->name << "\n" << instanceTreeText(r->control->goalTree()));
    const GoalTree& tree = r->control->goalTree();
    CHECK(toString(tree.instance(0).state) == "Achieved");
    // One instance per task on every robot, however many messages carried it.
    CHECK(countSpec(tree, "Search") == 2);
    CHECK(countSpec(tree, "Carry") == 2);
    CHECK(countSpec(tree, "Carry", GoalState::kAchieved) == 2);
    CHECK(r->control->problems().empty());
    for (const auto& p : r->control->problems()) {
      MESSAGE(p);
    }
  }
  // Every robot ran its own Setup; each auctioned task was executed by a robot able to.
  CHECK(team.executed["Setup"] == 3);
  // Without loss each auctioned task is executed exactly once.
  for (const char* id : {"Carry(item=i1,x=1,y=0)", "Carry(item=i2,x=2,y=0)", "Assemble"}) {
    INFO(id);
    CHECK(team.executed[id] == 1);
    CHECK(team.executor[id] != "r2");
  }
  CHECK(team.executed["Search(n=1)"] == 1);
  CHECK(team.executed["Search(n=2)"] == 1);
}

TEST_CASE(
    "with 40 percent of messages lost every replica completes the goal model and counts each "
    "task once however often it was executed") {
  const GoalModel goals = modelFrom(kGoals);
  const RoleModel roles = rolesFrom(kRoles);
  for (std::uint64_t seed : {1, 2, 3, 4}) {
    CAPTURE(seed);
    Team team;
    team.loss = 0.4;
    team.rng = core::Rng(seed);
    relayEffects(team);
    team.add("r1", goals, roles, {{"Move", 1.0}, {"Lift", 1.0}}, {0, 0});
    team.add("r2", goals, roles, {{"Move", 1.0}}, {1, 0});
    team.add("r3", goals, roles, {{"Move", 1.0}, {"Lift", 0.5}}, {2, 0});
    team.start();
    const core::Turn turns = team.run(3000);
    INFO("turns: " << turns);
    REQUIRE(team.allFinished());
    for (const auto& r : team.robots) {
      INFO(r->name << "\n" << instanceTreeText(r->control->goalTree()));
      const GoalTree& tree = r->control->goalTree();
      CHECK(countSpec(tree, "Search") == 2);
      CHECK(countSpec(tree, "Search", GoalState::kAchieved) == 2);
      CHECK(countSpec(tree, "Carry") == 2);
      CHECK(countSpec(tree, "Carry", GoalState::kAchieved) == 2);
      CHECK(countSpec(tree, "Assemble", GoalState::kAchieved) == 1);
      CHECK(r->control->problems().empty());
    }
    for (const char* id : {"Carry(item=i1,x=1,y=0)", "Carry(item=i2,x=2,y=0)", "Assemble"}) {
      INFO(id);
      CHECK(team.executed.count(id) == 1);  // executed (maybe twice under loss) ...
      CHECK(team.executor[id] != "r2");     // ... and only by robots able to
    }
  }
}

TEST_CASE("a lifter that fails while carrying leaves the task to the other lifter") {
  const GoalModel goals = modelFrom(kGoals);
  const RoleModel roles = rolesFrom(kRoles);
  for (double loss : {0.0, 0.3}) {
    CAPTURE(loss);
    Team team;
    team.loss = loss;
    relayEffects(team);
    team.add("r1", goals, roles, {{"Move", 1.0}, {"Lift", 1.0}}, {0, 0});
    team.add("r2", goals, roles, {{"Move", 1.0}}, {1, 0});
    team.add("r3", goals, roles, {{"Move", 1.0}, {"Lift", 0.5}}, {2, 0});
    team.start();
    std::string dropped, victim;
    team.run(3000, [&] {
      for (const char* name : {"r1", "r3"}) {
        FakeExecution& e = team.robot(name).execution;
        if (victim.empty() && e.doing && e.doing->kind == "Carry") {
          dropped = e.doing->id.value;
          victim = name;
          team.fail(name);
        }
      }
    });
    REQUIRE_FALSE(victim.empty());  // a lifter did fail while it was carrying
    const std::string other = victim == "r1" ? "r3" : "r1";
    CHECK(team.allFinished());
    CHECK(team.executed[dropped] == 1);
    CHECK(team.executor[dropped] == other);
    CHECK(team.executor["Assemble"] == other);
    CHECK(team.robot("r2").control->problems().empty());
    CHECK(team.robot(other).control->problems().empty());
  }
}

TEST_CASE(
    "a task learned from another robot creates its instance goal with its parameters and "
    "repeated achievements count once") {
  const GoalModel goals = modelFrom(kGoals);
  const RoleModel roles = rolesFrom(kRoles);
  Team team;
  team.add("solo", goals, roles, {{"Move", 1.0}}, {0, 0});
  team.start();
  ControlComponent& c = *team.robots[0]->control;
  CHECK(labelsOf(c.goalTree(), c.goalTree().activeLeaves()) == "Setup[1]");

  core::Task carry;
  carry.kind = "Carry";
  carry.params = {{"item", "i9"}, {"x", "4"}, {"y", "5"}};
  carry.id = makeTaskId(carry.kind, carry.params);
  c.taskDiscovered(carry);
  c.taskDiscovered(carry);
  auto i = c.instanceOf(carry.id);
  REQUIRE(i.has_value());
  CHECK(c.goalTree().instance(*i).params == carry.params);
  CHECK(toString(c.goalTree().instance(*i).state) == "Triggered");  // Gather waits for Setup
  CHECK(countSpec(c.goalTree(), "Carry") == 1);

  c.taskAchievedByOther(carry);
  c.taskAchievedByOther(carry);
  CHECK(countSpec(c.goalTree(), "Carry", GoalState::kAchieved) == 1);

  core::Task unknown;
  unknown.kind = "Search";
  unknown.params = {{"n", "7"}};
  unknown.id = makeTaskId(unknown.kind, unknown.params);
  c.taskAchievedByOther(unknown);  // unknown: created, then achieved
  REQUIRE(c.instanceOf(unknown.id).has_value());
  CHECK(toString(c.goalTree().instance(*c.instanceOf(unknown.id)).state) == "Achieved");
  CHECK(c.problems().empty());

  const core::Task task = c.taskOf(*i);
  CHECK(task.role == "Lifter");
  CHECK(task.required.size() == 2);
}

TEST_CASE("a robot announces the tasks its own work created but not those every replica creates") {
  const GoalModel goals = modelFrom(kGoals);
  const RoleModel roles = rolesFrom(kRoles);
  Team team;
  relayEffects(team);
  // The looker can search but not carry; the lifter can do neither (Lifter needs Move too).
  team.add("looker", goals, roles, {{"Move", 1.0}}, {0, 0});
  team.add("lifter", goals, roles, {{"Lift", 1.0}}, {1, 0});
  team.start();
  std::map<std::pair<std::string, std::string>, int> auctions;  // (sender, task) -> count
  team.run(200, [&] {
    for (const auto& m : team.next) {
      if (m.type == core::MessageType::kAuction) {
        ++auctions[{m.sender.value, m.task.kind}];
      }
    }
  });
  // Both replicas' Setup spawn the same searches: the lifter, which cannot search, leaves them
  // to the looker instead of announcing them.
  CHECK(auctions[{"lifter", "Search"}] == 0);
  CHECK(auctions[{"looker", "Search"}] >= 2);
  // What the looker found only it knew: it announces those tasks (again and again: nobody
  // can carry).
  CHECK(auctions[{"looker", "Carry"}] >= 4);
  CHECK(auctions[{"lifter", "Carry"}] == 0);
}

TEST_CASE("the object construction models run to completion with the seed's three agent types") {
  core::Diagnostics diags;
  auto goals = loadGoalModel("configs/CollBingGoals.xml", diags);
  auto roles = loadRoleModel("configs/CollBingRoles.xml", diags);
  INFO(diags.str());
  REQUIRE(goals.has_value());
  REQUIRE(roles.has_value());
  Team team;
  team.effects["Load-scenario"] = [](ControlComponent& c, const core::Task& t) {
    CHECK(c.raiseEvent(t.id, "loadA", {{"n", "1"}}));
    CHECK(c.raiseEvent(t.id, "loadA", {{"n", "2"}}));
    CHECK(c.raiseEvent(t.id, "loadB", {{"n", "1"}}));
    CHECK(c.raiseEvent(t.id, "loadC", {{"n", "1"}}));
  };
  for (const char* x : {"A", "B", "C"}) {
    const std::string type = x;
    team.effects["Find-object-" + type] = [type](ControlComponent& c, const core::Task& t) {
      const std::string n = t.params.at("n");
      CHECK(c.raiseEvent(t.id, "found" + type,
                         {{"object", type + n}, {"x", n}, {"y", type == "A" ? "1" : "2"}}));
    };
  }
  for (const char* x : {"B", "C"}) {
    const std::string type = x;
    team.effects["Push-object-" + type] = [type](ControlComponent& c, const core::Task& t) {
      Params p = t.params;
      p["cell"] = "0";
      CHECK(c.raiseEvent(t.id, "adjacent" + type, p));
    };
  }
  team.add("searcher", *goals, *roles, roles->possesses("SearcherAgent"), {0, 0});
  team.add("ac", *goals, *roles, roles->possesses("ACAgent"), {3, 0});
  team.add("b", *goals, *roles, roles->possesses("BAgent"), {6, 0});
  team.start();

  std::map<std::string, core::Turn> first_active;  // spec name -> first turn active anywhere
  std::map<std::string, core::Turn> last_achieved;
  const core::Turn turns = team.run(1000, [&] {
    for (const auto& r : team.robots) {
      const GoalTree& tree = r->control->goalTree();
      for (const auto& g : tree.instances()) {
        const std::string& name = tree.model().goal(g.spec).name;
        if (g.state == GoalState::kActive && !first_active.count(name)) {
          first_active[name] = team.clock.turn;
        }
      }
    }
    for (const auto& [id, n] : team.executed) {
      const std::string kind = id.substr(0, id.find('('));
      if (!last_achieved.count(id)) {
        last_achieved[id] = team.clock.turn;
        last_achieved[kind] = team.clock.turn;
      }
    }
  });
  INFO("turns: " << turns);
  CHECK(team.allFinished());
  for (const auto& r : team.robots) {
    INFO(r->name << "\n" << instanceTreeText(r->control->goalTree()));
    CHECK(toString(r->control->goalTree().instance(0).state) == "Achieved");
    CHECK(r->control->problems().empty());
  }
  // Team-wide ordering: no robot activated Add-object-B or Add-object-C before the last
  // Push-object-A was done (Add-object-C's plan waits at the gate for the B's).
  REQUIRE(first_active.count("Add-object-B"));
  REQUIRE(first_active.count("Add-object-C"));
  CHECK(first_active["Add-object-B"] >= last_achieved["Push-object-A"]);
  CHECK(first_active["Add-object-C"] >= last_achieved["Push-object-A"]);
  CHECK(team.executor["Push-object-B(object=B1,x=1,y=2)"] == "b");
  CHECK(team.executor["Push-object-A(object=A1,x=1,y=1)"] == "ac");
}

TEST_CASE("an event with parameters its trigger does not declare is refused and changes nothing") {
  const GoalModel goals = modelFrom(kGoals);
  const RoleModel roles = rolesFrom(kRoles);
  Team team;
  team.add("solo", goals, roles, {{"Move", 1.0}}, {0, 0});
  team.start();
  ControlComponent& c = *team.robots[0]->control;
  const auto setup = c.goalTree().activeLeaves();
  REQUIRE(setup.size() == 1);
  const core::TaskId id = c.taskOf(setup.front()).id;
  const std::size_t before = c.goalTree().size();
  CHECK_FALSE(c.raiseEvent(id, "spawn", {{"count", "1"}}));
  CHECK(c.goalTree().size() == before);
  CHECK(countSpec(c.goalTree(), "Search") == 0);
  REQUIRE(c.problems().size() == 1);
  CHECK(c.problems().front() ==
        "event spawn from Setup refused: event spawn takes the parameters (n) (its trigger of "
        "Search), not (count)");
  CHECK(c.raiseEvent(id, "spawn", {{"n", "1"}}));
  CHECK(countSpec(c.goalTree(), "Search") == 1);
}
