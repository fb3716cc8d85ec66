// The DPTSS module: the four steps of task selection, on a model built by hand.
#include "dptss.h"

#include <doctest/doctest.h>

#include <limits>

#include "test_support.h"

using namespace collbing::core;
using namespace collbing::core::detail;
using namespace collbing::core::testing;

namespace {

struct DptssHarness {
  DptssHarness() = default;
  explicit DptssHarness(DptssConfig bounds) : dptss{ctx, models, auctions, bounds} {}
  ManualClock clock;
  RecordingOutput out;
  FakeAgent agent;
  DistanceCost cost;
  Context ctx{AgentId{"me"}, caps({"Move"}), TimingConfig{}, {agent, out, clock, cost}, {}};
  EventManager events;
  ModelManager models{ctx, events};
  AuctionManager auctions{ctx, events, models, [] { return true; }};
  Dptss dptss{ctx, models, auctions};

  TaskModel& add(const std::string& id, double x, double y,
                 std::initializer_list<const char*> req = {"Move"}) {
    return models.learn(makeTask(id, x, y, req), false);
  }
  void other(const std::string& id, double x, double y, std::initializer_list<const char*> c) {
    models.addAgent(AgentId{id}, caps(c), Vec2{x, y});
  }
};

}  // namespace

TEST_CASE("an awarded task is selected before a cheaper free task and needs no auction") {
  DptssHarness h;
  h.add("near", 1, 0);
  h.add("far", 9, 0);
  h.models.apply(TaskId{"far"}, TaskEvent::kAwardedToSelf);
  const Selection s = h.dptss.selectTask();
  CHECK(s.kind == Selection::Kind::kExecuteAwarded);
  REQUIRE(s.task != nullptr);
  CHECK(s.task->task.id == TaskId{"far"});
}

TEST_CASE("the cheapest free task is selected for auction") {
  DptssHarness h;
  h.add("b", 5, 0);
  h.add("a", 2, 0);
  h.add("c", 3, 0);
  const Selection s = h.dptss.selectTask();
  CHECK(s.kind == Selection::Kind::kAuction);
  CHECK(s.task->task.id == TaskId{"a"});
  CHECK(s.cost == doctest::Approx(2.0));
}

TEST_CASE("nothing is selected when no task is eligible") {
  DptssHarness h;
  h.add("needs-prod", 1, 0, {"Move", "Prod"});
  h.add("done", 1, 0);
  h.models.apply(TaskId{"done"}, TaskEvent::kAchieved);
  h.add("taken", 1, 0);
  h.models.apply(TaskId{"taken"}, TaskEvent::kExecutionReceived, AgentId{"r2"}, 1.0);
  h.add("excluded", 1, 0).excluded = true;
  CHECK(h.dptss.getEligibleTasks().empty());
  CHECK(h.dptss.selectTask().kind == Selection::Kind::kNone);
}

TEST_CASE("the task under this agent's own auction is selected again without a new auction") {
  DptssHarness h;
  h.add("a", 2, 0);
  h.auctions.start(h.models.find(TaskId{"a"})->task, 2.0, true);
  h.add("b", 9, 0);
  const Selection s = h.dptss.selectTask();
  CHECK(s.kind == Selection::Kind::kKeep);
  CHECK(s.task->task.id == TaskId{"a"});
}

TEST_CASE("uncertain tasks are free and can be selected") {
  DptssHarness h;
  h.add("u", 1, 0);
  h.models.apply(TaskId{"u"}, TaskEvent::kAuctionReceived, AgentId{"r2"});
  h.models.apply(TaskId{"u"}, TaskEvent::kAuctionTimeout);
  REQUIRE(h.models.find(TaskId{"u"})->state == TaskState::kUncertain);
  CHECK(h.dptss.selectTask().kind == Selection::Kind::kAuction);
}

TEST_CASE("a task only this agent can do is critical and comes first in the rough schedule") {
  DptssHarness h;
  h.other("r2", 0, 0, {"Move"});
  h.ctx.capabilities = caps({"Move", "Prod"});
  h.add("anyone", 1, 0);
  h.add("only-me", 8, 0, {"Move", "Prod"});
  const auto eligible = h.dptss.getEligibleTasks();
  const auto critical = h.dptss.generateCriticalTaskList(eligible);
  REQUIRE(critical.size() == 1);
  CHECK(critical[0].model->task.id == TaskId{"only-me"});
  const auto schedule = h.dptss.generateRoughSchedule(eligible, critical);
  REQUIRE(schedule.size() == 2);
  CHECK(schedule[0].model->task.id == TaskId{"only-me"});
  CHECK(schedule[0].agent == AgentId{"me"});
  CHECK(schedule[1].agent == AgentId{"r2"});
  CHECK(h.dptss.selectTask().task->task.id == TaskId{"only-me"});
}

TEST_CASE("the rough schedule gives a task to the idle agent nearest to it") {
  DptssHarness h;
  h.ctx.location = Vec2{0, 0};
  h.other("r2", 10, 0, {"Move"});
  h.add("east", 9, 0);   // r2 is 1 away, this agent 9
  h.add("west", -4, 0);  // this agent is 4 away, r2 14
  const auto eligible = h.dptss.getEligibleTasks();
  const auto schedule = h.dptss.generateRoughSchedule(eligible, {});
  REQUIRE(schedule.size() == 2);
  CHECK(schedule[0].model->task.id == TaskId{"east"});
  CHECK(schedule[0].agent == AgentId{"r2"});
  CHECK(schedule[1].model->task.id == TaskId{"west"});
  CHECK(schedule[1].agent == AgentId{"me"});
  const auto priority = h.dptss.generatePriorityList(eligible, schedule);
  CHECK(priority.front().model->task.id == TaskId{"west"});
}

TEST_CASE("busy agents take no part in the rough schedule") {
  DptssHarness h;
  h.other("r2", 10, 0, {"Move"});
  Message busy = message(MessageType::kExecution, "r2", makeTask("x", 0, 0));
  busy.sender_location = Vec2{10, 0};
  h.models.heard(busy);
  h.add("east", 9, 0);
  h.add("west", -4, 0);
  const auto eligible = h.dptss.getEligibleTasks();
  const auto schedule = h.dptss.generateRoughSchedule(eligible, {});
  REQUIRE(schedule.size() == 1);
  CHECK(schedule[0].model->task.id == TaskId{"west"});
  CHECK(schedule[0].agent == AgentId{"me"});
}

TEST_CASE("resource capacity limits eligibility only when a task needs some") {
  DptssHarness h;
  h.add("light", 1, 0);
  h.add("heavy", 1, 0).task.required_capacity = 5.0;
  CHECK(h.dptss.getEligibleTasks().size() == 1);
  h.ctx.resource_capacity = 4.0;
  CHECK(h.dptss.getEligibleTasks().size() == 1);
  h.ctx.resource_capacity = 5.0;
  CHECK(h.dptss.getEligibleTasks().size() == 2);
}

TEST_CASE("with scheduleTasks 1 an agent selects its nearest task though an idle agent is nearer") {
  // The seed's schedule gives "near" to r2 (0.5 away) and "far" to this agent, which then
  // auctions "far". With the bound, only this agent's cheapest task ("near") is paired: r2
  // takes it in the schedule, this agent gets none, and the cheapest free task leads.
  DptssHarness seed;
  DptssHarness bounded{DptssConfig{.schedule_tasks = 1}};
  for (DptssHarness* h : {&seed, &bounded}) {
    h->ctx.location = Vec2{0, 0};
    h->other("r2", 1.5, 0, {"Move"});
    h->add("near", 1, 0);
    h->add("far", 5, 0);
  }
  const Selection full = seed.dptss.selectTask();
  CHECK(full.kind == Selection::Kind::kAuction);
  CHECK(full.task->task.id == TaskId{"far"});
  const auto eligible = bounded.dptss.getEligibleTasks();
  const auto schedule = bounded.dptss.generateRoughSchedule(eligible, {});
  REQUIRE(schedule.size() == 1);
  CHECK(schedule[0].model->task.id == TaskId{"near"});
  CHECK(schedule[0].agent == AgentId{"r2"});
  const Selection s = bounded.dptss.selectTask();
  CHECK(s.kind == Selection::Kind::kAuction);
  CHECK(s.task->task.id == TaskId{"near"});
  CHECK(s.cost == doctest::Approx(1.0));
}

TEST_CASE("with scheduleAgents 1 only the nearest idle agent takes part in the rough schedule") {
  DptssHarness h{DptssConfig{.schedule_agents = 1}};
  h.ctx.location = Vec2{0, 0};
  h.other("r2", 2, 0, {"Move"});
  h.other("r3", 50, 0, {"Move"});
  h.add("t1", 2, 0);   // r2's
  h.add("t2", 50, 0);  // r3's, were r3 in the schedule
  h.add("t3", -1, 0);  // this agent's
  const auto schedule = h.dptss.generateRoughSchedule(h.dptss.getEligibleTasks(), {});
  REQUIRE(schedule.size() == 2);
  CHECK(schedule[0].model->task.id == TaskId{"t1"});
  CHECK(schedule[0].agent == AgentId{"r2"});
  CHECK(schedule[1].model->task.id == TaskId{"t3"});
  CHECK(schedule[1].agent == AgentId{"me"});
}

TEST_CASE("bounds at least as large as the tasks and agents leave the rough schedule unchanged") {
  DptssHarness seed;
  DptssHarness bounded{DptssConfig{.schedule_tasks = 3, .schedule_agents = 2}};
  for (DptssHarness* h : {&seed, &bounded}) {
    h->ctx.location = Vec2{0, 0};
    h->other("r2", 2, 0, {"Move"});
    h->other("r3", 50, 0, {"Move"});
    h->add("t1", 2, 0);
    h->add("t2", 50, 0);
    h->add("t3", -1, 0);
  }
  const auto a = seed.dptss.generateRoughSchedule(seed.dptss.getEligibleTasks(), {});
  const auto b = bounded.dptss.generateRoughSchedule(bounded.dptss.getEligibleTasks(), {});
  REQUIRE(a.size() == 3);
  REQUIRE(b.size() == 3);
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].model->task.id == b[i].model->task.id);
    CHECK(a[i].agent == b[i].agent);
    CHECK(a[i].cost == b[i].cost);
  }
}

TEST_CASE("tasks whose cost is NaN rank after every other and the bounded cut ignores them") {
  // A NaN cost (here a task at an unknown location) ranks as +infinity, ties by id: the
  // orderings stay strict weak orderings, as std::nth_element and std::sort require.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  DptssHarness full;
  DptssHarness bounded{DptssConfig{.schedule_tasks = 2, .schedule_agents = 1}};
  for (DptssHarness* h : {&full, &bounded}) {
    h->ctx.location = Vec2{0, 0};
    h->other("r2", nan, 0, {"Move"});
    h->other("r3", 9, 0, {"Move"});
    h->add("nan2", nan, 0);
    h->add("a", 3, 0);
    h->add("nan1", nan, 0);
    h->add("b", 1, 0);
    h->add("c", 2, 0);
  }
  const auto eligible = bounded.dptss.getEligibleTasks();
  const auto schedule = bounded.dptss.generateRoughSchedule(eligible, {});
  REQUIRE(schedule.size() == 2);
  CHECK(schedule[0].model->task.id == TaskId{"b"});
  CHECK(schedule[0].agent == AgentId{"me"});
  CHECK(schedule[1].model->task.id == TaskId{"c"});
  CHECK(schedule[1].agent == AgentId{"r3"});
  const auto all = full.dptss.getEligibleTasks();
  const auto list = full.dptss.generatePriorityList(all, full.dptss.generateRoughSchedule(all, {}));
  REQUIRE(list.size() == 5);
  const char* expected[] = {"b", "c", "a", "nan1", "nan2"};
  for (std::size_t i = 0; i < list.size(); ++i) {
    CHECK(list[i].model->task.id == TaskId{expected[i]});
  }
  for (DptssHarness* h : {&full, &bounded}) {
    const Selection s = h->dptss.selectTask();
    CHECK(s.kind == Selection::Kind::kAuction);
    CHECK(s.task->task.id == TaskId{"b"});
    CHECK(s.cost == 1.0);
  }
}
