// CBBA on an in-memory bus: bundles, the conflict-resolution table, the paper's convergence
// bound, loss, new and held-back tasks, failures, committed tasks.
#include "collbing/core/cbba.h"

#include <doctest/doctest.h>

#include <map>
#include <memory>
#include <set>

#include "collbing/core/random.h"
#include "test_support.h"

using namespace collbing::core;
using collbing::core::testing::DistanceCost;
using collbing::core::testing::makeTask;
using collbing::core::testing::ManualClock;

namespace {

struct Member : Cbba::Listener {
  std::set<std::string> held;  // tasks that may not be bid on yet
  std::vector<std::string> learned, achieved_elsewhere;
  bool mayBid(const Task& t) override { return held.count(t.id.value) == 0; }
  void taskLearned(const Task& t) override { learned.push_back(t.id.value); }
  void taskAchievedElsewhere(const Task& t) override { achieved_elsewhere.push_back(t.id.value); }
};

/// Agents a1..aN on a bus: a message sent in one round is delivered at the start of the next
/// to the sender's neighbours, each copy lost with probability `loss`.
struct Team {
  ManualClock clock;
  DistanceCost costs;
  std::vector<std::unique_ptr<Member>> members;
  std::vector<std::unique_ptr<Cbba>> agents;
  std::vector<std::pair<std::size_t, CbbaMessage>> outbox;
  std::vector<std::set<std::size_t>> neighbours;
  std::set<std::size_t> down;
  double loss = 0.0;
  Rng rng{7};
  int rounds = 0;

  Team(std::vector<Vec2> at, CbbaConfig config) {
    for (std::size_t i = 0; i < at.size(); ++i) {
      members.push_back(std::make_unique<Member>());
      agents.push_back(std::make_unique<Cbba>(
          AgentId{"a" + std::to_string(i + 1)}, testing::caps({"Move"}), config,
          Cbba::Dependencies{*members.back(), clock, costs,
                             [this, i](CbbaMessage m) { outbox.emplace_back(i, std::move(m)); }}));
      agents.back()->setLocation(at[i]);
    }
    connectAll();
  }
  void connectAll() {
    neighbours.assign(agents.size(), {});
    for (std::size_t i = 0; i < agents.size(); ++i) {
      for (std::size_t j = 0; j < agents.size(); ++j) {
        if (i != j) {
          neighbours[i].insert(j);
        }
      }
    }
  }
  void line() {
    neighbours.assign(agents.size(), {});
    for (std::size_t i = 0; i + 1 < agents.size(); ++i) {
      neighbours[i].insert(i + 1);
      neighbours[i + 1].insert(i);
    }
  }
  void addToAll(const Task& t) {
    for (auto& a : agents) {
      a->addTask(t);
    }
  }
  /// One round: last round's messages arrive, then every live agent ticks.
  void round() {
    ++clock.t;
    ++rounds;
    auto mail = std::move(outbox);
    outbox.clear();
    for (const auto& [from, m] : mail) {
      for (std::size_t to : neighbours[from]) {
        if (down.count(to) != 0 || (loss > 0.0 && rng.uniform(0.0, 1.0) < loss)) {
          continue;
        }
        agents[to]->receive(m);
      }
    }
    for (std::size_t i = 0; i < agents.size(); ++i) {
      if (down.count(i) == 0) {
        agents[i]->tick();
      }
    }
  }
  /// Every live agent believes the same winner for every task, each winner holds the task in
  /// its bundle, and no task is in two bundles.
  bool agreed(const std::vector<Task>& tasks) const {
    std::map<std::string, int> holders;
    for (std::size_t i = 0; i < agents.size(); ++i) {
      if (down.count(i) != 0) {
        continue;
      }
      for (const auto& id : agents[i]->bundle()) {
        ++holders[id.value];
      }
    }
    for (const Task& t : tasks) {
      std::optional<AgentId> z;
      for (std::size_t i = 0; i < agents.size(); ++i) {
        if (down.count(i) != 0) {
          continue;
        }
        const AgentId w = agents[i]->winner(t.id);
        if (z && *z != w) {
          return false;
        }
        z = w;
      }
      if (holders[t.id.value] > 1) {
        return false;
      }
      if (z && !z->empty()) {
        const auto& b = agents[std::stoul(z->value.substr(1)) - 1]->bundle();
        if (std::find(b.begin(), b.end(), t.id) == b.end()) {
          return false;
        }
      }
    }
    return true;
  }
  /// task -> winner as agent a1 believes it.
  std::map<std::string, std::string> assignment(const std::vector<Task>& tasks) const {
    std::map<std::string, std::string> out;
    for (const Task& t : tasks) {
      out[t.id.value] = agents[0]->winner(t.id).value;
    }
    return out;
  }
  /// Rounds until agreed() holds and keeps holding for `hold` more rounds; -1 past `limit`.
  int settle(const std::vector<Task>& tasks, int limit, int hold = 10) {
    for (int r = 1; r <= limit; ++r) {
      round();
      if (agreed(tasks)) {
        const int at = r;
        bool stays = true;
        for (int k = 0; k < hold && stays; ++k) {
          round();
          stays = agreed(tasks);
        }
        if (stays) {
          return at;
        }
        r += hold;
      }
    }
    return -1;
  }
};

/// The sequential greedy assignment (the paper's SGA) for scores that do not depend on the
/// bundle: repeatedly the (agent, task) pair of highest score among agents with room.
std::map<std::string, std::string> greedy(const std::vector<Vec2>& at,
                                          const std::vector<Task>& tasks, CbbaConfig config) {
  DistanceCost costs;
  std::map<std::string, std::string> out;
  std::vector<int> load(at.size(), 0);
  for (const Task& t : tasks) {
    out[t.id.value] = "";
  }
  while (true) {
    double best = -1.0;
    std::size_t bi = 0;
    const Task* bt = nullptr;
    for (std::size_t i = 0; i < at.size(); ++i) {
      if (load[i] >= config.bundle_size) {
        continue;
      }
      for (const Task& t : tasks) {
        if (!out[t.id.value].empty()) {
          continue;
        }
        CostContext c;
        c.location = at[i];
        const double s = config.reward * std::pow(config.discount, costs.getCost(t, c));
        if (s > best) {
          best = s;
          bi = i;
          bt = &t;
        }
      }
    }
    if (bt == nullptr) {
      return out;
    }
    out[bt->id.value] = "a" + std::to_string(bi + 1);
    ++load[bi];
  }
}

std::vector<Task> tasksAt(const std::vector<Vec2>& at) {
  std::vector<Task> out;
  for (std::size_t j = 0; j < at.size(); ++j) {
    out.push_back(makeTask("t" + std::to_string(j + 1), at[j].x, at[j].y));
  }
  return out;
}

const std::vector<Vec2> kAgents = {{0.0, 0.0}, {10.0, 0.0}, {0.0, 10.0}, {10.0, 10.0}};
const std::vector<Vec2> kTaskSpots = {{1.0, 2.0}, {9.0, 1.5}, {2.5, 8.0}, {8.5, 9.0},
                                      {5.0, 4.0}, {4.0, 6.5}, {7.0, 3.0}};

CbbaConfig everyRound() {
  CbbaConfig c;
  c.bundle_size = 2;
  c.heartbeat = 1;  // the paper's synchronous iterations: every agent sends every round
  c.silence = 1000;
  return c;
}

}  // namespace

TEST_CASE("a lone agent bundles its best tasks in order of marginal score, up to bundle_size") {
  const CbbaConfig config = everyRound();
  Team team({{0.0, 0.0}}, config);
  const auto tasks = tasksAt({{3.0, 0.0}, {1.0, 0.0}, {2.0, 0.0}});
  team.addToAll(tasks[0]);
  team.addToAll(tasks[1]);
  team.addToAll(tasks[2]);
  team.round();
  const auto& a = *team.agents[0];
  REQUIRE(a.bundle().size() == 2);
  CHECK(a.bundle()[0].value == "t2");
  CHECK(a.bundle()[1].value == "t3");
  CHECK(a.bid(TaskId{"t2"}) == doctest::Approx(100.0 * std::pow(0.95, 1.0)));
  CHECK(a.winner(TaskId{"t1"}).empty());
  CHECK(a.head()->value == "t2");
}

TEST_CASE("without loss a static task set is conflict-free within min(Nt, Lt*Nu) * D rounds") {
  // The paper's Theorem 1: with a DMG score, a synchronous CBBA converges within
  // min(N_t, L_t * N_u) * D iterations (D: the network's diameter), to the sequential greedy
  // assignment. Here N_t = 7, L_t = 2, N_u = 4: 7 * D rounds.
  const CbbaConfig config = everyRound();
  const auto tasks = tasksAt(kTaskSpots);
  const auto expected = greedy(kAgents, tasks, config);
  for (const bool line : {false, true}) {
    CAPTURE(line);
    Team team(kAgents, config);
    if (line) {
      team.line();
    }
    for (const Task& t : tasks) {
      team.addToAll(t);
    }
    const int diameter = line ? 3 : 1;
    // +1: the first round only builds bundles (nothing has been sent yet).
    const int bound = 7 * diameter + 1;
    const int settled = team.settle(tasks, bound);
    MESSAGE("diameter ", diameter, ": settled after ", settled, " rounds (bound ", bound, ")");
    CHECK(settled >= 1);
    CHECK(settled <= bound);
    CHECK(team.assignment(tasks) == expected);
    // Every agent holds bundle_size tasks but one (7 tasks for 8 places).
    int held = 0;
    for (const auto& a : team.agents) {
      held += static_cast<int>(a->bundle().size());
    }
    CHECK(held == 7);
  }
}

TEST_CASE("random instances on a line converge within the bound to the greedy assignment") {
  // 6 agents, 15 tasks, bundles of 3, a line (D = 5): min(15, 18) * 5 = 75 rounds, plus the
  // first. Twenty seeded instances; each settles to the sequential greedy assignment.
  CbbaConfig config = everyRound();
  config.bundle_size = 3;
  int worst = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    CAPTURE(seed);
    Rng rng(seed);
    std::vector<Vec2> agents, spots;
    for (int i = 0; i < 6; ++i) {
      agents.push_back({rng.uniform(0.0, 20.0), rng.uniform(0.0, 20.0)});
    }
    for (int j = 0; j < 15; ++j) {
      spots.push_back({rng.uniform(0.0, 20.0), rng.uniform(0.0, 20.0)});
    }
    const auto tasks = tasksAt(spots);
    Team team(agents, config);
    team.line();
    for (const Task& t : tasks) {
      team.addToAll(t);
    }
    const int settled = team.settle(tasks, 76);
    CHECK(settled >= 1);
    CHECK(team.assignment(tasks) == greedy(agents, tasks, config));
    worst = std::max(worst, settled);
  }
  MESSAGE("slowest of 20 random instances: ", worst, " rounds (bound 76)");
}

TEST_CASE("under 30% loss the same assignment is reached once the table settles") {
  const CbbaConfig config = everyRound();
  const auto tasks = tasksAt(kTaskSpots);
  Team team(kAgents, config);
  team.line();
  team.loss = 0.3;
  for (const Task& t : tasks) {
    team.addToAll(t);
  }
  const int settled = team.settle(tasks, 300, 20);
  MESSAGE("30% loss, line of 4: settled after ", settled, " rounds");
  CHECK(settled > 0);
  CHECK(team.assignment(tasks) == greedy(kAgents, tasks, config));
}

TEST_CASE("a task found by one agent is learned by the others through its messages") {
  const CbbaConfig config = everyRound();
  Team team(kAgents, config);
  team.line();
  const auto tasks = tasksAt({{9.5, 9.5}});
  team.agents[0]->addTask(tasks[0]);  // a1 found it; a4, three hops away, is nearest
  const int settled = team.settle(tasks, 20);
  CHECK(settled > 0);
  CHECK(team.members[3]->learned == std::vector<std::string>{"t1"});
  CHECK(team.members[0]->learned.empty());
  CHECK(team.agents[0]->winner(TaskId{"t1"}).value == "a4");
  CHECK(team.agents[3]->head()->value == "t1");
}

TEST_CASE("a held-back task is known to all but allocated only once the client allows it") {
  const CbbaConfig config = everyRound();
  Team team(kAgents, config);
  const auto tasks = tasksAt({{1.0, 1.0}});
  for (auto& m : team.members) {
    m->held.insert("t1");
  }
  team.agents[3]->addTask(tasks[0]);
  for (int r = 0; r < 5; ++r) {
    team.round();
  }
  for (const auto& a : team.agents) {
    CHECK(a->knows(TaskId{"t1"}));
    CHECK(a->winner(TaskId{"t1"}).empty());
    CHECK(a->bundle().empty());
  }
  for (auto& m : team.members) {
    m->held.clear();  // e.g. the goal it precedes was achieved
  }
  CHECK(team.settle(tasks, 5) > 0);
  CHECK(team.agents[2]->winner(TaskId{"t1"}).value == "a1");
}

TEST_CASE("an achieved task leaves every table and every later message lists it") {
  const CbbaConfig config = everyRound();
  Team team(kAgents, config);
  const auto tasks = tasksAt(kTaskSpots);
  for (const Task& t : tasks) {
    team.addToAll(t);
  }
  REQUIRE(team.settle(tasks, 10) > 0);
  const TaskId done = team.agents[0]->bundle().front();
  team.agents[0]->achieved(done);
  team.round();
  team.round();
  for (std::size_t i = 1; i < team.agents.size(); ++i) {
    CHECK(team.agents[i]->isAchieved(done));
    CHECK_FALSE(team.agents[i]->knows(done));
    CHECK(team.members[i]->achieved_elsewhere == std::vector<std::string>{done.value});
  }
}

TEST_CASE("a silent agent's tasks are re-bid after `silence` turns and it re-enters on recovery") {
  CbbaConfig config = everyRound();
  config.silence = 5;
  config.bundle_size = 1;
  Team team(kAgents, config);
  const auto tasks = tasksAt({{0.5, 0.5}, {9.5, 0.5}});
  for (const Task& t : tasks) {
    team.addToAll(t);
  }
  REQUIRE(team.settle(tasks, 10) > 0);
  REQUIRE(team.agents[1]->winner(TaskId{"t1"}).value == "a1");
  team.agents[0]->failed();
  team.down.insert(0);
  CHECK_FALSE(team.agents[0]->head().has_value());
  CHECK(team.settle(tasks, 20) > 0);
  // a1 is silent: t1 goes to the nearest other with room (a2 holds t2; a3 beats a4).
  const std::string t1 = team.agents[1]->winner(TaskId{"t1"}).value;
  CHECK(t1 == "a3");
  team.down.erase(0);
  team.agents[0]->recovered();
  CHECK(team.settle(tasks, 20) > 0);
  CHECK(team.agents[1]->winner(TaskId{"t1"}).value == "a1");
}

TEST_CASE("an agent executing its task keeps it against a higher bidder") {
  CbbaConfig config = everyRound();
  config.bundle_size = 1;
  Team team({{0.0, 0.0}, {20.0, 0.0}}, config);
  const auto tasks = tasksAt({{5.0, 0.0}});
  team.addToAll(tasks[0]);
  REQUIRE(team.settle(tasks, 5) > 0);
  REQUIRE(team.agents[0]->head()->value == "t1");
  team.agents[0]->commit(TaskId{"t1"});
  team.agents[1]->setLocation({5.0, 0.0});  // a2 is now on the task: it would bid 100
  CHECK(team.settle(tasks, 5) > 0);
  CHECK(team.agents[1]->winner(TaskId{"t1"}).value == "a1");
  CHECK(team.agents[0]->bid(TaskId{"t1"}) == doctest::Approx(200.0));
}

TEST_CASE("a refused task is left to the others until the agent may retry it, then won back") {
  CbbaConfig config = everyRound();
  config.bundle_size = 1;
  Team team({{0.0, 0.0}, {20.0, 0.0}}, config);
  const auto tasks = tasksAt({{5.0, 0.0}});
  team.addToAll(tasks[0]);
  REQUIRE(team.settle(tasks, 5) > 0);
  team.agents[0]->refuse(TaskId{"t1"});
  CHECK(team.settle(tasks, 5) > 0);
  CHECK(team.agents[0]->winner(TaskId{"t1"}).value == "a2");
  CHECK(team.agents[0]->bundle().empty());
  team.agents[0]->retry(TaskId{"t1"});
  CHECK(team.settle(tasks, 5) > 0);
  CHECK(team.agents[0]->winner(TaskId{"t1"}).value == "a1");  // nearer: it outbids a2 again
  REQUIRE(team.agents[0]->head().has_value());
  CHECK(team.agents[0]->head()->value == "t1");
}
