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
    Message award = message(MessageType::kAwardCoalLeader, "r9", t, 5.0, 0);
    award.recipient = AgentId{"r1"};
    framework.receive(award);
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

TEST_CASE("a cancellation moves an uncertain task to available") {
  Single s("r1", caps({"Other"}));  // cannot execute t, so it never selects it
  const Task t = makeTask("t", 1, 1);
  s.framework.receive(message(MessageType::kExecution, "r2", t, 1.0));
  s.step(10);  // r2 silent for commsTimeout
  CHECK(s.state("t") == TaskState::kUncertain);
  s.framework.receive(message(MessageType::kCancelExec, "r3", t));
  CHECK(s.state("t") == TaskState::kAvailable);
}
