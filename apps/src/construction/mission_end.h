// Why a run cannot complete: the mission is certainly impossible (no living robot, nor one
// that will recover, can do what is left) and what is stuck, for the run's reason. Checked by
// the simulation in the record phase; the no-progress window is run_limits.h's.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "failure_schedule.h"
#include "robot.h"

namespace collbing::app::detail {

/// What a reason says about a robot.
struct RobotView {
  std::string name;
  bool ac_prod = false;  ///< Can move A and C blocks.
  bool b_prod = false;   ///< Can move B blocks.
  bool failed = false;
  std::string task;  ///< Goal of the executed task; empty when idle.
};

/// "C block 12 at (4.1, 33.0) not found, A block 3 at (...) held; robots ac1 idle, ac2 failed,
/// ac3 Push-object-A": the blocks of
/// `types` (bit i for BlockType i) that are not in place (in the oracle's finished part of the
/// building, cells 0..placed-1), and the robots that could move them. Lists are cut after a
/// few names ("and 5 more").
std::string describeStuck(const physics::World& world, int placed, unsigned types,
                          std::span<const RobotView> robots);

/// Why the mission can no longer be completed, if that is certain: blocks are left that no
/// living robot (nor one the schedule will recover) can push, a block lies outside the arena,
/// or blocks are still unfound and nobody can search. `placed`: the oracle's finished part.
std::optional<std::string> whyImpossible(const physics::World& world,
                                         const std::vector<std::unique_ptr<Robot>>& robots,
                                         const FailureSchedule& schedule, int placed);

/// The blocks of `types` (bit i for BlockType i) not in place and the robots that could move
/// them (describeStuck with the robots' views).
std::string describeStuck(const physics::World& world,
                          const std::vector<std::unique_ptr<Robot>>& robots, int placed,
                          unsigned types);

}  // namespace collbing::app::detail
