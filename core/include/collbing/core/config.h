// The six DEMiR-CF timing parameters (seed report 3.2.3), in turns, and how the bucket brigade
// relays achieved tasks.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "collbing/core/types.h"

namespace collbing::core {

/// How the bucket brigade relays the achieved tasks an agent knows every achieved_task_cycle
/// turns (docs/demircf.md, "The bucket brigade").
enum class AchievedRelay {
  kEach,     ///< The seed's: one AchievedTask message per achieved task.
  kBatched,  ///< One AchievedTask message listing them all (Message::achieved).
};

struct TimingConfig {
  /// Turns an auction opened by another agent has to produce a valid Execution message before
  /// the task is considered Uncertain. Must be >= bid_timeout + confirm_timeout + exec_msg_cycle.
  Turn auction_timeout = 25;
  /// Turns this agent collects bids in its own auction before awarding the task.
  Turn bid_timeout = 10;
  /// Turns this agent waits for the winner's Confirm before cancelling its auction.
  Turn confirm_timeout = 5;
  /// Period of the bucket-brigade broadcast of every achieved task this agent knows.
  Turn achieved_task_cycle = 15;
  /// Period of Execution (while committed to a task) or MyLocation (otherwise) broadcasts.
  Turn exec_msg_cycle = 5;
  /// Turns of silence after which another agent is taken as failed. Must exceed exec_msg_cycle.
  Turn comms_timeout = 10;
  /// How each achievedTaskCycle's broadcast is sent; kEach is the seed's protocol.
  AchievedRelay achieved_relay = AchievedRelay::kEach;
};

/// "each" or "batched", the agents file's names.
std::string_view nameOf(AchievedRelay relay);

/// Bounds on DPTSS's rough schedule (docs/performance.md, "Bounding DPTSS's rough schedule").
/// The seed's schedule pairs every free eligible task with this agent and every idle agent it
/// knows: O(free tasks x idle agents) cost evaluations per selection. 0 = no bound (the seed's
/// schedule, the default); with a bound the schedule is an approximation and the selected task
/// may differ.
struct DptssConfig {
  /// Only this agent's `schedule_tasks` cheapest free eligible tasks (by its own cost, ties by
  /// task id) enter the rough schedule; the others still rank, after them (group "other free").
  std::size_t schedule_tasks = 0;
  /// Only the `schedule_agents` idle agents nearest to this agent (by their reported location,
  /// ties by agent id) compete with it in the rough schedule.
  std::size_t schedule_agents = 0;
  /// Whether a committed agent bids on and accepts one more task, queued in Awarded behind the
  /// one it executes (seed 2.2.3). Off by default: a queued task waits for the whole rest of the
  /// current one (a search, a delivery across the arena) while other capable agents go idle,
  /// and nothing moves it to them (docs/demircf.md, "Queued awards").
  bool queue_awards = false;
};

/// Every violated constraint, one sentence each ("commsTimeout (5) must be greater than
/// execMsgCycle (5)"). Empty when the configuration is valid. Parameter names are the seed's.
std::vector<std::string> validate(const TimingConfig& config);

}  // namespace collbing::core
