// Micro-benchmark of message delivery through caps::Radio (issue 8): a batch of broadcasts
// delivered to 10, 100 and 1000 receivers, with unlimited range and with a 3 m range.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "collbing/capabilities/radio.h"
#include "collbing/core/message.h"
#include "collbing/physics/world.h"

namespace collbing::bench {
namespace {

using physics::RobotId;

/// `robots` robots at rest on a 1 m grid (about 28 of them within 3 m of any one).
physics::World gridWorld(int robots) {
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(robots))));
  physics::EnvironmentDef env;
  env.arena_width = side + 1.0;
  env.arena_height = side + 1.0;
  env.search_area = env.arena();
  physics::World world(env);
  for (int i = 0; i < robots; ++i) {
    world.addRobot({1.0 + i % side, 1.0 + i / side});
  }
  return world;
}

core::Message payload(int i) {
  core::Message m;
  m.type = core::MessageType::kExecution;
  m.sender = core::AgentId{"robot-" + std::to_string(i)};
  m.task.id = core::TaskId{"task-" + std::to_string(i)};
  m.task.kind = "Go";
  m.task.params["x"] = "1.5";
  m.cost = 2.0;
  return m;
}

/// Per iteration: 64 broadcasts from spread-out senders, a turn (not timed), and their delivery
/// to every other robot (or those within range). Items are delivered copies.
void BM_RadioDeliver(benchmark::State& state) {
  constexpr int kMessages = 64;
  const int receivers = static_cast<int>(state.range(0));
  const double range = static_cast<double>(state.range(1));
  physics::World world = gridWorld(receivers + 1);
  caps::Radio<core::Message> radio(world, {range, 0.0}, 1);
  std::vector<core::Message> payloads;
  for (int i = 0; i < kMessages; ++i) {
    payloads.push_back(payload(i));
  }
  std::int64_t delivered = 0;
  const auto robots = static_cast<std::uint32_t>(world.robotCount());
  for (auto _ : state) {
    for (int i = 0; i < kMessages; ++i) {
      radio.broadcast(RobotId{static_cast<std::uint32_t>(i * 7919) % robots}, payloads[i]);
    }
    state.PauseTiming();
    world.step();
    state.ResumeTiming();
    radio.deliver([&](RobotId, RobotId, const core::Message& m) {
      benchmark::DoNotOptimize(&m);
      ++delivered;
    });
  }
  state.SetItemsProcessed(delivered);
  state.counters["copies_per_msg"] =
      static_cast<double>(delivered) / (static_cast<double>(state.iterations()) * kMessages);
}
BENCHMARK(BM_RadioDeliver)
    ->ArgNames({"receivers", "range_m"})
    ->ArgsProduct({{10, 100, 1000}, {0, 3}})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace collbing::bench
