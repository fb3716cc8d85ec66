// The batched bucket brigade (the agents file's achievedRelay="batched") in a whole run of the
// default mission: the same run as the seed's relay, with fewer messages by exactly the
// AchievedTask messages the batches merge.
#include <doctest/doctest.h>

#include <cstdint>
#include <string>
#include <string_view>

#include "collbing/app/scenario.h"
#include "collbing/app/simulation.h"

using namespace collbing;
using namespace collbing::app;

namespace {

/// The AchievedTask send records of a trace: how many, how many are batches, their entries.
struct AchievedSends {
  std::int64_t messages = 0;
  std::int64_t batches = 0;
  std::int64_t entries = 0;
};

struct Run {
  RunSummary summary;
  AchievedSends sends;
};

Run runDefault(core::AchievedRelay relay) {
  auto load = loadScenario({});
  REQUIRE(load.scenario.has_value());
  load.scenario->agents.timing.achieved_relay = relay;
  Run r;
  RunOptions o;
  o.trace_listener = [&r](std::string_view line) {
    if (line.find("\"type\":\"send\"") == std::string_view::npos ||
        line.find("\"message\":\"AchievedTask\"") == std::string_view::npos) {
      return;
    }
    ++r.sends.messages;
    const std::string_view key = "\"tasks\":";
    const std::size_t at = line.find(key);
    if (at != std::string_view::npos) {
      ++r.sends.batches;
      r.sends.entries += std::stoll(std::string(line.substr(at + key.size())));
    }
  };
  Simulation sim(*load.scenario, o);
  r.summary = sim.run();
  return r;
}

}  // namespace

TEST_CASE("the batched relay runs the default mission as the seed's with a third of the messages") {
  const Run each = runDefault(core::AchievedRelay::kEach);
  const Run batched = runDefault(core::AchievedRelay::kBatched);
  REQUIRE(each.summary.completed);
  REQUIRE(batched.summary.completed);
  // Without loss every copy arrives, and a batch's entries are applied in the order of the
  // single messages it replaces: the robots do exactly the same.
  CHECK(batched.summary.turns == each.summary.turns);
  CHECK(batched.summary.world_hash == each.summary.world_hash);
  CHECK(batched.summary.tasks_achieved == each.summary.tasks_achieved);
  // The seed's relay sends only single messages; the batched one a single message per own
  // achievement and the rest in batches, at most one per robot and cycle (6 robots, cycle 15).
  CHECK(each.sends.batches == 0);
  const std::int64_t own = batched.sends.messages - batched.sends.batches;
  CHECK(own == 19);  // the achievers' own messages, "held:" tasks included
  CHECK(batched.sends.entries + own == each.sends.messages);
  CHECK(batched.sends.batches <= 6 * (batched.summary.turns / 15));
  // So the run sends fewer messages by every entry but the first of each batch.
  CHECK(each.summary.messages_sent - batched.summary.messages_sent ==
        static_cast<std::uint64_t>(batched.sends.entries - batched.sends.batches));
  // The numbers of the default mission (docs/performance.md, "Batched achieved-task relay").
  CHECK(each.summary.messages_sent == 9230);
  CHECK(batched.summary.messages_sent == 3050);
  CHECK(each.sends.messages == 6763);
  CHECK(batched.sends.batches == 564);
  CHECK(batched.sends.entries == 6744);
}
