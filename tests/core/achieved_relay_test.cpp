// The bucket brigade's two relays (TimingConfig::achieved_relay): the seed's one AchievedTask
// message per achieved task, and the batched one message a cycle listing them all, which a
// receiver applies entry by entry as the single messages.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "id_index.h"
#include "test_support.h"

using namespace collbing::core;
using namespace collbing::core::testing;

namespace {

TimingConfig relay(AchievedRelay r) {
  TimingConfig t;
  t.achieved_relay = r;
  return t;
}

/// The task ids of an AchievedTask message: its task, or a batch's entries in order.
std::vector<std::string> idsOf(const Message& m) {
  std::vector<std::string> ids;
  if (m.achieved.empty()) {
    ids.push_back(m.task.id.value);
  }
  for (const AchievedEntry& e : m.achieved) {
    ids.push_back(e.task.id.value);
  }
  return ids;
}

/// Every task id of every AchievedTask message `out` sent, in order.
std::vector<std::string> achievedIds(const RecordingOutput& out) {
  std::vector<std::string> ids;
  for (const Message& m : out.sent) {
    if (m.type == MessageType::kAchievedTask) {
      for (std::string& id : idsOf(m)) {
        ids.push_back(std::move(id));
      }
    }
  }
  return ids;
}

/// r1, which cannot execute them, heard r2 achieve "b", "a" (which created "push") and "c".
void hearAchievements(Single& s) {
  s.framework.receive(message(MessageType::kAchievedTask, "r2", makeTask("b", 1, 1)));
  Message a = message(MessageType::kAchievedTask, "r2", makeTask("a", 2, 2));
  a.created = {makeTask("push", 3, 3)};
  s.framework.receive(a);
  s.framework.receive(message(MessageType::kAchievedTask, "r2", makeTask("c", 4, 4)));
}

/// The type and task of every message sent, as text, for comparing two agents' outputs.
std::vector<std::string> sentText(const RecordingOutput& out) {
  std::vector<std::string> lines;
  for (const Message& m : out.sent) {
    lines.push_back(std::string(nameOf(m.type)) + " " + m.task.id.value + " " + m.recipient.value);
  }
  return lines;
}

/// `s`'s model of agent `id`'s state.
AgentState agentState(const Single& s, const std::string& id) {
  for (const auto& a : s.framework.agents()) {
    if (a.id == AgentId{id}) {
      return a.state;
    }
  }
  FAIL("unknown agent " << id);
  return AgentState::kFailed;
}

}  // namespace

TEST_CASE("the seed's relay is the default") {
  CHECK(TimingConfig{}.achieved_relay == AchievedRelay::kEach);
  CHECK(nameOf(AchievedRelay::kEach) == "each");
  CHECK(nameOf(AchievedRelay::kBatched) == "batched");
}

TEST_CASE("the batched relay sends one AchievedTask a cycle listing the seed's messages' tasks") {
  Single each("r1", caps({"Other"}), relay(AchievedRelay::kEach));
  Single batched("r1", caps({"Other"}), relay(AchievedRelay::kBatched));
  hearAchievements(each);
  hearAchievements(batched);
  batched.step(14);
  CHECK(batched.out.count(MessageType::kAchievedTask) == 0);
  each.step(15);
  batched.step(1);
  CHECK(each.out.count(MessageType::kAchievedTask) == 3);
  REQUIRE(batched.out.count(MessageType::kAchievedTask) == 1);
  const Message* m = batched.out.last(MessageType::kAchievedTask);
  CHECK(m->task.id.empty());
  CHECK(m->created.empty());
  CHECK(m->sender == AgentId{"r1"});
  CHECK(m->sent_at == 15);
  // The same tasks in the same order as the seed's three messages.
  CHECK(idsOf(*m) == achievedIds(each.out));
  CHECK(idsOf(*m).size() == 3);
  for (const AchievedEntry& e : m->achieved) {
    CHECK(e.task_id_hash == collbing::core::detail::idHash(e.task.id.value));
    if (e.task.id == TaskId{"a"}) {
      REQUIRE(e.created.size() == 1);
      CHECK(e.created[0].id == TaskId{"push"});
    } else {
      CHECK(e.created.empty());
    }
  }
  each.step(15);
  batched.step(15);
  CHECK(each.out.count(MessageType::kAchievedTask) == 6);
  CHECK(batched.out.count(MessageType::kAchievedTask) == 2);
}

TEST_CASE("the batched relay sends nothing while this agent knows no achieved task") {
  Single s("r1", caps({"Other"}), relay(AchievedRelay::kBatched));
  s.framework.receive(message(MessageType::kExecution, "r2", makeTask("t", 1, 1), 1.0));
  s.step(45);
  CHECK(s.out.count(MessageType::kAchievedTask) == 0);
}

TEST_CASE("an agent's own achievement is still one AchievedTask about that task") {
  Single s("r1", caps({"Move"}), relay(AchievedRelay::kBatched));
  const Task t = makeTask("find", 1, 1);
  s.framework.receive(award("r2", t, 1.0));
  s.step();
  s.framework.taskAchieved(t.id, {makeTask("push", 2, 2)});
  REQUIRE(s.out.count(MessageType::kAchievedTask) == 1);
  const Message* a = s.out.last(MessageType::kAchievedTask);
  CHECK(a->task.id == TaskId{"find"});
  CHECK(a->achieved.empty());
  REQUIRE(a->created.size() == 1);
  CHECK(a->created[0].id == TaskId{"push"});
}

TEST_CASE("a robot that lost the achiever's own message learns the task from a batched relay") {
  // r2 executes "find" and achieves it (creating "push"); its AchievedTask reaches r1 but not
  // r3, which still holds r2's Execution. r1's next batched relay tells r3.
  Single r1("r1", caps({"Other"}), relay(AchievedRelay::kBatched));
  Single r3("r3", caps({"Other"}), relay(AchievedRelay::kBatched));
  const Task find = makeTask("find", 1, 1);
  r3.framework.receive(message(MessageType::kExecution, "r2", find, 1.0));
  REQUIRE(r3.state("find") == TaskState::kOthersInexec);
  Message achieved = message(MessageType::kAchievedTask, "r2", find);
  achieved.created = {makeTask("push", 2, 2)};
  r1.framework.receive(achieved);
  r1.step(15);
  r3.step(15);
  const Message* batch = r1.out.last(MessageType::kAchievedTask);
  REQUIRE(batch != nullptr);
  REQUIRE(batch->achieved.size() == 1);
  CHECK(r3.agent.achieved_by_other.empty());
  r3.framework.receive(*batch);
  CHECK(r3.state("find") == TaskState::kAchieved);
  CHECK(r3.state("push") == TaskState::kAvailable);
  CHECK(r3.agent.achieved_by_other == std::vector<std::string>{"find"});
  CHECK(r3.agent.discovered == std::vector<std::string>{"find", "push"});
  // r3 relays it in turn, with what it created.
  r3.step(15);
  const Message* relayed = r3.out.last(MessageType::kAchievedTask);
  REQUIRE(relayed != nullptr);
  REQUIRE(relayed->achieved.size() == 1);
  CHECK(relayed->achieved[0].task.id == TaskId{"find"});
  REQUIRE(relayed->achieved[0].created.size() == 1);
  CHECK(relayed->achieved[0].created[0].id == TaskId{"push"});
}

TEST_CASE("a batched relay does to its receiver what the seed's single relays of its tasks do") {
  // Two identical receivers: each executes "t" (awarded by r2) and holds r3 as executing "u".
  // One hears r3 relay "u", "t" and "v" (which created "w") one message each, the other one
  // batch with the same entries.
  Single singles("r1", caps({"Move"}));
  Single batched("r1", caps({"Move"}));
  Message batch = message(MessageType::kAchievedTask, "r3", Task{});
  std::vector<Message> each;
  for (const char* id : {"u", "t", "v"}) {
    Message m = message(MessageType::kAchievedTask, "r3", makeTask(id, 3, 4));
    if (std::string(id) == "v") {
      m.created = {makeTask("w", 5, 5)};
    }
    batch.achieved.push_back({m.task, collbing::core::detail::idHash(id), m.created});
    each.push_back(m);
  }
  for (Single* s : {&singles, &batched}) {
    Message award = message(MessageType::kAwardCoalLeader, "r2", makeTask("t", 3, 4), 5.0);
    award.recipient = AgentId{"r1"};
    s->framework.receive(award);
    s->framework.receive(message(MessageType::kExecution, "r3", makeTask("u", 3, 4), 2.0));
    s->step();
    REQUIRE(s->state("t") == TaskState::kSelfInexec);
    REQUIRE(agentState(*s, "r3") == AgentState::kExecuting);
    s->out.clear();
  }
  for (const Message& m : each) {
    singles.framework.receive(m);
  }
  batched.framework.receive(batch);
  CHECK(batched.agent.canceled == std::vector<std::string>{"t"});
  CHECK(batched.agent.achieved_by_other == std::vector<std::string>{"u", "t", "v"});
  CHECK(batched.out.count(MessageType::kCancelExec, "t") == 1);
  CHECK(batched.state("w") == TaskState::kAvailable);
  CHECK(agentState(batched, "r3") == AgentState::kIdle);  // r3's "u" is achieved
  CHECK(batched.agent.canceled == singles.agent.canceled);
  CHECK(batched.agent.achieved_by_other == singles.agent.achieved_by_other);
  CHECK(batched.agent.discovered == singles.agent.discovered);
  CHECK(sentText(batched.out) == sentText(singles.out));
  for (const char* id : {"t", "u", "v", "w"}) {
    CHECK(batched.state(id) == singles.state(id));
  }
  CHECK(agentState(singles, "r3") == AgentState::kIdle);
  CHECK(agentState(batched, "r2") == agentState(singles, "r2"));
  CHECK(batched.framework.currentTask() == singles.framework.currentTask());
  // Afterwards both relay the same tasks: the seed's agent one message each, this one batched.
  singles.out.clear();
  batched.out.clear();
  singles.step(15);
  batched.step(15);
  CHECK(achievedIds(singles.out) == achievedIds(batched.out));
}
