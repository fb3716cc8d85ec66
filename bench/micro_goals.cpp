// Micro-benchmarks of GMoDS event handling (issue 8): a GoalTree holding 10, 100 and 1000
// instances of a triggered leaf, and the events that create and achieve more of them.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "collbing/core/diagnostics.h"
#include "collbing/organization/goal_tree.h"
#include "collbing/organization/model_io.h"

namespace collbing::bench {
namespace {

using org::GoalTree;
using org::InstanceId;

// Search raises found(item), which triggers a Fetch goal per item (the shape of the object
// construction model: a searcher's finds trigger delivery goals).
const char* kModel = R"(<goalModel name="fetch">
  <goal name="Root" type="and">
    <goal name="Search">
      <trigger event="found" target="Fetch"><parameter name="item"/></trigger>
    </goal>
    <goal name="Fetch"><parameter name="item"/></goal>
  </goal>
</goalModel>)";

org::GoalModel model() {
  core::Diagnostics diags;
  auto m = org::parseGoalModel(kModel, "micro_goals.xml", diags);
  if (!m) {
    std::fprintf(stderr, "micro_goals: bad model: %s\n", diags.str().c_str());
    std::abort();
  }
  return *m;
}

struct Base {
  GoalTree tree;
  InstanceId search = 0;
  std::vector<InstanceId> fetches;
};

/// A tree with `instances` Active Fetch instances.
Base baseTree(int instances) {
  Base b{GoalTree(model()), 0, {}};
  b.tree.initialize();
  b.search = *b.tree.findLabel("Search[1]");
  for (int i = 0; i < instances; ++i) {
    const org::TreeChanges c =
        b.tree.raise(b.search, "found", {{"item", "base-" + std::to_string(i)}});
    b.fetches.push_back(c.created.front());
  }
  return b;
}

constexpr int kEventsPerIteration = 16;

/// raise(found) creating a new Fetch instance, then achieve it; 16 pairs per iteration on a
/// fresh copy of the tree (the copy is not timed).
void BM_GoalTreeRaiseAchieve(benchmark::State& state) {
  const Base base = baseTree(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    state.PauseTiming();
    GoalTree tree = base.tree;
    state.ResumeTiming();
    for (int k = 0; k < kEventsPerIteration; ++k) {
      const org::TreeChanges c = tree.raise(base.search, "found", {{"item", std::to_string(k)}});
      const org::TreeChanges a = tree.achieve(c.created.front());
      benchmark::DoNotOptimize(a);
    }
  }
  state.SetItemsProcessed(state.iterations() * kEventsPerIteration);
}
BENCHMARK(BM_GoalTreeRaiseAchieve)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

/// achieve() of 16 of the existing Fetch instances per iteration (fresh copy, not timed).
void BM_GoalTreeAchieveExisting(benchmark::State& state) {
  const Base base = baseTree(static_cast<int>(state.range(0)));
  const std::size_t n = base.fetches.size();
  for (auto _ : state) {
    state.PauseTiming();
    GoalTree tree = base.tree;
    state.ResumeTiming();
    for (int k = 0; k < kEventsPerIteration; ++k) {
      const org::TreeChanges a = tree.achieve(base.fetches[(static_cast<std::size_t>(k) * 7) % n]);
      benchmark::DoNotOptimize(a);
    }
  }
  state.SetItemsProcessed(state.iterations() * kEventsPerIteration);
}
BENCHMARK(BM_GoalTreeAchieveExisting)->Arg(16)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

/// Creating an instance learned from another robot (create(), with merge_duplicates as the
/// ControlComponent uses it), on a tree that already holds the instances.
void BM_GoalTreeCreateRemote(benchmark::State& state) {
  Base base = baseTree(static_cast<int>(state.range(0)));
  const org::SpecId fetch = base.tree.instance(base.fetches.front()).spec;
  GoalTree merging(base.tree.model(), GoalTree::Options{true});
  merging.initialize();
  for (std::size_t i = 0; i < base.fetches.size(); ++i) {
    merging.create(fetch, {{"item", "base-" + std::to_string(i)}});
  }
  for (auto _ : state) {
    state.PauseTiming();
    GoalTree tree = merging;
    state.ResumeTiming();
    for (int k = 0; k < kEventsPerIteration; ++k) {
      const org::TreeChanges c = tree.create(fetch, {{"item", "remote-" + std::to_string(k)}});
      benchmark::DoNotOptimize(c);
    }
  }
  state.SetItemsProcessed(state.iterations() * kEventsPerIteration);
}
BENCHMARK(BM_GoalTreeCreateRemote)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace collbing::bench
