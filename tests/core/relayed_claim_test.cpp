// Claims at a bounded radio range: three DEMiR-CF instances in a row on an in-memory bus that
// delivers a message only within 5 m of its sender. The executor E (x = 0) and the bystander B
// (x = 8) cannot hear each other; the witness W (x = 4) hears both. B knows E's claim only from
// W's relays (Warning executed-by E, rule C6).
#include <doctest/doctest.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "test_support.h"

using namespace collbing::core;
using namespace collbing::core::testing;

namespace {

constexpr double kRange = 5.0;

struct Sent {
  Turn at;
  Message m;
};

struct Node : Agent, MessageOutput {
  std::string name;
  Vec2 at;
  CapabilitySet capabilities;
  Turn duration = 0;  // turns a task takes once started
  const Clock* clock = nullptr;
  std::vector<Message>* outbox = nullptr;
  std::vector<Sent>* log = nullptr;
  std::unique_ptr<DEMiRCF> framework;
  std::optional<Task> doing;
  Turn done_at = 0;
  bool joined = false;
  bool failed = false;

  void broadcast(Message m) override {
    log->push_back({clock->now(), m});
    outbox->push_back(std::move(m));
  }
  void changeTask(const Task& t) override {
    doing = t;
    done_at = clock->now() + duration;
    framework->taskReadyForExec(t.id);
  }
  void cancelTaskExecution(const Task& t) override {
    if (doing && doing->id == t.id) {
      doing.reset();
    }
  }
  Turn estimateAchievementTime(const Task& t) override {
    return doing && doing->id == t.id ? done_at : clock->now() + 100;
  }
};

struct Row {
  ManualClock clock;
  DistanceCost cost;
  Task find = makeTask("Find", 0.0, 0.0, {"Search"});
  std::vector<std::unique_ptr<Node>> nodes;  // 0: E, 1: W, 2: B
  std::vector<Message> in_flight, next;
  std::vector<Sent> log;
  std::vector<std::string> completed_by;

  explicit Row(bool witness_can_search) {
    add("a-executor", 0.0, caps({"Search"}), 1000);
    add("b-witness", 4.0, witness_can_search ? caps({"Search"}) : caps({"Move"}), 20);
    add("c-bystander", 8.0, caps({"Search"}), 20);
  }
  void add(const std::string& name, double x, CapabilitySet c, Turn duration) {
    auto n = std::make_unique<Node>();
    n->name = name;
    n->at = Vec2{x, 0.0};
    n->capabilities = std::move(c);
    n->duration = duration;
    n->clock = &clock;
    n->outbox = &next;
    n->log = &log;
    nodes.push_back(std::move(n));
  }
  Node& e() { return *nodes[0]; }
  Node& w() { return *nodes[1]; }
  Node& b() { return *nodes[2]; }

  /// The node starts now, knowing the Find task as every robot does (a replicated model).
  void join(Node& n) {
    n.framework = std::make_unique<DEMiRCF>(AgentId{n.name}, n.capabilities, TimingConfig{},
                                            DEMiRCF::Dependencies{n, n, clock, cost});
    n.framework->newTask(find, TaskOrigin::kKnownToAll);
    n.joined = true;
  }
  void fail(Node& n) {
    n.failed = true;
    n.doing.reset();
    n.framework->agentFailed();
  }
  bool live(const Node& n) const { return n.joined && !n.failed; }
  Vec2 where(const AgentId& id) const {
    for (const auto& n : nodes) {
      if (n->name == id.value) {
        return n->at;
      }
    }
    return Vec2{};
  }

  void turn() {
    ++clock.t;
    in_flight.swap(next);
    next.clear();
    for (const Message& m : in_flight) {
      for (auto& n : nodes) {
        if (live(*n) && n->name != m.sender.value && distance(where(m.sender), n->at) <= kRange) {
          n->framework->receive(m);
        }
      }
    }
    for (auto& n : nodes) {
      if (live(*n)) {
        n->framework->setLocation(n->at);
        n->framework->tick();
      }
    }
    for (auto& n : nodes) {
      if (live(*n) && n->doing && clock.t >= n->done_at) {
        const TaskId id = n->doing->id;
        n->doing.reset();
        completed_by.push_back(n->name);
        n->framework->taskAchieved(id);
      }
    }
  }
  void runUntil(Turn end) {
    while (clock.t < end) {
      turn();
    }
  }
  /// Turns at which `who` sent an Auction for the Find task.
  std::vector<Turn> auctionsBy(const Node& who) const {
    std::vector<Turn> out;
    for (const auto& s : log) {
      if (s.m.type == MessageType::kAuction && s.m.sender.value == who.name) {
        out.push_back(s.at);
      }
    }
    return out;
  }
};

// The relayed-claim hold (docs/demircf.md): auctionTimeout + commsTimeout after the claim.
constexpr Turn kRelayHold = TimingConfig{}.auction_timeout + TimingConfig{}.comms_timeout;

}  // namespace

TEST_CASE(
    "a bystander that knows a claim only by relay does not re-auction it while the "
    "executor works out of its range") {
  Row row(/*witness_can_search=*/false);
  row.join(row.e());
  row.join(row.w());
  row.runUntil(40);
  REQUIRE(row.e().doing.has_value());  // E took the task in its own auction
  row.join(row.b());                   // B arrives and sees a free Find task
  row.runUntil(400);

  CHECK(row.e().doing.has_value());  // E has worked all along
  CHECK_FALSE(row.b().doing.has_value());
  CHECK(row.completed_by.empty());
  const std::vector<Turn> by_b = row.auctionsBy(row.b());
  // B auctions once on arrival; W answers with E's claim (C6), relayed to B. From then on B
  // holds the task back for kRelayHold turns after the relayed claim was made (the relay is
  // at most execMsgCycle + 2 turns old when it arrives), then probes once more, and W answers
  // again. The claim itself still ends commsTimeout turns after it was made (property P3).
  REQUIRE(!by_b.empty());
  CHECK(by_b.front() == 41);
  for (std::size_t i = 1; i < by_b.size(); ++i) {
    CAPTURE(i);
    CHECK(by_b[i] - by_b[i - 1] >= kRelayHold - TimingConfig{}.exec_msg_cycle - 2);
  }
  // Turns 41, 75, 110, ..., 390: one probe per hold, 11 in all (without the hold B auctioned
  // again each time the relayed claim timed out, a few turns after each relay: 37 auctions).
  CHECK(by_b.size() == 11);
  // W cannot search and the task is known to every robot: W never announces it.
  CHECK(row.auctionsBy(row.w()).empty());
  CHECK(row.b().framework->taskState(row.find.id) != TaskState::kSelfInexec);
}

TEST_CASE(
    "a dead executor's task is re-auctioned and done by a bystander that knew its claim "
    "only by relay, within the relayed-claim hold") {
  Row row(/*witness_can_search=*/false);
  row.join(row.e());
  row.join(row.w());
  row.runUntil(40);
  row.join(row.b());
  row.runUntil(200);
  REQUIRE(row.e().doing.has_value());
  const Turn died = row.clock.t;
  row.fail(row.e());
  // E's last claim was made at or before `died`; B's hold on it ends by died + kRelayHold, its
  // auction closes bidTimeout turns later (no other capable agent lives), and B's 20 turns of
  // work end the task.
  const Turn bound = died + kRelayHold + TimingConfig{}.bid_timeout + 20 + 2;
  row.runUntil(bound);
  REQUIRE(row.completed_by.size() == 1);
  CHECK(row.completed_by.front() == "c-bystander");
  std::vector<Turn> after;
  for (Turn t : row.auctionsBy(row.b())) {
    if (t > died) {
      after.push_back(t);
    }
  }
  REQUIRE(after.size() == 1);
  CHECK(after.front() <= died + kRelayHold + 1);
  CHECK(row.auctionsBy(row.w()).empty());
  for (int i = 0; i < TimingConfig{}.achieved_task_cycle + 2; ++i) {
    row.turn();
  }
  CHECK(row.w().framework->taskState(row.find.id) == TaskState::kAchieved);
}

TEST_CASE("a witness re-auctions a dead executor's task within commsTimeout and does it") {
  Row row(/*witness_can_search=*/true);
  row.join(row.e());
  row.join(row.w());
  row.runUntil(40);
  REQUIRE(row.e().doing.has_value());
  row.join(row.b());
  row.runUntil(200);
  const Turn died = row.clock.t;
  row.fail(row.e());
  row.runUntil(died + TimingConfig{}.comms_timeout + TimingConfig{}.bid_timeout + 20 + 3);
  std::vector<Turn> after;
  for (Turn t : row.auctionsBy(row.w())) {
    if (t > died) {
      after.push_back(t);
    }
  }
  REQUIRE(after.size() == 1);
  // W heard E directly: E's comms timeout (commsTimeout after its last message) frees the task.
  CHECK(after.front() <= died + TimingConfig{}.comms_timeout + 1);
  REQUIRE(row.completed_by.size() == 1);
  CHECK(row.completed_by.front() == "b-witness");  // cheaper than B (4 m against 8 m)
}
