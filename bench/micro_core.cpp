// Micro-benchmarks of DEMiR-CF's hot paths (issue 8): DPTSS task selection, auction
// bookkeeping and the consistency checks, on one agent's modules built by hand (the private
// headers of core, as tests/core uses them). Logging is off, as in a benchmark run.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "allocation.h"
#include "consistency.h"
#include "context.h"
#include "dptss.h"
#include "event_manager.h"
#include "model.h"

namespace collbing::bench {
namespace {

using namespace collbing::core;
using namespace collbing::core::detail;

struct ManualClock : Clock {
  Turn t = 0;
  Turn now() const override { return t; }
};

/// Counts what it is given and drops it.
struct NullOutput : MessageOutput {
  std::int64_t sent = 0;
  void broadcast(Message) override { ++sent; }
};

struct IdleAgent : Agent {
  void changeTask(const Task&) override {}
  void cancelTaskExecution(const Task&) override {}
  Turn estimateAchievementTime(const Task&) override { return 100; }
};

/// Distance from the agent to the task's (x, y) parameters, as tests/core's cost: two parameter
/// look-ups, two parses and a hypot, about what the application's cost functions do.
struct GridCost : CostFunction {
  double getCost(const Task& task, const CostContext& c) const override {
    const auto& p = task.params;
    const double x = std::stod(p.at("x"));
    const double y = std::stod(p.at("y"));
    return std::hypot(c.location.x - x, c.location.y - y);
  }
};

Task makeTask(int i) {
  Task t;
  t.id = TaskId{"task-" + std::to_string(i)};
  t.kind = "Go";
  t.required.insert(makeCapability("Move"));
  // A deterministic scatter over a 50 m x 50 m floor.
  t.params["x"] = std::to_string((i * 37) % 50);
  t.params["y"] = std::to_string((i * 53 + 11) % 50);
  return t;
}

CapabilitySet moveOnly() {
  CapabilitySet s;
  s.insert(makeCapability("Move"));
  return s;
}

/// One agent's DEMiR-CF modules, as the facade wires them.
struct Modules {
  ManualClock clock;
  NullOutput out;
  IdleAgent agent;
  GridCost cost;
  Context ctx{AgentId{"me"}, moveOnly(), TimingConfig{}, {agent, out, clock, cost}, {}};
  EventManager events;
  ModelManager models{ctx, events};
  AuctionManager auctions{ctx, events, models, [] { return true; }};
  Dptss dptss{ctx, models, auctions};
  SystemConsistencyMgr consistency{ctx, models, auctions, [](const TaskId&) {}};

  Modules(int tasks, int agents) {
    ctx.location = Vec2{25.0, 25.0};
    for (int i = 0; i < tasks; ++i) {
      models.learn(makeTask(i), false);
    }
    for (int a = 0; a < agents; ++a) {
      models.addAgent(AgentId{"agent-" + std::to_string(a)}, moveOnly(),
                      Vec2{static_cast<double>((a * 7) % 50), static_cast<double>((a * 13) % 50)});
    }
  }
};

Message messageFrom(const std::string& sender, MessageType type, const Task& task, double cost) {
  Message m;
  m.type = type;
  m.sender = AgentId{sender};
  m.sender_capabilities = moveOnly();
  m.task = task;
  m.cost = cost;
  return m;
}

// --- DPTSS ---------------------------------------------------------------------------------

/// selectTask with every task free: eligible tasks, critical list, rough schedule among the
/// known idle agents, priority list.
void BM_DptssSelectTask(benchmark::State& state) {
  Modules m(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state) {
    Selection s = m.dptss.selectTask();
    benchmark::DoNotOptimize(s);
  }
  state.counters["tasks"] = static_cast<double>(state.range(0));
  state.counters["agents"] = static_cast<double>(state.range(1));
}
BENCHMARK(BM_DptssSelectTask)
    ->ArgNames({"tasks", "agents"})
    ->ArgsProduct({{10, 100, 1000}, {10, 100}})
    ->Unit(benchmark::kMicrosecond);

/// Only the first step, for comparison: which tasks this agent may take.
void BM_DptssEligibleTasks(benchmark::State& state) {
  Modules m(static_cast<int>(state.range(0)), 10);
  for (auto _ : state) {
    auto e = m.dptss.getEligibleTasks();
    benchmark::DoNotOptimize(e);
  }
}
BENCHMARK(BM_DptssEligibleTasks)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

// --- Auctions --------------------------------------------------------------------------------

/// One auction's bookkeeping: start (model update, Auction message, award event), a bid from
/// every known agent, and the award (best bid, AwardCoalLeader), then the confirm timeout that
/// closes it and frees the task again, among 100 known tasks.
void BM_AuctionRound(benchmark::State& state) {
  const int bidders = static_cast<int>(state.range(0));
  Modules m(100, bidders);
  const Task task = m.models.find(TaskId{"task-7"})->task;
  std::vector<Message> bids;
  for (int a = 0; a < bidders; ++a) {
    Message b = messageFrom("agent-" + std::to_string(a), MessageType::kBid, task, 10.0 + a);
    b.recipient = m.ctx.self;
    bids.push_back(b);
  }
  for (auto _ : state) {
    m.auctions.start(task, 50.0, true);
    for (const Message& b : bids) {
      m.auctions.onBid(b);
    }
    m.auctions.award(task.id);
    m.auctions.confirmTimeout(task.id);  // cancel: the task is Available again
  }
  if (m.models.find(task.id)->state != TaskState::kAvailable || m.auctions.openCount() != 0) {
    state.SkipWithError("the auction did not close");
  }
  state.SetItemsProcessed(state.iterations() * bidders);
}
BENCHMARK(BM_AuctionRound)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

// --- Consistency -----------------------------------------------------------------------------

/// check() of an Execution message for a free task (consistent, nothing to do), among 10, 100
/// and 1000 known tasks.
void BM_ConsistencyExecutionFree(benchmark::State& state) {
  const int tasks = static_cast<int>(state.range(0));
  Modules m(tasks, 10);
  const Message msg =
      messageFrom("agent-3", MessageType::kExecution, m.models.find(TaskId{"task-5"})->task, 4.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(m.consistency.check(msg));
  }
}
BENCHMARK(BM_ConsistencyExecutionFree)->Arg(10)->Arg(100)->Arg(1000);

/// check() of an Execution message for a task this agent executes at a lower cost (rule C2:
/// this agent keeps it and answers with a Warning).
void BM_ConsistencyExecutionConflict(benchmark::State& state) {
  const int tasks = static_cast<int>(state.range(0));
  Modules m(tasks, 10);
  const TaskId id{"task-5"};
  m.models.apply(id, TaskEvent::kAwardedToSelf);
  m.models.apply(id, TaskEvent::kReadyForExec);
  m.models.current = id;
  const Message msg = messageFrom("agent-3", MessageType::kExecution, m.models.find(id)->task, 1e9);
  for (auto _ : state) {
    benchmark::DoNotOptimize(m.consistency.check(msg));
  }
}
BENCHMARK(BM_ConsistencyExecutionConflict)->Arg(10)->Arg(100)->Arg(1000);

/// check() of an Auction message for a task already achieved (rule C1: Warning(achieved)).
void BM_ConsistencyAuctionAchieved(benchmark::State& state) {
  const int tasks = static_cast<int>(state.range(0));
  Modules m(tasks, 10);
  const TaskId id{"task-5"};
  m.models.apply(id, TaskEvent::kAchieved);
  const Message msg = messageFrom("agent-3", MessageType::kAuction, m.models.find(id)->task, 3.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(m.consistency.check(msg));
  }
}
BENCHMARK(BM_ConsistencyAuctionAchieved)->Arg(10)->Arg(100)->Arg(1000);

/// check() of an Auction message for a free task (consistent: the receiver may bid).
void BM_ConsistencyAuctionFree(benchmark::State& state) {
  const int tasks = static_cast<int>(state.range(0));
  Modules m(tasks, 10);
  const Message msg =
      messageFrom("agent-3", MessageType::kAuction, m.models.find(TaskId{"task-5"})->task, 3.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(m.consistency.check(msg));
  }
}
BENCHMARK(BM_ConsistencyAuctionFree)->Arg(10)->Arg(100)->Arg(1000);

}  // namespace
}  // namespace collbing::bench
