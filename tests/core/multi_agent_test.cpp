// Several DEMiR-CF instances on an in-memory bus allocate and execute a set of tasks.
#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <memory>
#include <set>

#include "collbing/core/random.h"
#include "test_support.h"

using namespace collbing::core;
using namespace collbing::core::testing;

namespace {

/// A robot that executes a task by "travelling" to its location at 0.5 m per turn.
struct Robot : Agent, MessageOutput {
  std::string name;
  Vec2 at;
  const Clock* clock = nullptr;
  std::vector<Message>* outbox = nullptr;
  std::unique_ptr<DEMiRCF> framework;
  std::optional<Task> doing;
  Turn done_at = 0;
  bool failed = false;
  std::map<std::string, int>* completions = nullptr;

  void broadcast(Message m) override { outbox->push_back(std::move(m)); }
  void changeTask(const Task& t) override {
    doing = t;
    done_at = clock->now() + static_cast<Turn>(std::ceil(cost(t) / 0.5)) + 3;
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
  double cost(const Task& t) const {
    return distance(at,
                    Vec2{std::atof(t.params.at("x").c_str()), std::atof(t.params.at("y").c_str())});
  }
  void act() {
    if (failed || !doing || clock->now() < done_at) {
      return;
    }
    at = Vec2{std::atof(doing->params.at("x").c_str()), std::atof(doing->params.at("y").c_str())};
    const TaskId id = doing->id;
    doing.reset();
    ++(*completions)[id.value];
    framework->taskAchieved(id);
  }
};

struct Team {
  ManualClock clock;
  DistanceCost cost;
  std::vector<std::unique_ptr<Robot>> robots;
  std::vector<Message> in_flight, next;
  Rng rng;
  double loss;
  std::map<std::string, int> completions;
  std::map<std::string, int> overlap_turns;  // turns with two robots executing a task
  std::vector<Task> tasks;

  Team(int n, double loss_rate, std::uint64_t seed) : rng(seed), loss(loss_rate) {
    for (int i = 0; i < n; ++i) {
      auto r = std::make_unique<Robot>();
      r->name = "r" + std::to_string(i + 1);
      r->at = Vec2{2.0 * i, (i % 2) * 3.0};
      r->clock = &clock;
      r->outbox = &next;
      r->completions = &completions;
      // Robots 1 and 2 can also "lift"; the others only move.
      CapabilitySet c = i < 2 ? caps({"Move", "Lift"}) : caps({"Move"});
      r->framework = std::make_unique<DEMiRCF>(AgentId{r->name}, c, TimingConfig{},
                                               DEMiRCF::Dependencies{*r, *r, clock, cost});
      robots.push_back(std::move(r));
    }
    for (int k = 0; k < 8; ++k) {
      Task t = makeTask("t" + std::to_string(k), (k * 37 % 11) - 2.0, (k * 53 % 7) + 1.0,
                        k % 4 == 0 ? std::initializer_list<const char*>{"Move", "Lift"}
                                   : std::initializer_list<const char*>{"Move"});
      tasks.push_back(t);
      // Each task is introduced by one robot only; the others learn it from messages.
      robots[k % robots.size()]->framework->newTask(t);
    }
  }

  /// One turn: sense, deliver last turn's messages (with loss), decide, act.
  void turn() {
    ++clock.t;
    in_flight.swap(next);
    next.clear();
    for (auto& r : robots) {
      if (!r->failed) {
        r->framework->setLocation(r->at);
      }
    }
    for (const Message& m : in_flight) {
      for (auto& r : robots) {
        if (r->name == m.sender.value || r->failed || rng.chance(loss)) {
          continue;
        }
        r->framework->receive(m);
      }
    }
    for (auto& r : robots) {
      if (!r->failed) {
        r->framework->tick();
      }
    }
    std::map<std::string, int> executing;
    for (auto& r : robots) {
      r->act();
      if (r->doing && !r->failed) {
        ++executing[r->doing->id.value];
      }
    }
    for (const auto& [id, n] : executing) {
      if (n > 1) {
        ++overlap_turns[id];
      }
    }
  }

  void fail(std::size_t i) {
    robots[i]->failed = true;
    robots[i]->doing.reset();
    robots[i]->framework->agentFailed();
  }

  bool allDone() const {
    for (const auto& t : tasks) {
      if (completions.count(t.id.value) == 0) {
        return false;
      }
    }
    return true;
  }

  Turn run(Turn limit, std::function<void(Turn)> each = {}) {
    while (clock.t < limit && !allDone()) {
      if (each) {
        each(clock.t);
      }
      turn();
    }
    return clock.t;
  }

  int maxOverlap() const {
    int m = 0;
    for (const auto& [id, n] : overlap_turns) {
      m = std::max(m, n);
    }
    return m;
  }
};

}  // namespace

TEST_CASE("five agents achieve every task with no task executed twice at once") {
  Team team(5, 0.0, 1);
  const Turn end = team.run(2000);
  CHECK(team.allDone());
  CHECK(end < 400);
  CHECK(team.maxOverlap() == 0);
  for (const auto& [id, n] : team.completions) {
    CAPTURE(id);
    CHECK(n == 1);
  }
  // Every robot ends up knowing every task as achieved.
  for (int i = 0; i < 40; ++i) {
    team.turn();
  }
  for (auto& r : team.robots) {
    for (const auto& t : team.tasks) {
      CHECK(r->framework->taskState(t.id) == TaskState::kAchieved);
    }
  }
}

TEST_CASE("the team achieves every task with 30 percent of messages dropped") {
  for (std::uint64_t seed : {1, 2, 3}) {
    CAPTURE(seed);
    Team team(5, 0.3, seed);
    team.run(3000);
    CHECK(team.allDone());
    // Conflicts may happen under loss, but the consistency rules settle them quickly.
    CHECK(team.maxOverlap() <= 2 * TimingConfig{}.exec_msg_cycle + 2);
  }
}

TEST_CASE("the team achieves every task when one agent fails mid-run") {
  Team team(4, 0.0, 7);
  std::string dropped;
  team.run(3000, [&](Turn t) {
    if (t == 15) {
      REQUIRE(team.robots[0]->doing.has_value());  // r1 fails while it works on a task
      dropped = team.robots[0]->doing->id.value;
      team.fail(0);
    }
  });
  CHECK(team.allDone());
  CHECK(team.completions[dropped] == 1);  // another robot did it
  CHECK(team.robots[0]->framework->selfState() == SelfState::kFailed);
}

TEST_CASE("the team achieves every task with loss and a failure together") {
  Team team(5, 0.3, 11);
  team.run(4000, [&](Turn t) {
    if (t == 30) {
      team.fail(2);
    }
  });
  CHECK(team.allDone());
}

TEST_CASE("the same seed gives the same allocation twice") {
  auto trace = [](std::uint64_t seed) {
    Team team(5, 0.3, seed);
    team.run(3000);
    std::string s = std::to_string(team.clock.t);
    for (auto& r : team.robots) {
      s += "|" + std::to_string(r->framework->counters().sent);
    }
    return s;
  };
  CHECK(trace(5) == trace(5));
}
