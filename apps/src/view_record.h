// What the trace records for watching a run (docs/trace.md, schema 2): the scene once, robot
// and block poses every pose period, plan stages, each robot's goal-tree changes and, for small
// teams, each robot's agent models. Everything is read from the simulation after a turn; none
// of it changes the run. They are view records (Trace::ViewScope): built only when the trace
// is recording (a file or a listener), never hashed, so they cost nothing without a trace.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "allocator.h"
#include "collbing/app/scenario.h"
#include "collbing/app/trace.h"
#include "collbing/organization/goal_tree.h"
#include "collbing/physics/world.h"

namespace collbing::app::detail {

class Robot;

class ViewRecorder {
 public:
  /// The version written in the "start" record; raise it when a record changes meaning.
  static constexpr int kSchema = 2;
  /// "agents" records are written only for teams of at most this many robots (they grow with
  /// the square of the team).
  static constexpr std::size_t kAgentModelsUpTo = 64;
  static constexpr core::Turn kAgentModelPeriod = 50;

  explicit ViewRecorder(core::Turn pose_period) : pose_period_(pose_period > 0 ? pose_period : 1) {}
  core::Turn posePeriod() const { return pose_period_; }

  /// The "scene" record (turn 0): arena, structures, blocks, robots.
  void scene(Trace& trace, const Scenario& scenario,
             const std::vector<std::unique_ptr<Robot>>& robots);
  /// After a turn (and once before the first): stage and goal-tree changes, then poses every
  /// pose period and on the last turn, then agent models every kAgentModelPeriod turns.
  void afterTurn(Trace& trace, const physics::World& world,
                 const std::vector<std::unique_ptr<Robot>>& robots, bool last);

 private:
  void stages(Trace& trace, core::Turn now, const std::vector<std::unique_ptr<Robot>>& robots);
  void goals(Trace& trace, core::Turn now, const std::vector<std::unique_ptr<Robot>>& robots);
  void poses(Trace& trace, const physics::World& world,
             const std::vector<std::unique_ptr<Robot>>& robots);
  void agentModels(Trace& trace, core::Turn now, const std::vector<std::unique_ptr<Robot>>& robots);

  core::Turn pose_period_;
  std::vector<std::string> stages_;                       // per robot: task id '\n' phase
  std::vector<std::vector<org::GoalState>> goal_states_;  // per robot, per instance goal
  std::vector<std::uint64_t> goal_changes_;               // per robot: GoalTree::changes()
  Trace::IntList robot_poses_;
  Trace::IntList block_poses_;
  std::string key_;
  Beliefs beliefs_;  // reused
};

}  // namespace collbing::app::detail
