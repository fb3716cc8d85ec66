// The Model Update module: what received messages do to this agent's models and outputs.
#include <doctest/doctest.h>

#include "id_index.h"
#include "test_support.h"

using namespace collbing::core;
using namespace collbing::core::testing;

TEST_CASE("an agent bids on every auctioned task it is capable of and on no other") {
  Single s("r1", caps({"Move"}));
  s.framework.receive(message(MessageType::kAuction, "r2", makeTask("a", 3, 4), 9.0));
  s.framework.receive(message(MessageType::kAuction, "r3", makeTask("b", 6, 8), 9.0));
  s.framework.receive(
      message(MessageType::kAuction, "r3", makeTask("c", 1, 1, {"Move", "Prod"}), 9.0));
  REQUIRE(s.out.count(MessageType::kBid) == 2);
  CHECK(s.out.count(MessageType::kBid, "a") == 1);
  CHECK(s.out.count(MessageType::kBid, "b") == 1);
  CHECK(s.out.count(MessageType::kBid, "c") == 0);
  const Message* b = s.out.last(MessageType::kBid);
  CHECK(b->recipient == AgentId{"r3"});
  CHECK(b->cost == doctest::Approx(10.0));
  CHECK(s.state("a") == TaskState::kOthersAuctioned);
  CHECK(s.state("c") == TaskState::kOthersAuctioned);
}

TEST_CASE("an award to this agent is confirmed to the auctioneer") {
  Single s;
  const Task t = makeTask("t", 3, 4);
  s.framework.receive(message(MessageType::kAuction, "r2", t, 9.0));
  s.framework.receive(award("r2", t, 5.0));
  const Message* c = s.out.last(MessageType::kConfirm);
  REQUIRE(c != nullptr);
  CHECK(c->recipient == AgentId{"r2"});
  CHECK(c->task.id == t.id);
  CHECK(s.state("t") == TaskState::kAwarded);
}

TEST_CASE("an agent that already holds an awarded task declines another award") {
  Single s("r1", caps({"Move"}), {}, {.queue_awards = true});
  s.agent.auto_ready = false;
  for (const char* id : {"t1", "t2", "t3"}) {
    s.framework.receive(award("r2", makeTask(id, 1, 0), 1.0));
    if (std::string(id) == "t1") {
      s.step();  // t1 goes to execution (not ready yet), t2 may still wait as awarded
    }
  }
  CHECK(s.state("t1") == TaskState::kAwarded);
  CHECK(s.framework.currentTask() == TaskId{"t1"});
  CHECK(s.state("t2") == TaskState::kAwarded);
  CHECK(s.state("t3") == TaskState::kAvailable);
  CHECK(s.out.count(MessageType::kConfirm) == 2);
}

TEST_CASE("an award to another agent keeps the task off this agent's free list") {
  Single s("r1", caps({"Other"}));
  const Task t = makeTask("t", 3, 4);
  Message award = message(MessageType::kAwardCoalLeader, "r2", t, 5.0);
  award.recipient = AgentId{"r3"};
  s.framework.receive(award);
  CHECK(s.state("t") == TaskState::kOthersAuctioned);
  CHECK(s.out.count(MessageType::kConfirm) == 0);
}

TEST_CASE("achieved tasks are re-broadcast every achievedTaskCycle turns") {
  Single s("r1", caps({"Other"}));
  s.framework.receive(message(MessageType::kAchievedTask, "r2", makeTask("a", 1, 1)));
  s.framework.receive(message(MessageType::kAchievedTask, "r2", makeTask("b", 1, 1)));
  s.step(14);
  CHECK(s.out.count(MessageType::kAchievedTask) == 0);
  s.step(1);
  CHECK(s.out.count(MessageType::kAchievedTask) == 2);
  s.step(15);
  CHECK(s.out.count(MessageType::kAchievedTask) == 4);
}

TEST_CASE("an achieved message for this agent's executing task cancels its execution") {
  Single s;
  const Task t = makeTask("t", 3, 4);
  s.framework.receive(award("r2", t, 5.0));
  s.step();
  REQUIRE(s.state("t") == TaskState::kSelfInexec);
  s.out.clear();
  s.framework.receive(message(MessageType::kAchievedTask, "r3", t));
  CHECK(s.agent.canceled == std::vector<std::string>{"t"});
  CHECK(s.out.count(MessageType::kCancelExec, "t") == 1);
  CHECK(s.state("t") == TaskState::kAchieved);
  CHECK(s.framework.selfState() == SelfState::kIdle);
}

TEST_CASE("tasks and agents are discovered from any message") {
  Single s("r1", caps({"Other"}));
  Message m = message(MessageType::kExecution, "r2", makeTask("t", 1, 1), 1.0);
  m.sender_location = Vec2{4, 2};
  m.sender_capabilities = caps({"Move", "Prod"});
  s.framework.receive(m);
  CHECK(s.agent.discovered == std::vector<std::string>{"t"});
  const auto agents = s.framework.agents();
  REQUIRE(agents.size() == 1);
  CHECK(agents[0].id == AgentId{"r2"});
  CHECK(agents[0].location == Vec2{4, 2});
  CHECK(agents[0].capabilities == caps({"Move", "Prod"}));
  CHECK(agents[0].state == AgentState::kExecuting);
}

TEST_CASE("a local task is executed at once, never auctioned and never broadcast as achieved") {
  Single s;
  Task load = makeTask("load", 0, 0);
  s.framework.addTask(load);
  CHECK(s.agent.changed == std::vector<std::string>{"load"});
  CHECK(s.state("load") == TaskState::kSelfInexec);
  s.framework.taskAchieved(load.id);
  s.step(40);
  CHECK(s.out.count(MessageType::kAuction) == 0);
  CHECK(s.out.count(MessageType::kAchievedTask) == 0);
  CHECK(s.out.count(MessageType::kExecution) == 0);
  CHECK(s.state("load") == TaskState::kAchieved);
}

TEST_CASE("a failed agent sends nothing and ignores messages until it recovers") {
  Single s;
  s.framework.agentFailed();
  s.framework.receive(message(MessageType::kAuction, "r2", makeTask("t", 1, 1), 9.0));
  s.step(30);
  CHECK(s.out.sent.empty());
  CHECK(s.framework.selfState() == SelfState::kFailed);
  CHECK_FALSE(s.framework.taskState(TaskId{"t"}).has_value());
  s.framework.agentRecovered();
  CHECK(s.framework.selfState() == SelfState::kListening);
  s.framework.newTask(makeTask("u", 1, 1));
  s.step(9);
  CHECK(s.out.count(MessageType::kAuction) == 0);
  s.step(2);
  CHECK(s.out.count(MessageType::kAuction) == 1);
}

TEST_CASE("an unachievable task is given up for good and the others are told") {
  Single s;
  const Task t = makeTask("t", 1, 1);
  s.framework.receive(award("r2", t, 5.0));
  s.step();
  s.framework.taskUnachievable(t.id);
  CHECK(s.out.count(MessageType::kCancelExec, "t") == 1);
  CHECK(s.state("t") == TaskState::kAvailable);
  s.step(30);
  CHECK(s.out.count(MessageType::kAuction, "t") == 0);
  s.framework.receive(message(MessageType::kAuction, "r3", t, 9.0));
  CHECK(s.out.count(MessageType::kBid, "t") == 0);
}

TEST_CASE("an unachievable task made retryable is bid on again") {
  Single s;
  const Task t = makeTask("t", 1, 1);
  s.framework.receive(award("r2", t, 5.0));
  s.step();
  s.framework.taskUnachievable(t.id);
  s.step(30);
  s.framework.receive(message(MessageType::kAuction, "r3", t, 9.0));
  REQUIRE(s.out.count(MessageType::kBid, "t") == 0);
  s.framework.taskRetryable(t.id);
  s.framework.taskRetryable(TaskId{"unknown"});  // ignored
  s.framework.receive(message(MessageType::kAuction, "r3", t, 9.0));
  CHECK(s.out.count(MessageType::kBid, "t") == 1);
}

TEST_CASE("an achieved message teaches the tasks the achievement created before the achievement") {
  Single s("r1", caps({"Other"}));
  Message m = message(MessageType::kAchievedTask, "r2", makeTask("find", 1, 1));
  m.created = {makeTask("push", 2, 2)};
  s.framework.receive(m);
  CHECK(s.agent.discovered == std::vector<std::string>{"push", "find"});
  CHECK(s.state("push") == TaskState::kAvailable);
  CHECK(s.state("find") == TaskState::kAchieved);
  // This agent's bucket brigade relays what the achievement created.
  s.step(15);
  const Message* relay = s.out.last(MessageType::kAchievedTask);
  REQUIRE(relay != nullptr);
  REQUIRE(relay->created.size() == 1);
  CHECK(relay->created[0].id == TaskId{"push"});
}

TEST_CASE("an agent's own achievement carries the tasks it created") {
  Single s;
  const Task t = makeTask("find", 1, 1);
  s.framework.receive(award("r2", t, 1.0));
  s.step();
  s.framework.taskAchieved(t.id, {makeTask("push", 2, 2)});
  const Message* a = s.out.last(MessageType::kAchievedTask);
  REQUIRE(a != nullptr);
  REQUIRE(a->created.size() == 1);
  CHECK(a->created[0].id == TaskId{"push"});
}

namespace {
/// r1, which cannot execute "t" (so it never selects it), hears r2 claim it at turn 0.
struct Bystander : Single {
  Task t = makeTask("t", 1, 1);
  Bystander() : Single("r1", caps({"Other"})) {
    Message e = message(MessageType::kExecution, "r2", t, 1.0, 0);
    e.estimated_achievement = 100;
    framework.receive(e);
    REQUIRE(state("t") == TaskState::kOthersInexec);
  }
  /// r2 keeps talking (a Bid for an unrelated task) without claiming t.
  void r2Talks() {
    Message b = message(MessageType::kBid, "r2", makeTask("other", 5, 5), 1.0, clock.t);
    b.recipient = AgentId{"r7"};
    framework.receive(b);
  }
};
}  // namespace

TEST_CASE(
    "a task whose executor stops sending Execution messages is uncertain after commsTimeout") {
  Bystander s;
  for (int turn = 1; turn <= 9; ++turn) {
    s.step();
    s.r2Talks();  // r2 is alive: its comms timeout never fires
  }
  CHECK(s.state("t") == TaskState::kOthersInexec);
  s.step();  // turn 10 = 0 + commsTimeout
  CHECK(s.log.when("t", TaskState::kOthersInexec, TaskState::kUncertain) == 10);
  CHECK(s.framework.agents().at(0).state != AgentState::kFailed);
  // Unable to do it, this agent adopts the orphaned task and announces it with no own bid.
  CHECK(s.state("t") == TaskState::kSelfAuctioned);
  REQUIRE(s.out.last(MessageType::kAuction) != nullptr);
  CHECK(s.out.last(MessageType::kAuction)->task.id == s.t.id);
}

TEST_CASE("each Execution message from the executor restarts its task's execution timeout") {
  Bystander s;
  for (int turn = 1; turn <= 30; ++turn) {
    s.step();
    if (turn % 5 == 0) {
      Message e = message(MessageType::kExecution, "r2", s.t, 1.0, s.clock.t);
      e.estimated_achievement = s.clock.t + 50;
      s.framework.receive(e);
    }
  }
  CHECK(s.state("t") == TaskState::kOthersInexec);
}

TEST_CASE("an executor that announces it has no commitment frees its task at once") {
  Bystander s;
  s.step(2);
  Message stale = message(MessageType::kMyLocation, "r2", Task{}, 0.0, /*at=*/0);
  s.framework.receive(stale);  // sent with the claim, not after it: proves nothing
  CHECK(s.state("t") == TaskState::kOthersInexec);
  Message idle = message(MessageType::kMyLocation, "r2", Task{}, 0.0, /*at=*/2);
  s.framework.receive(idle);
  CHECK(s.state("t") == TaskState::kAvailable);
}

TEST_CASE("a task whose executor's estimate is auctionTimeout turns past is uncertain") {
  Bystander s;
  // r2 keeps claiming t with an estimate of turn 3 that it never meets.
  for (int turn = 1; turn <= 27; ++turn) {
    s.step();
    if (turn % 5 == 0) {
      Message e = message(MessageType::kExecution, "r2", s.t, 1.0, s.clock.t);
      e.estimated_achievement = 3;
      s.framework.receive(e);
    }
  }
  CHECK(s.state("t") == TaskState::kOthersInexec);
  s.step();  // turn 28 = 3 + auctionTimeout
  CHECK(s.log.when("t", TaskState::kOthersInexec, TaskState::kUncertain) == 28);
}

TEST_CASE("a cancellation older than the executor's latest claim is ignored") {
  Bystander s;
  s.step(4);
  Message e = message(MessageType::kExecution, "r2", s.t, 1.0, 4);
  s.framework.receive(e);
  s.framework.receive(message(MessageType::kCancelExec, "r2", s.t, 0.0, 3));  // delayed
  CHECK(s.state("t") == TaskState::kOthersInexec);
  s.framework.receive(message(MessageType::kCancelExec, "r2", s.t, 0.0, 4));
  CHECK(s.state("t") == TaskState::kAvailable);
}

TEST_CASE("a task given up is cancelled again with every status broadcast for commsTimeout turns") {
  Single s;
  const Task t = makeTask("t", 1, 1);
  s.framework.receive(award("r2", t, 5.0));
  s.step();  // turn 1: executing
  s.framework.taskUnachievable(t.id);
  CHECK(s.out.count(MessageType::kCancelExec, "t") == 1);
  s.step(4);  // turn 5: status broadcast
  CHECK(s.out.count(MessageType::kCancelExec, "t") == 2);
  s.step(5);  // turn 10
  CHECK(s.out.count(MessageType::kCancelExec, "t") == 3);
  s.step(20);  // turn 11 = 1 + commsTimeout was the last turn to repeat it
  CHECK(s.out.count(MessageType::kCancelExec, "t") == 3);
}

TEST_CASE("a recovered agent that resumes its task keeps it and reports it at once") {
  Single s;
  const Task t = makeTask("t", 1, 1);
  s.framework.receive(award("r2", t, 5.0));
  s.step();
  REQUIRE(s.state("t") == TaskState::kSelfInexec);
  s.framework.agentFailed();
  s.step(20);
  s.out.clear();
  s.framework.agentRecovered(t.id);
  CHECK(s.state("t") == TaskState::kSelfInexec);
  CHECK(s.framework.currentTask() == t.id);
  CHECK(s.framework.selfState() == SelfState::kListening);
  CHECK(s.out.count(MessageType::kExecution, "t") == 1);
  CHECK(s.out.count(MessageType::kCancelExec) == 0);
  CHECK(s.agent.canceled.empty());
}

TEST_CASE("a recovered agent drops every commitment it does not resume, each with a CancelExec") {
  Single s("r1", caps({"Move"}), {}, {.queue_awards = true});
  s.agent.auto_ready = false;
  const Task a = makeTask("a", 1, 1);
  const Task b = makeTask("b", 2, 2);
  for (const Task* t : {&a, &b}) {
    Message award = message(MessageType::kAwardCoalLeader, "r2", *t, 5.0);
    award.recipient = AgentId{"r1"};
    s.framework.receive(award);
    s.step();  // a goes to execution (not ready yet); b waits as the queued award
  }
  REQUIRE(s.framework.currentTask() == a.id);
  REQUIRE(s.state("b") == TaskState::kAwarded);
  s.framework.agentFailed();
  s.step(3);
  s.out.clear();
  s.framework.agentRecovered();
  CHECK(s.state("a") == TaskState::kAvailable);
  CHECK(s.state("b") == TaskState::kAvailable);
  CHECK_FALSE(s.framework.currentTask().has_value());
  CHECK(s.out.count(MessageType::kCancelExec, "a") == 1);
  CHECK(s.out.count(MessageType::kCancelExec, "b") == 1);
  CHECK(s.out.count(MessageType::kExecution) == 0);
}

TEST_CASE("a recovered agent ends each of its own open auctions with one CancelExec") {
  // Regression: ending every auction read the id of an auction it had just erased (found by
  // the protocol checker under AddressSanitizer).
  Single s;
  s.framework.newTask(makeTask("u", 1, 1));
  s.step();
  REQUIRE(s.state("u") == TaskState::kSelfAuctioned);
  s.framework.agentFailed();
  s.out.clear();
  s.framework.agentRecovered();
  CHECK(s.state("u") == TaskState::kAvailable);
  CHECK(s.out.count(MessageType::kCancelExec, "u") == 1);
}

TEST_CASE("a recovered agent asked to resume a task it no longer holds drops everything") {
  Single s;
  s.framework.agentFailed();
  s.framework.agentRecovered(TaskId{"never-heard-of"});
  CHECK(s.framework.selfState() == SelfState::kListening);
  CHECK(s.framework.tasks().empty());
}

TEST_CASE("a task whose execution the agent cancels is released and may be selected again") {
  Single s;
  const Task t = makeTask("t", 3, 4);
  s.framework.receive(award("r2", t, 5.0));
  s.step();
  REQUIRE(s.state("t") == TaskState::kSelfInexec);
  s.out.clear();
  s.framework.taskExecutionCanceled(t.id);
  CHECK(s.state("t") == TaskState::kAvailable);
  CHECK_FALSE(s.framework.currentTask().has_value());
  CHECK(s.out.count(MessageType::kCancelExec, "t") == 1);
  CHECK(s.agent.canceled.empty());  // the execution side stopped it itself
  // Unlike an unachievable task, it is not excluded: DPTSS auctions it again at once.
  s.step();
  CHECK(s.state("t") == TaskState::kSelfAuctioned);
  CHECK(s.out.count(MessageType::kAuction, "t") == 1);
}

TEST_CASE("a message whose task hash does not fit its task id is applied to the right task") {
  Single s;
  const Task t = makeTask("a-task-id-longer-than-the-short-string-buffer", 3, 4);
  s.framework.receive(message(MessageType::kAuction, "r2", t, 9.0));
  Message wrong = message(MessageType::kExecution, "r2", t, 9.0);
  wrong.task_id_hash = 12345;  // not the id's hash: the receiver looks again with its own
  s.framework.receive(wrong);
  CHECK(s.state(t.id.value) == TaskState::kOthersInexec);
  Message fresh = message(MessageType::kAuction, "r3", makeTask("b", 1, 1), 9.0);
  fresh.task_id_hash = 12345;  // an unknown task with a wrong hash is learned once
  s.framework.receive(fresh);
  s.framework.receive(message(MessageType::kExecution, "r3", makeTask("b", 1, 1), 9.0));
  CHECK(s.state("b") == TaskState::kOthersInexec);
  CHECK(s.framework.tasks().size() == 2);
  CHECK(s.agent.discovered == std::vector<std::string>{t.id.value, "b"});
}

TEST_CASE("every message this agent sends about a task carries the hash of the task's id") {
  Single s("r1", caps({"Move"}));
  s.framework.receive(message(MessageType::kAuction, "r2", makeTask("a", 3, 4), 9.0));
  const Message* b = s.out.last(MessageType::kBid);
  REQUIRE(b != nullptr);
  CHECK(b->task_id_hash == detail::idHash("a"));
}

TEST_CASE("a committed agent neither bids on nor accepts another task when awards do not queue") {
  Single s;  // queue_awards off, the default
  s.framework.receive(award("r2", makeTask("u", 1, 0), 1.0));
  s.step();
  REQUIRE(s.framework.currentTask() == TaskId{"u"});
  const Task t = makeTask("t", 2, 0);
  s.framework.receive(message(MessageType::kAuction, "r3", t, 4.0, 1));
  CHECK(s.state("t") == TaskState::kOthersAuctioned);
  CHECK(s.out.count(MessageType::kBid, "t") == 0);
  s.framework.receive(award("r3", t, 4.0, 1));
  CHECK(s.state("t") == TaskState::kOthersAuctioned);
  CHECK(s.out.count(MessageType::kConfirm, "t") == 0);
  CHECK(s.out.count(MessageType::kConfirm, "u") == 1);
}

TEST_CASE("an award won with a bid made while idle is declined once the agent executes another") {
  Single s("r1", caps({"Move"}), {}, {.queue_awards = true});
  const Task t = makeTask("t", 2, 0);
  s.framework.receive(message(MessageType::kAuction, "r3", t, 4.0, 0));
  REQUIRE(s.out.count(MessageType::kBid, "t") == 1);  // bid while idle: 2 m from here
  s.framework.receive(award("r2", makeTask("u", 1, 0), 1.0));
  s.step();
  REQUIRE(s.framework.currentTask() == TaskId{"u"});
  s.framework.receive(award("r3", t, 2.0, 1));
  CHECK(s.state("t") == TaskState::kOthersAuctioned);
  CHECK(s.out.count(MessageType::kConfirm, "t") == 0);
  // A bid made while executing u is costed on that basis: its award queues behind u.
  const Task v = makeTask("v", 3, 0);
  s.framework.receive(message(MessageType::kAuction, "r3", v, 9.0, 1));
  REQUIRE(s.out.count(MessageType::kBid, "v") == 1);
  s.framework.receive(award("r3", v, 5.0, 1));
  CHECK(s.state("v") == TaskState::kAwarded);
  CHECK(s.out.count(MessageType::kConfirm, "v") == 1);
}
