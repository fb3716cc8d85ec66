// RunOptions::threads (apps/src/robot_stepper.h): the robots' decide and act phases on 1, 2 and
// 3 threads give the same run: the same summary, trace and world hashes, and trace file bytes.
#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "collbing/app/construction/generator.h"
#include "collbing/app/scenario.h"
#include "collbing/app/simulation.h"

using namespace collbing;
using namespace collbing::app;

namespace {

struct Outcome {
  RunSummary summary;
  std::string trace;  // the trace file's bytes
};

Outcome runOn(const Scenario& scenario, RunOptions options, int threads) {
  // ctest runs test cases as processes at once: one file name per process and thread count.
  const auto path = std::filesystem::temp_directory_path() /
                    ("collbing-threads-test-" + std::to_string(::getpid()) + "-" +
                     std::to_string(threads) + ".jsonl");
  options.threads = threads;
  options.trace_path = path.string();
  Outcome out;
  {
    Simulation sim(scenario, options);
    out.summary = sim.run();
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  out.trace = text.str();
  std::filesystem::remove(path);
  return out;
}

/// Runs on 1, 2 and 3 threads and checks that every outcome equals the one-thread run's.
void checkSameOnEveryThreadCount(const Scenario& scenario, const RunOptions& options) {
  const Outcome one = runOn(scenario, options, 1);
  REQUIRE(!one.trace.empty());
  for (const int threads : {2, 3}) {
    INFO(threads << " threads");
    const Outcome many = runOn(scenario, options, threads);
    CHECK(many.summary.trace_hash == one.summary.trace_hash);
    CHECK(many.summary.world_hash == one.summary.world_hash);
    CHECK(many.summary.turns == one.summary.turns);
    CHECK(many.summary.completed == one.summary.completed);
    CHECK(many.summary.reason == one.summary.reason);
    CHECK(many.summary.messages_sent == one.summary.messages_sent);
    CHECK(many.summary.messages_lost == one.summary.messages_lost);
    CHECK(many.summary.tasks_achieved == one.summary.tasks_achieved);
    CHECK(many.summary.robots_failed == one.summary.robots_failed);
    CHECK(many.summary.overlaps == one.summary.overlaps);
    CHECK(many.summary.items_done == one.summary.items_done);
    CHECK(many.summary.distance_m == one.summary.distance_m);
    CHECK(many.trace == one.trace);
  }
}

Scenario defaultScenario() {
  auto load = loadScenario({});
  REQUIRE(load.scenario.has_value());
  return *load.scenario;
}

}  // namespace

TEST_CASE("the default scenario runs the same on one, two and three threads") {
  const Scenario s = defaultScenario();
  RunOptions o;
  checkSameOnEveryThreadCount(s, o);
}

TEST_CASE(
    "a generated 12-robot scenario with loss and a failure runs the same on 1, 2, 3 threads") {
  Scenario s = defaultScenario();
  GeneratorOptions g;
  g.robots = 12;
  g.placement = Placement::kRandom;
  g.seed = 5;
  auto gen = generateScenario(g);
  REQUIRE(gen.scenario.has_value());
  s.environment = std::move(gen.scenario->environment);
  s.agents = std::move(gen.scenario->agents);
  RunOptions o;
  o.seed = 5;
  o.loss = 0.3;
  o.range = 8.0;
  // A constructor fails while it may carry a block, and recovers.
  o.failures = {{s.agents.agents[4].name, 400, 900}};
  o.max_turns = 3000;
  checkSameOnEveryThreadCount(s, o);
}

TEST_CASE("CBBA runs the same on one, two and three threads") {
  const Scenario s = defaultScenario();
  RunOptions o;
  o.allocator = "cbba";
  o.loss = 0.2;
  checkSameOnEveryThreadCount(s, o);
}

TEST_CASE(
    "the central planner, whose members share its tree, steps on one thread and gives the same run "
    "at any --threads") {
  const Scenario s = defaultScenario();
  RunOptions o;
  o.allocator = "central";
  checkSameOnEveryThreadCount(s, o);
}

TEST_CASE(
    "a generated 60-robot scenario, whose searchers identify blocks near each other, runs the same "
    "on 1, 2, 3 threads") {
  // Identification waits only for the earlier robots within reach (robot_stepper.h): a team in
  // rows starts with neighbours side by side, so many of them wait for each other here.
  Scenario s = defaultScenario();
  GeneratorOptions g;
  g.robots = 60;
  g.seed = 3;
  auto gen = generateScenario(g);
  REQUIRE(gen.scenario.has_value());
  s.environment = std::move(gen.scenario->environment);
  s.agents = std::move(gen.scenario->agents);
  RunOptions o;
  o.seed = 3;
  o.range = 5.0;
  o.max_turns = 400;
  checkSameOnEveryThreadCount(s, o);
}
