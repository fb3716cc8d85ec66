// The System Consistency module: the Plan-B precaution rules.
#include <doctest/doctest.h>

#include "test_support.h"

using namespace collbing::core;
using namespace collbing::core::testing;

namespace {

/// r1 at the origin, executing task t at (3, 4) (cost 5).
struct Executing : Single {
  Task t = makeTask("t", 3, 4);
  Executing() {
    framework.receive(award("r9", t, 5.0, 0));
    step();
    REQUIRE(state("t") == TaskState::kSelfInexec);
    out.clear();
  }
};

/// r1 at the origin with its own auction for t open.
struct Auctioning : Single {
  Task t = makeTask("t", 3, 4);
  explicit Auctioning(const std::string& name = "r1") : Single(name) {
    framework.newTask(t);
    step();
    REQUIRE(state("t") == TaskState::kSelfAuctioned);
    out.clear();
  }
};

}  // namespace

TEST_CASE("an auction for an achieved task gets a warning that it is achieved") {
  Single s;
  const Task t = makeTask("t", 1, 1);
  s.framework.receive(message(MessageType::kAchievedTask, "r2", t));
  s.out.clear();
  s.framework.receive(message(MessageType::kAuction, "r3", t, 2.0));
  const Message* w = s.out.last(MessageType::kWarning);
  REQUIRE(w != nullptr);
  CHECK(w->warning == WarningKind::kAchieved);
  CHECK(w->task.id == t.id);
  CHECK(s.out.count(MessageType::kBid) == 0);
  CHECK(s.state("t") == TaskState::kAchieved);
}

TEST_CASE("an execution message for an achieved task gets a warning that it is achieved") {
  Single s;
  const Task t = makeTask("t", 1, 1);
  s.framework.receive(message(MessageType::kAchievedTask, "r2", t));
  s.framework.receive(message(MessageType::kExecution, "r3", t, 2.0));
  REQUIRE(s.out.last(MessageType::kWarning) != nullptr);
  CHECK(s.out.last(MessageType::kWarning)->warning == WarningKind::kAchieved);
  CHECK(s.framework.counters().warnings == 1);
}

TEST_CASE("an agent that receives a warning that its task is achieved stops executing it") {
  Executing s;
  Message w = message(MessageType::kWarning, "r2", s.t);
  w.warning = WarningKind::kAchieved;
  s.framework.receive(w);
  CHECK(s.state("t") == TaskState::kAchieved);
  CHECK(s.agent.canceled == std::vector<std::string>{"t"});
}

TEST_CASE("a cheaper executor of the same task makes this agent cancel its own execution") {
  Executing s;
  s.framework.receive(message(MessageType::kExecution, "r2", s.t, 1.0));
  CHECK(s.agent.canceled == std::vector<std::string>{"t"});
  CHECK(s.state("t") == TaskState::kOthersInexec);
  CHECK(s.framework.task(s.t.id)->executor == AgentId{"r2"});
  CHECK_FALSE(s.framework.currentTask().has_value());
}

TEST_CASE("a costlier executor of the same task does not cancel this agent's execution") {
  Executing s;
  s.framework.receive(message(MessageType::kExecution, "r2", s.t, 9.0));
  CHECK(s.agent.canceled.empty());
  CHECK(s.state("t") == TaskState::kSelfInexec);
  const Message* w = s.out.last(MessageType::kWarning);
  REQUIRE(w != nullptr);
  CHECK(w->warning == WarningKind::kExecutedBy);
  CHECK(w->subject == AgentId{"r1"});
  CHECK(w->cost == doctest::Approx(5.0));
}

TEST_CASE("an executor at equal cost with a lower id wins the task") {
  Executing s;  // r1 at cost 5
  s.framework.receive(message(MessageType::kExecution, "r0", s.t, 5.0));
  CHECK(s.agent.canceled == std::vector<std::string>{"t"});
  Executing s2;
  s2.framework.receive(message(MessageType::kExecution, "r2", s2.t, 5.0));
  CHECK(s2.agent.canceled.empty());
}

TEST_CASE("an auction for a task this agent executes gets a warning naming this agent") {
  Executing s;
  s.framework.receive(message(MessageType::kAuction, "r2", s.t, 1.0));
  const Message* w = s.out.last(MessageType::kWarning);
  REQUIRE(w != nullptr);
  CHECK(w->warning == WarningKind::kExecutedBy);
  CHECK(w->subject == AgentId{"r1"});
  CHECK(s.out.count(MessageType::kBid) == 0);
  CHECK(s.state("t") == TaskState::kSelfInexec);
}

TEST_CASE("an execution message for a task under this agent's auction cancels the auction") {
  Auctioning s;
  s.framework.receive(message(MessageType::kExecution, "r2", s.t, 7.0));
  CHECK(s.state("t") == TaskState::kOthersInexec);
  CHECK(s.framework.selfState() == SelfState::kIdle);
  s.step(20);
  CHECK(s.out.count(MessageType::kAwardCoalLeader) == 0);
}

TEST_CASE("a competing auctioneer that knows more agents makes this agent cancel its auction") {
  Auctioning s;
  Message a = message(MessageType::kAuction, "r2", s.t, 9.0);
  a.known_agents = 3;  // r1 knows only r2
  s.framework.receive(a);
  CHECK(s.state("t") == TaskState::kOthersAuctioned);
  CHECK(s.framework.task(s.t.id)->executor == AgentId{"r2"});
  // It bids in the winner's auction instead.
  const Message* b = s.out.last(MessageType::kBid);
  REQUIRE(b != nullptr);
  CHECK(b->recipient == AgentId{"r2"});
}

TEST_CASE("a competing auctioneer that knows fewer agents is warned and this auction goes on") {
  Auctioning s;
  s.framework.addAgent(AgentId{"r3"}, caps({"Move"}), Vec2{});
  s.framework.addAgent(AgentId{"r4"}, caps({"Move"}), Vec2{});
  Message a = message(MessageType::kAuction, "r2", s.t, 9.0);
  a.known_agents = 1;
  s.framework.receive(a);
  CHECK(s.state("t") == TaskState::kSelfAuctioned);
  const Message* w = s.out.last(MessageType::kWarning);
  REQUIRE(w != nullptr);
  CHECK(w->warning == WarningKind::kAuctionedBy);
  CHECK(w->subject == AgentId{"r1"});
  CHECK(s.out.count(MessageType::kBid) == 0);
}

TEST_CASE("competing auctioneers that know as many agents leave the auction to the lower id") {
  Auctioning lower("r1");
  Message a = message(MessageType::kAuction, "r2", lower.t, 9.0);
  a.known_agents = 1;
  lower.framework.receive(a);
  CHECK(lower.state("t") == TaskState::kSelfAuctioned);

  Auctioning higher("r3");
  Message b = message(MessageType::kAuction, "r2", higher.t, 9.0);
  b.known_agents = 1;
  higher.framework.receive(b);
  CHECK(higher.state("t") == TaskState::kOthersAuctioned);
}

TEST_CASE("a cancellation from an agent that is not the task's executor is ignored") {
  Single s;
  const Task t = makeTask("t", 1, 1);
  s.framework.receive(message(MessageType::kExecution, "r2", t, 1.0));
  s.framework.receive(message(MessageType::kCancelExec, "r3", t));
  CHECK(s.state("t") == TaskState::kOthersInexec);
  s.framework.receive(message(MessageType::kCancelExec, "r2", t));
  CHECK(s.state("t") == TaskState::kAvailable);
}

namespace {
/// r1, which cannot execute t, heard r2 claim it at turn 0, then failed and recovered at turn
/// 3: it listens until turn 13, so it does not announce t when the claim ends at turn 10.
struct ListeningBystander : Single {
  Task t = makeTask("t", 1, 1);
  ListeningBystander() : Single("r1", caps({"Other"})) {
    framework.receive(message(MessageType::kExecution, "r2", t, 3.0, 0));
    step();
    framework.agentFailed();
    step(2);
    framework.agentRecovered();
    step(7);  // turn 10: the claim made at turn 0 ends
    REQUIRE(framework.selfState() == SelfState::kListening);
    REQUIRE(state("t") == TaskState::kUncertain);
  }
};
}  // namespace

TEST_CASE("a cancellation moves an uncertain task to available") {
  ListeningBystander s;
  const Task t = s.t;
  s.framework.receive(message(MessageType::kCancelExec, "r3", t));
  CHECK(s.state("t") == TaskState::kAvailable);
}

namespace {
/// Distance to the task, after finishing the current task first when there is one.
struct CommitmentCost : CostFunction {
  static Vec2 at(const Task& t) {
    return Vec2{std::atof(t.params.at("x").c_str()), std::atof(t.params.at("y").c_str())};
  }
  double getCost(const Task& task, const CostContext& c) const override {
    if (c.current_task == nullptr || c.current_task->id == task.id) {
      return distance(c.location, at(task));
    }
    return distance(c.location, at(*c.current_task)) + distance(at(*c.current_task), at(task));
  }
};

/// r1 at the origin executes c at (10, 0) and holds t at (1, 0) as its queued award.
struct BusyWithQueuedAward {
  ManualClock clock;
  RecordingOutput out;
  FakeAgent agent;
  CommitmentCost cost;
  DEMiRCF framework{AgentId{"r1"},
                    caps({"Move"}),
                    TimingConfig{},
                    {agent, out, clock, cost},
                    {},
                    DptssConfig{.queue_awards = true}};
  Task c = makeTask("c", 10, 0);
  Task t = makeTask("t", 1, 0);
  BusyWithQueuedAward() {
    agent.framework = &framework;
    agent.clock = &clock;
    for (const Task* task : {&c, &t}) {
      framework.receive(award("r9", *task, 1.0));
      if (task == &c) {
        ++clock.t;
        framework.tick();
      }
    }
    REQUIRE(framework.currentTask() == c.id);
    REQUIRE(framework.taskState(t.id) == TaskState::kAwarded);
    out.clear();
  }
};
}  // namespace

TEST_CASE("Execution messages and rule C2 cost a queued award after the current task, as bids do") {
  BusyWithQueuedAward s;
  s.clock.t = 5;
  s.framework.tick();  // status broadcast
  const Message* e = nullptr;
  for (const auto& m : s.out.sent) {
    if (m.type == MessageType::kExecution && m.task.id == s.t.id) {
      e = &m;
    }
  }
  REQUIRE(e != nullptr);
  CHECK(e->cost == doctest::Approx(19.0));  // 10 to c, then 9 back to t
  // An agent already executing t at 5 beats 19, though 5 > 1 (t from here, ignoring c).
  s.framework.receive(message(MessageType::kExecution, "r2", s.t, 5.0, 5));
  CHECK(s.framework.taskState(s.t.id) == TaskState::kOthersInexec);
  CHECK(s.framework.currentTask() == s.c.id);
  CHECK(s.agent.canceled.empty());
  CHECK(s.out.count(MessageType::kWarning) == 0);
}

TEST_CASE("an auction for a queued award is answered with the cost after the current task") {
  BusyWithQueuedAward s;
  s.framework.receive(message(MessageType::kAuction, "r2", s.t, 3.0));
  const Message* w = s.out.last(MessageType::kWarning);
  REQUIRE(w != nullptr);
  CHECK(w->warning == WarningKind::kExecutedBy);
  CHECK(w->cost == doctest::Approx(19.0));
}

TEST_CASE("the loser of rule C2 tells the others with a CancelExec") {
  Executing s;
  s.framework.receive(message(MessageType::kExecution, "r2", s.t, 1.0));
  CHECK(s.out.count(MessageType::kCancelExec, "t") == 1);
}

TEST_CASE("a bystander leaves a cheaper executor that stopped claiming for one that goes on") {
  Single s("r1", caps({"Other"}));
  const Task t = makeTask("t", 1, 1);
  s.framework.receive(message(MessageType::kExecution, "rL", t, 2.0, 0));
  s.step();
  s.framework.receive(message(MessageType::kExecution, "rW", t, 5.0, 1));
  CHECK(s.framework.task(t.id)->executor == AgentId{"rL"});  // both claims fresh: cheaper kept
  s.step(5);
  Message talk = message(MessageType::kBid, "rL", makeTask("u", 4, 4), 1.0, 6);
  talk.recipient = AgentId{"r7"};
  s.framework.receive(talk);  // rL is alive but no longer claims t
  s.framework.receive(message(MessageType::kExecution, "rW", t, 5.0, 6));
  CHECK(s.framework.task(t.id)->executor == AgentId{"rW"});
  // rW goes silent: its claim (not rL's) ends, commsTimeout after it was made.
  s.step(10);
  CHECK(s.log.when("t", TaskState::kOthersInexec, TaskState::kUncertain) == 16);
}

namespace {
struct Transitions : Observer {
  std::vector<std::pair<TaskState, TaskState>> seen;
  void taskStateChanged(const AgentId&, const Task&, TaskState from, TaskState to, Turn) override {
    seen.emplace_back(from, to);
  }
};
}  // namespace

TEST_CASE("an auction beaten by an executor or a stronger auctioneer moves in one transition") {
  for (const MessageType type : {MessageType::kExecution, MessageType::kAuction}) {
    ManualClock clock;
    RecordingOutput out;
    FakeAgent agent;
    DistanceCost cost;
    Transitions seen;
    DEMiRCF f(AgentId{"r3"}, caps({"Move"}), TimingConfig{}, {agent, out, clock, cost, &seen});
    const Task t = makeTask("t", 3, 4);
    f.newTask(t);
    clock.t = 1;
    f.tick();
    REQUIRE(f.taskState(t.id) == TaskState::kSelfAuctioned);
    seen.seen.clear();
    Message m = message(type, "r2", t, 1.0, 1);
    m.known_agents = 1;  // C4: equal counts, r2 < r3 wins
    f.receive(m);
    const TaskState to =
        type == MessageType::kExecution ? TaskState::kOthersInexec : TaskState::kOthersAuctioned;
    REQUIRE(seen.seen.size() == 1);
    CHECK(seen.seen[0] == std::pair{TaskState::kSelfAuctioned, to});
  }
}

TEST_CASE("a warning that a failed agent auctions a task is ignored") {
  Single s;
  const Task t = makeTask("t", 3, 4);
  s.framework.addAgent(AgentId{"r2"}, caps({"Move"}), Vec2{});
  s.step(10);  // r2 silent for commsTimeout: taken as failed
  REQUIRE(s.framework.agents().at(0).state == AgentState::kFailed);
  Message w = message(MessageType::kWarning, "r3", t);
  w.warning = WarningKind::kAuctionedBy;
  w.subject = AgentId{"r2"};
  s.framework.receive(w);
  CHECK(s.state("t") == TaskState::kAvailable);
  CHECK(s.out.count(MessageType::kBid) == 0);
}

TEST_CASE("an auction for a task a live agent executes is warned off as that agent's (C6)") {
  Single s("r1", caps({"Other"}));
  const Task t = makeTask("t", 1, 1);
  Message e = message(MessageType::kExecution, "r2", t, 3.0, 0);
  e.estimated_achievement = 40;
  s.framework.receive(e);
  s.framework.receive(message(MessageType::kAuction, "r3", t, 1.0, 0));
  const Message* w = s.out.last(MessageType::kWarning);
  REQUIRE(w != nullptr);
  CHECK(w->warning == WarningKind::kExecutedBy);
  CHECK(w->subject == AgentId{"r2"});
  CHECK(w->recipient == AgentId{"r3"});
  CHECK(w->cost == doctest::Approx(3.0));
  CHECK(w->estimated_achievement == 40);
  CHECK(s.state("t") == TaskState::kOthersInexec);
  CHECK(s.framework.task(t.id)->executor == AgentId{"r2"});
}

TEST_CASE("an auction for a task whose executor went silent is not warned off (C6)") {
  ListeningBystander s;
  const Task t = s.t;
  s.framework.receive(message(MessageType::kAuction, "r3", t, 1.0, 10));
  CHECK(s.out.count(MessageType::kWarning) == 0);
  CHECK(s.state("t") == TaskState::kOthersAuctioned);
}

TEST_CASE("a warning that another agent auctions a task is applied as its auction, with a bid") {
  Single s;
  const Task t = makeTask("t", 3, 4);
  Message w = message(MessageType::kWarning, "r3", t);
  w.warning = WarningKind::kAuctionedBy;
  w.subject = AgentId{"r2"};
  w.recipient = AgentId{"r4"};  // addressed to another agent: every receiver applies it
  s.framework.receive(w);
  CHECK(s.state("t") == TaskState::kOthersAuctioned);
  CHECK(s.framework.task(t.id)->executor == AgentId{"r2"});
  const Message* b = s.out.last(MessageType::kBid);
  REQUIRE(b != nullptr);
  CHECK(b->recipient == AgentId{"r2"});
  CHECK(b->cost == doctest::Approx(5.0));
}

TEST_CASE("a warning that a failed agent executes a task is ignored") {
  Single s("r1", caps({"Other"}));
  const Task t = makeTask("t", 3, 4);
  s.framework.addAgent(AgentId{"r2"}, caps({"Move"}), Vec2{});
  s.step(10);
  REQUIRE(s.framework.agents().at(0).state == AgentState::kFailed);
  Message w = message(MessageType::kWarning, "r3", t, 2.0);
  w.warning = WarningKind::kExecutedBy;
  w.subject = AgentId{"r2"};
  s.framework.receive(w);
  CHECK(s.state("t") == TaskState::kAvailable);
}

TEST_CASE("a bystander keeps the cheaper of two executors that both keep claiming the task") {
  Single s("r1", caps({"Other"}));
  const Task t = makeTask("t", 1, 1);
  for (Turn turn = 0; turn <= 20; turn += 5) {
    s.clock.t = turn;
    s.framework.tick();
    s.framework.receive(message(MessageType::kExecution, "rA", t, 2.0, turn));
    s.framework.receive(message(MessageType::kExecution, "rB", t, 4.0, turn));
    CHECK(s.framework.task(t.id)->executor == AgentId{"rA"});
  }
  // At equal cost the lower id is kept.
  s.framework.receive(message(MessageType::kExecution, "r0", t, 2.0, 20));
  CHECK(s.framework.task(t.id)->executor == AgentId{"r0"});
}
