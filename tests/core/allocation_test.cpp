// The Allocation module: this agent's auctions, seen through the framework's messages.
#include <doctest/doctest.h>

#include "test_support.h"

using namespace collbing::core;
using namespace collbing::core::testing;

namespace {
Message bid(const std::string& from, const Task& t, double cost, Turn at) {
  Message m = message(MessageType::kBid, from, t, cost, at);
  m.recipient = AgentId{"r1"};
  return m;
}
}  // namespace

TEST_CASE("selecting a free task opens an auction that carries the auctioneer's own cost") {
  Single s;
  const Task t = makeTask("t", 3, 4);
  s.framework.newTask(t);
  s.step();
  CHECK(s.state("t") == TaskState::kSelfAuctioned);
  CHECK(s.framework.selfState() == SelfState::kAuctioning);
  const Message* a = s.out.last(MessageType::kAuction);
  REQUIRE(a != nullptr);
  CHECK(a->task.id == t.id);
  CHECK(a->cost == doctest::Approx(5.0));
  CHECK(a->sender == AgentId{"r1"});
  CHECK(s.framework.counters().auctions_started == 1);
}

TEST_CASE("with no cheaper bid the auctioneer awards the task to itself and executes it") {
  Single s;
  s.framework.newTask(makeTask("t", 3, 4));
  s.step();
  s.framework.receive(bid("r2", makeTask("t", 3, 4), 9.0, s.clock.t));
  s.step(9);
  CHECK(s.state("t") == TaskState::kSelfAuctioned);
  s.step(1);  // bidTimeout = 10 turns after opening
  CHECK(s.state("t") == TaskState::kSelfInexec);
  CHECK(s.agent.changed == std::vector<std::string>{"t"});
  CHECK(s.out.count(MessageType::kAwardCoalLeader) == 0);
}

TEST_CASE("the lowest bidder is awarded the task and its confirm completes the auction") {
  Single s;
  const Task t = makeTask("t", 3, 4);
  s.framework.newTask(t);
  s.step();
  s.framework.receive(bid("r3", t, 2.0, s.clock.t));
  s.framework.receive(bid("r2", t, 1.0, s.clock.t));
  s.step(10);
  const Message* award = s.out.last(MessageType::kAwardCoalLeader);
  REQUIRE(award != nullptr);
  CHECK(award->recipient == AgentId{"r2"});
  CHECK(award->cost == doctest::Approx(1.0));
  Message confirm = message(MessageType::kConfirm, "r2", t, 1.0, s.clock.t);
  confirm.recipient = AgentId{"r1"};
  s.framework.receive(confirm);
  CHECK(s.state("t") == TaskState::kOthersInexec);
  CHECK(s.framework.task(t.id)->executor == AgentId{"r2"});
  CHECK(s.framework.selfState() == SelfState::kIdle);
}

TEST_CASE("equal bids go to the lower agent id") {
  // r5 cannot execute the task itself (no capability), so only the two bids compete.
  Single s("r5", caps({"Other"}));
  const Task t = makeTask("t", 3, 4);
  s.framework.newTask(t);
  s.step();
  for (const char* who : {"r9", "r7"}) {
    Message b = message(MessageType::kBid, who, t, 5.0, s.clock.t);
    b.recipient = AgentId{"r5"};
    s.framework.receive(b);
  }
  s.step(10);
  REQUIRE(s.out.last(MessageType::kAwardCoalLeader) != nullptr);
  CHECK(s.out.last(MessageType::kAwardCoalLeader)->recipient == AgentId{"r7"});
}

TEST_CASE("an unconfirmed award is cancelled after the confirm timeout") {
  Single s;
  const Task t = makeTask("t", 3, 4);
  s.framework.newTask(t);
  s.step();
  s.framework.receive(bid("r2", t, 1.0, s.clock.t));
  s.step(10);
  REQUIRE(s.out.count(MessageType::kAwardCoalLeader) == 1);
  CHECK(s.state("t") == TaskState::kSelfAuctioned);
  s.step(4);
  CHECK(s.state("t") == TaskState::kSelfAuctioned);
  s.step(1);
  // The auction is cancelled; the task is free again and this agent re-auctions it.
  CHECK(s.framework.counters().auctions_canceled == 1);
  CHECK(s.framework.counters().auctions_started == 2);
  CHECK(s.state("t") == TaskState::kSelfAuctioned);
}

TEST_CASE("a bid that arrives after bidding closed is ignored") {
  Single s;
  const Task t = makeTask("t", 3, 4);
  s.framework.newTask(t);
  s.step();
  s.framework.receive(bid("r2", t, 1.0, s.clock.t));
  s.step(10);
  s.framework.receive(bid("r3", t, 0.5, s.clock.t));
  s.step(1);
  CHECK(s.out.count(MessageType::kAwardCoalLeader) == 1);
  CHECK(s.out.last(MessageType::kAwardCoalLeader)->recipient == AgentId{"r2"});
}

TEST_CASE("news that the task is achieved cancels the auction") {
  Single s;
  const Task t = makeTask("t", 3, 4);
  s.framework.newTask(t);
  s.step();
  s.framework.receive(message(MessageType::kAchievedTask, "r2", t, 0.0, s.clock.t));
  CHECK(s.state("t") == TaskState::kAchieved);
  s.step(20);
  CHECK(s.out.count(MessageType::kAwardCoalLeader) == 0);
  CHECK(s.agent.changed.empty());
  CHECK(s.agent.achieved_by_other == std::vector<std::string>{"t"});
}

TEST_CASE("a task found here that this agent cannot execute is announced by an auction") {
  Single s("r5", caps({"Other"}));
  s.framework.newTask(makeTask("t", 3, 4), TaskOrigin::kFoundHere);
  s.step();
  const Message* a = s.out.last(MessageType::kAuction);
  REQUIRE(a != nullptr);
  CHECK(a->task.id == TaskId{"t"});
}

TEST_CASE("a task known to all agents is never announced, only auctioned when selected") {
  Single s("r5", caps({"Other"}));
  s.framework.newTask(makeTask("t", 3, 4), TaskOrigin::kKnownToAll);
  s.step(60);
  CHECK(s.out.count(MessageType::kAuction) == 0);
  CHECK(s.state("t") == TaskState::kAvailable);
  // An agent that can execute it selects it and auctions it as usual.
  Single capable;
  capable.framework.newTask(makeTask("t", 3, 4), TaskOrigin::kKnownToAll);
  capable.step();
  CHECK(capable.state("t") == TaskState::kSelfAuctioned);
  CHECK(capable.out.count(MessageType::kAuction) == 1);
}

TEST_CASE("an announcement nobody bids on ends with a CancelExec") {
  Single s("r1", caps({"Other"}));
  s.framework.newTask(makeTask("t", 3, 4));
  s.step();
  REQUIRE(s.out.count(MessageType::kAuction, "t") == 1);
  s.step(9);
  CHECK(s.out.count(MessageType::kCancelExec, "t") == 0);
  s.step();  // bidTimeout
  CHECK(s.out.count(MessageType::kCancelExec, "t") == 1);
  CHECK(s.state("t") == TaskState::kAvailable);
}

TEST_CASE("an auction whose winner does not confirm ends with a CancelExec") {
  Single s;
  const Task t = makeTask("t", 3, 4);
  s.framework.newTask(t);
  s.step();
  s.framework.receive(bid("r2", t, 1.0, s.clock.t));
  s.step(10);
  REQUIRE(s.out.count(MessageType::kAwardCoalLeader, "t") == 1);
  CHECK(s.out.count(MessageType::kCancelExec, "t") == 0);
  s.step(5);  // confirmTimeout
  CHECK(s.out.count(MessageType::kCancelExec, "t") == 1);
}

TEST_CASE("an auction given up to a competing auctioneer or an executor ends with a CancelExec") {
  Single s;
  const Task t = makeTask("t", 3, 4);
  s.framework.newTask(t);
  s.step();
  s.framework.receive(message(MessageType::kExecution, "r2", t, 1.0, s.clock.t));  // C3
  CHECK(s.out.count(MessageType::kCancelExec, "t") == 1);

  Single c4("r3");
  c4.framework.newTask(t);
  c4.step();
  Message a = message(MessageType::kAuction, "r2", t, 9.0, c4.clock.t);
  a.known_agents = 1;  // equal counts: the lower id r2 wins C4
  c4.framework.receive(a);
  CHECK(c4.state("t") == TaskState::kOthersAuctioned);
  CHECK(c4.out.count(MessageType::kCancelExec, "t") == 1);
}

TEST_CASE("a bystander frees a task at once when its auctioneer ends the auction without winner") {
  Single s("r1", caps({"Other"}));
  const Task t = makeTask("t", 3, 4);
  s.framework.receive(message(MessageType::kAuction, "r2", t, 0.0, 0));
  s.step(9);
  CHECK(s.state("t") == TaskState::kOthersAuctioned);
  s.framework.receive(message(MessageType::kCancelExec, "r2", t, 0.0, 10));
  CHECK(s.state("t") == TaskState::kAvailable);
}

TEST_CASE("an auctioneer that holds a queued award does not award its own auction to itself") {
  Single s("r1", caps({"Move"}), {}, {.queue_awards = true});
  s.agent.auto_ready = false;
  const Task t = makeTask("t", 3, 4);
  s.framework.newTask(t, TaskOrigin::kKnownToAll);  // never announced
  s.step();                                         // turn 1: DPTSS auctions t with its own bid
  REQUIRE(s.state("t") == TaskState::kSelfAuctioned);
  for (const char* id : {"u", "v"}) {
    Message award = message(MessageType::kAwardCoalLeader, "r2", makeTask(id, 1, 0), 1.0);
    award.recipient = AgentId{"r1"};
    s.framework.receive(award);
    s.step();  // u goes to execution; v waits as the one queued award
  }
  REQUIRE(s.framework.currentTask() == TaskId{"u"});
  REQUIRE(s.state("v") == TaskState::kAwarded);
  s.step(10);  // bidding for t ends
  CHECK(s.state("t") == TaskState::kAvailable);
  CHECK(s.out.count(MessageType::kCancelExec, "t") == 1);
}

TEST_CASE("a task under this agent's own auction that it cannot do ends the auction") {
  Single s;
  const Task t = makeTask("t", 3, 4);
  s.framework.newTask(t);
  s.step();
  REQUIRE(s.state("t") == TaskState::kSelfAuctioned);
  s.framework.taskUnachievable(t.id);
  CHECK(s.state("t") == TaskState::kAvailable);
  CHECK(s.out.count(MessageType::kCancelExec, "t") == 1);
  s.step(20);  // the bidding deadline passes without an award
  CHECK(s.state("t") == TaskState::kAvailable);
  CHECK(s.agent.changed.empty());
  CHECK(s.framework.selfState() == SelfState::kIdle);
}
