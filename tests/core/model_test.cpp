// The Model module: the task FSM table, agent models, the model manager and this agent's model.
#include "model.h"

#include <doctest/doctest.h>

#include "test_support.h"

using namespace collbing::core;
using namespace collbing::core::detail;
using namespace collbing::core::testing;

namespace {

struct ModelHarness {
  ManualClock clock;
  RecordingOutput out;
  FakeAgent agent;
  DistanceCost cost;
  Context ctx{AgentId{"me"}, caps({"Move"}), TimingConfig{}, {agent, out, clock, cost}, {}};
  EventManager events;
  ModelManager models{ctx, events};
  int changes = 0;
  ModelHarness() {
    models.setChangeHook([this](const TaskModel&, TaskState) { ++changes; });
  }
  void runTo(Turn t) {
    for (; clock.t < t;) {
      ++clock.t;
      events.runDue(clock.t);
    }
  }
};

}  // namespace

TEST_CASE("the task state machine has exactly the documented transitions") {
  using S = TaskState;
  using E = TaskEvent;
  struct Row {
    S from;
    E event;
    S to;
  };
  const std::vector<Row> table = {
      {S::kAvailable, E::kSelectedForAuction, S::kSelfAuctioned},
      {S::kAvailable, E::kAuctionReceived, S::kOthersAuctioned},
      {S::kAvailable, E::kAwardedToSelf, S::kAwarded},
      {S::kAvailable, E::kExecutionReceived, S::kOthersInexec},
      {S::kAvailable, E::kAddedLocal, S::kSelfInexec},
      {S::kAvailable, E::kAchieved, S::kAchieved},
      {S::kAvailable, E::kCancelExecReceived, S::kAvailable},
      {S::kUncertain, E::kSelectedForAuction, S::kSelfAuctioned},
      {S::kUncertain, E::kAuctionReceived, S::kOthersAuctioned},
      {S::kUncertain, E::kAwardedToSelf, S::kAwarded},
      {S::kUncertain, E::kExecutionReceived, S::kOthersInexec},
      {S::kUncertain, E::kAddedLocal, S::kSelfInexec},
      {S::kUncertain, E::kAchieved, S::kAchieved},
      {S::kUncertain, E::kCancelExecReceived, S::kAvailable},
      {S::kSelfAuctioned, E::kAwardedToSelf, S::kAwarded},
      {S::kSelfAuctioned, E::kAwardedToOther, S::kOthersInexec},
      {S::kSelfAuctioned, E::kAuctionCanceled, S::kAvailable},
      {S::kSelfAuctioned, E::kSelfCanceled, S::kAvailable},
      {S::kSelfAuctioned, E::kAuctionReceived, S::kOthersAuctioned},
      {S::kSelfAuctioned, E::kExecutionReceived, S::kOthersInexec},
      {S::kSelfAuctioned, E::kAchieved, S::kAchieved},
      {S::kOthersAuctioned, E::kAuctionReceived, S::kOthersAuctioned},
      {S::kOthersAuctioned, E::kAwardedToSelf, S::kAwarded},
      {S::kOthersAuctioned, E::kExecutionReceived, S::kOthersInexec},
      {S::kOthersAuctioned, E::kAuctionTimeout, S::kUncertain},
      {S::kOthersAuctioned, E::kExecutorFailed, S::kUncertain},
      {S::kOthersAuctioned, E::kCancelExecReceived, S::kAvailable},
      {S::kOthersAuctioned, E::kAchieved, S::kAchieved},
      {S::kAwarded, E::kReadyForExec, S::kSelfInexec},
      {S::kAwarded, E::kAwardedToSelf, S::kAwarded},
      {S::kAwarded, E::kExecutionReceived, S::kOthersInexec},
      {S::kAwarded, E::kSelfCanceled, S::kAvailable},
      {S::kAwarded, E::kAchieved, S::kAchieved},
      {S::kSelfInexec, E::kAchieved, S::kAchieved},
      {S::kSelfInexec, E::kExecutionReceived, S::kOthersInexec},
      {S::kSelfInexec, E::kSelfCanceled, S::kAvailable},
      {S::kOthersInexec, E::kExecutionReceived, S::kOthersInexec},
      {S::kOthersInexec, E::kAuctionReceived, S::kOthersAuctioned},
      {S::kOthersInexec, E::kAwardedToSelf, S::kAwarded},
      {S::kOthersInexec, E::kExecutorFailed, S::kUncertain},
      {S::kOthersInexec, E::kExecutionSilent, S::kUncertain},
      {S::kOthersInexec, E::kCancelExecReceived, S::kAvailable},
      {S::kOthersInexec, E::kExecutorIdle, S::kAvailable},
      {S::kOthersInexec, E::kAchieved, S::kAchieved},
  };
  const std::vector<S> states = {S::kAvailable, S::kSelfAuctioned, S::kOthersAuctioned,
                                 S::kAwarded,   S::kSelfInexec,    S::kOthersInexec,
                                 S::kUncertain, S::kAchieved};
  const std::vector<E> events = {E::kSelectedForAuction, E::kAuctionReceived,   E::kAwardedToSelf,
                                 E::kAwardedToOther,     E::kAuctionCanceled,   E::kReadyForExec,
                                 E::kAddedLocal,         E::kExecutionReceived, E::kAchieved,
                                 E::kCancelExecReceived, E::kSelfCanceled,      E::kAuctionTimeout,
                                 E::kExecutorFailed,     E::kExecutionSilent,   E::kExecutorIdle};
  int checked = 0;
  for (S from : states) {
    for (E ev : events) {
      std::optional<S> expected;
      for (const auto& r : table) {
        if (r.from == from && r.event == ev) {
          expected = r.to;
        }
      }
      const std::string from_name(nameOf(from));
      CAPTURE(from_name);
      const std::string event_name(nameOf(ev));
      CAPTURE(event_name);
      CHECK(transition(from, ev) == expected);
      ++checked;
    }
  }
  CHECK(checked == 8 * 15);
}

TEST_CASE("an achieved task ignores every event") {
  for (int e = 0; e <= static_cast<int>(TaskEvent::kExecutorIdle); ++e) {
    CHECK_FALSE(transition(TaskState::kAchieved, static_cast<TaskEvent>(e)).has_value());
  }
}

TEST_CASE("every task state change notifies the task selector and an ignored event does not") {
  ModelHarness h;
  h.models.learn(makeTask("t", 1, 1), false);
  const int after_learn = h.changes;
  CHECK(after_learn == 1);
  CHECK(h.models.apply(TaskId{"t"}, TaskEvent::kAuctionReceived, AgentId{"r2"}, 3.0));
  CHECK(h.changes == 2);
  CHECK_FALSE(h.models.apply(TaskId{"t"}, TaskEvent::kReadyForExec));
  CHECK(h.changes == 2);
  CHECK(h.models.find(TaskId{"t"})->executor == AgentId{"r2"});
}

TEST_CASE("a task learned from a message is reported to the agent once") {
  ModelHarness h;
  h.models.learn(makeTask("t", 1, 1), true);
  h.models.learn(makeTask("t", 1, 1), true);
  h.models.learn(makeTask("u", 1, 1), false);
  CHECK(h.agent.discovered == std::vector<std::string>{"t"});
}

TEST_CASE("another agent's auction that yields no execution makes the task uncertain") {
  ModelHarness h;
  h.models.learn(makeTask("t", 1, 1), false);
  h.models.apply(TaskId{"t"}, TaskEvent::kAuctionReceived, AgentId{"r2"});
  h.runTo(24);
  CHECK(h.models.find(TaskId{"t"})->state == TaskState::kOthersAuctioned);
  h.runTo(25);
  CHECK(h.models.find(TaskId{"t"})->state == TaskState::kUncertain);
}

TEST_CASE("an agent model goes through idle, executing and failed") {
  ModelHarness h;
  Message loc = message(MessageType::kMyLocation, "r2", Task{});
  loc.sender_location = Vec2{3, 4};
  h.models.heard(loc);
  REQUIRE(h.models.agent(AgentId{"r2"}) != nullptr);
  CHECK(h.models.agent(AgentId{"r2"})->state == AgentState::kIdle);
  CHECK(h.models.agent(AgentId{"r2"})->location == Vec2{3, 4});
  h.models.learn(makeTask("t", 1, 1), false);
  h.models.heard(message(MessageType::kExecution, "r2", makeTask("t", 1, 1)));
  CHECK(h.models.agent(AgentId{"r2"})->state == AgentState::kExecuting);
  CHECK(h.models.agent(AgentId{"r2"})->task == TaskId{"t"});
  h.models.heard(message(MessageType::kAchievedTask, "r2", makeTask("t", 1, 1)));
  CHECK(h.models.agent(AgentId{"r2"})->state == AgentState::kIdle);
  h.runTo(10);
  CHECK(h.models.agent(AgentId{"r2"})->state == AgentState::kFailed);
  h.models.heard(loc);
  CHECK(h.models.agent(AgentId{"r2"})->state == AgentState::kIdle);
}

TEST_CASE("any message from an agent resets its communication timeout") {
  ModelHarness h;
  h.models.heard(message(MessageType::kMyLocation, "r2", Task{}));
  h.runTo(8);
  h.models.learn(makeTask("t", 1, 1), false);
  h.models.heard(message(MessageType::kBid, "r2", makeTask("t", 1, 1)));
  h.runTo(17);
  CHECK(h.models.alive(AgentId{"r2"}));
  h.runTo(18);
  CHECK_FALSE(h.models.alive(AgentId{"r2"}));
}

TEST_CASE("a silent executor leaves its tasks uncertain") {
  ModelHarness h;
  h.models.learn(makeTask("t", 1, 1), false);
  h.models.learn(makeTask("u", 1, 1), false);
  h.models.heard(message(MessageType::kExecution, "r2", makeTask("t", 1, 1)));
  h.models.apply(TaskId{"t"}, TaskEvent::kExecutionReceived, AgentId{"r2"}, 1.0);
  h.runTo(5);
  h.models.apply(TaskId{"u"}, TaskEvent::kExecutionReceived, AgentId{"r3"}, 1.0);
  h.runTo(10);
  CHECK(h.models.find(TaskId{"t"})->state == TaskState::kUncertain);
  CHECK(h.models.find(TaskId{"u"})->state == TaskState::kOthersInexec);
}

TEST_CASE("this agent broadcasts Execution for its task while executing and MyLocation when idle") {
  Single s;
  s.step(1);
  CHECK(s.out.count(MessageType::kMyLocation) == 1);
  CHECK(s.out.count(MessageType::kExecution) == 0);
  // Award a task to this agent directly; it executes it and reports it every execMsgCycle.
  const Task t = makeTask("t", 2, 0);
  s.framework.receive(award("r2", t, 2.0, s.clock.t));
  s.step(1);
  CHECK(s.agent.changed == std::vector<std::string>{"t"});
  CHECK(s.state("t") == TaskState::kSelfInexec);
  s.out.clear();
  s.step(10);
  CHECK(s.out.count(MessageType::kExecution, "t") == 2);
  CHECK(s.out.count(MessageType::kMyLocation) == 0);
  const Message* e = s.out.last(MessageType::kExecution);
  REQUIRE(e != nullptr);
  CHECK(e->cost == doctest::Approx(2.0));
  CHECK(e->estimated_achievement == e->sent_at + 100);
}

TEST_CASE("an execution message ends another agent's auction timeout") {
  ModelHarness h;
  h.models.learn(makeTask("t", 1, 1), false);
  h.models.apply(TaskId{"t"}, TaskEvent::kAuctionReceived, AgentId{"r2"});
  h.runTo(12);
  h.models.apply(TaskId{"t"}, TaskEvent::kExecutionReceived, AgentId{"r3"}, 1.0);
  CHECK_FALSE(h.events.isScheduled(EventType::kAuctionTimeout, "t"));
  CHECK(h.events.dueAt(EventType::kExecutionTimeout, "t") == 22);
  h.runTo(21);
  CHECK(h.models.find(TaskId{"t"})->state == TaskState::kOthersInexec);
  CHECK(h.models.find(TaskId{"t"})->executor == AgentId{"r3"});
}

TEST_CASE("a task leaving OthersInexec drops its execution timeout") {
  ModelHarness h;
  h.models.learn(makeTask("t", 1, 1), false);
  h.models.apply(TaskId{"t"}, TaskEvent::kExecutionReceived, AgentId{"r2"}, 1.0);
  REQUIRE(h.events.isScheduled(EventType::kExecutionTimeout, "t"));
  h.models.apply(TaskId{"t"}, TaskEvent::kAuctionReceived, AgentId{"r3"});
  CHECK_FALSE(h.events.isScheduled(EventType::kExecutionTimeout, "t"));
  CHECK(h.models.find(TaskId{"t"})->state == TaskState::kOthersAuctioned);
  h.runTo(24);
  CHECK(h.models.find(TaskId{"t"})->state == TaskState::kOthersAuctioned);
}

TEST_CASE("a failed auctioneer leaves its auction uncertain and its other tasks untouched") {
  ModelHarness h;
  h.models.learn(makeTask("a", 1, 1), false);
  h.models.learn(makeTask("b", 1, 1), false);
  h.models.heard(message(MessageType::kAuction, "r2", makeTask("a", 1, 1)));
  h.models.apply(TaskId{"a"}, TaskEvent::kAuctionReceived, AgentId{"r2"});
  h.models.apply(TaskId{"b"}, TaskEvent::kAuctionReceived, AgentId{"r3"});
  h.runTo(10);  // r2's comms timeout; r3 was never heard, so only its auction timeout runs
  CHECK(h.models.find(TaskId{"a"})->state == TaskState::kUncertain);
  CHECK(h.models.find(TaskId{"b"})->state == TaskState::kOthersAuctioned);
  CHECK(h.models.find(TaskId{"a"})->executor.empty());
}

TEST_CASE("a claim records when it was made and a newer claim by the same agent refreshes it") {
  ModelHarness h;
  h.models.learn(makeTask("t", 1, 1), false);
  h.models.apply(TaskId{"t"}, TaskEvent::kExecutionReceived, Claim{AgentId{"r2"}, 1.0, 3, 50});
  CHECK(h.models.find(TaskId{"t"})->claim_at == 3);
  CHECK(h.models.find(TaskId{"t"})->estimated_achievement == 50);
  h.models.apply(TaskId{"t"}, TaskEvent::kExecutionReceived, Claim{AgentId{"r2"}, 0.5, 8, 0});
  CHECK(h.models.find(TaskId{"t"})->claim_at == 8);
  CHECK(h.models.find(TaskId{"t"})->executor_cost == 0.5);
  CHECK(h.models.find(TaskId{"t"})->estimated_achievement == 50);  // no new estimate: kept
  // A new executor starts without the old one's estimate.
  h.models.apply(TaskId{"t"}, TaskEvent::kExecutionReceived, Claim{AgentId{"r3"}, 0.4, 9, 0});
  CHECK(h.models.find(TaskId{"t"})->estimated_achievement == 0);
}

namespace {

/// Three tasks every agent derives alike, given in this order (not id order).
std::vector<Task> commonTasks() {
  return {makeTask("c", 1, 0), makeTask("a", 2, 0), makeTask("b", 3, 0)};
}

std::vector<std::string> idsOf(const ModelManager& m) {
  std::vector<std::string> out;
  m.forEachTask([&](const TaskModel& t) { out.push_back(t.task.id.value); });
  return out;
}

}  // namespace

TEST_CASE("shared common tasks read as learned ones until an agent changes one") {
  const auto common = std::make_shared<const CommonTasks>(commonTasks());
  ModelHarness one;
  ModelHarness two;
  ModelHarness eager;
  REQUIRE(one.models.shareCommon(common));
  REQUIRE(two.models.shareCommon(common));
  for (const Task& t : commonTasks()) {
    eager.models.learn(t, false).known_to_all = true;
  }
  // Untouched: the snapshot's models, in id order, Available and known to all; nothing copied.
  CHECK(idsOf(one.models) == std::vector<std::string>{"a", "b", "c"});
  CHECK(idsOf(one.models) == idsOf(eager.models));
  CHECK(one.models.ownTaskCount() == 0);
  CHECK(one.models.taskCount() == 3);
  CHECK(one.changes == 3);  // the selector hears of every task, as learn() tells it
  const ModelManager& ro1 = one.models;
  const ModelManager& ro2 = two.models;
  REQUIRE(ro1.find(TaskId{"b"}) != nullptr);
  CHECK(ro1.find(TaskId{"b"}) == ro2.find(TaskId{"b"}));  // one shared model, not a copy each
  CHECK(ro1.find(TaskId{"b"})->known_to_all);
  CHECK(ro1.find(TaskId{"b"})->state == TaskState::kAvailable);

  // One agent's change is its own: it copies the model first; the other still reads the
  // snapshot's.
  CHECK(one.models.apply(TaskId{"b"}, TaskEvent::kSelectedForAuction));
  CHECK(eager.models.apply(TaskId{"b"}, TaskEvent::kSelectedForAuction));
  CHECK(one.models.ownTaskCount() == 1);
  CHECK(ro1.find(TaskId{"b"})->state == TaskState::kSelfAuctioned);
  CHECK(ro2.find(TaskId{"b"})->state == TaskState::kAvailable);
  CHECK(two.models.ownTaskCount() == 0);
  CHECK(one.models.inState(TaskState::kSelfAuctioned).size() == 1);
  CHECK(two.models.inState(TaskState::kSelfAuctioned).empty());
  // The copy is what eager learning gives: same state, executor and flags, same order.
  const TaskModel* mine = ro1.find(TaskId{"b"});
  const TaskModel* theirs = static_cast<const ModelManager&>(eager.models).find(TaskId{"b"});
  CHECK(mine->state == theirs->state);
  CHECK(mine->executor == theirs->executor);
  CHECK(mine->known_to_all == theirs->known_to_all);
  CHECK(mine->task.required == theirs->task.required);
  CHECK(idsOf(one.models) == idsOf(eager.models));
  CHECK(one.models.taskCount() == 3);

  // A task learned later merges into the id order.
  one.models.learn(makeTask("ab", 0, 0), false);
  CHECK(idsOf(one.models) == std::vector<std::string>{"a", "ab", "b", "c"});
  CHECK(idsOf(two.models) == std::vector<std::string>{"a", "b", "c"});
}

TEST_CASE("an agent that already knows one of the common tasks learns them one by one") {
  const auto common = std::make_shared<const CommonTasks>(commonTasks());
  ModelHarness h;
  h.models.learn(makeTask("a", 2, 0), true);
  CHECK_FALSE(h.models.shareCommon(common));
  ModelHarness twice;
  CHECK(twice.models.shareCommon(common));
  CHECK_FALSE(twice.models.shareCommon(std::make_shared<const CommonTasks>(commonTasks())));
}
