// The Model Update module: what received messages do to this agent's models and outputs.
#include <doctest/doctest.h>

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
  Message award = message(MessageType::kAwardCoalLeader, "r2", t, 5.0);
  award.recipient = AgentId{"r1"};
  s.framework.receive(award);
  const Message* c = s.out.last(MessageType::kConfirm);
  REQUIRE(c != nullptr);
  CHECK(c->recipient == AgentId{"r2"});
  CHECK(c->task.id == t.id);
  CHECK(s.state("t") == TaskState::kAwarded);
}

TEST_CASE("an agent that already holds an awarded task declines another award") {
  Single s;
  s.agent.auto_ready = false;
  for (const char* id : {"t1", "t2", "t3"}) {
    Message award = message(MessageType::kAwardCoalLeader, "r2", makeTask(id, 1, 0), 1.0);
    award.recipient = AgentId{"r1"};
    s.framework.receive(award);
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
  Message award = message(MessageType::kAwardCoalLeader, "r2", t, 5.0);
  award.recipient = AgentId{"r1"};
  s.framework.receive(award);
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
  Message award = message(MessageType::kAwardCoalLeader, "r2", t, 5.0);
  award.recipient = AgentId{"r1"};
  s.framework.receive(award);
  s.step();
  s.framework.taskUnachievable(t.id);
  CHECK(s.out.count(MessageType::kCancelExec, "t") == 1);
  CHECK(s.state("t") == TaskState::kAvailable);
  s.step(30);
  CHECK(s.out.count(MessageType::kAuction, "t") == 0);
  s.framework.receive(message(MessageType::kAuction, "r3", t, 9.0));
  CHECK(s.out.count(MessageType::kBid, "t") == 0);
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
  Message award = message(MessageType::kAwardCoalLeader, "r2", t, 1.0);
  award.recipient = AgentId{"r1"};
  s.framework.receive(award);
  s.step();
  s.framework.taskAchieved(t.id, {makeTask("push", 2, 2)});
  const Message* a = s.out.last(MessageType::kAchievedTask);
  REQUIRE(a != nullptr);
  REQUIRE(a->created.size() == 1);
  CHECK(a->created[0].id == TaskId{"push"});
}
