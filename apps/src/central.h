// The centralized baseline allocator (`--allocator central`): one omniscient, lossless planner
// holds the only goal tree and gives each free robot the cheapest task it can do, with full
// knowledge of every robot's position and every task's state. Robots still find, fetch and
// deliver blocks with the same plans and sensors; only the allocation differs from DEMiR-CF.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "collbing/app/scenario.h"
#include "collbing/core/interfaces.h"
#include "collbing/organization/goal_tree.h"

namespace collbing::app::detail {

class Robot;

class CentralPlanner {
 public:
  CentralPlanner(const Scenario& scenario, const core::CostFunction& costs);

  /// Assigns tasks to the free robots (called once per turn, in the decide phase).
  void assign(const std::vector<Robot*>& robots, core::Turn now);
  /// A robot's plan raised a goal event while executing `task`.
  void raise(const core::TaskId& task, const std::string& event, const core::TaskParams& params);
  /// A robot achieved `task`.
  void achieved(const core::TaskId& task);
  /// A robot could not do `task` (or stopped: failure): it goes back to the pool; `robot` is
  /// not given it again when it was unachievable for that robot.
  void released(const std::string& robot, const core::TaskId& task, bool unachievable);
  /// How many instances of `goal` the planner's tree holds (e.g. Push-object-A: blocks found).
  int instances(const std::string& goal) const;

 private:
  void loadScenario();
  const Scenario& scenario_;
  const core::CostFunction& costs_;
  org::GoalTree tree_;
  std::map<core::TaskId, org::InstanceId> by_task_;
  std::map<core::TaskId, std::string> assigned_;
  std::set<std::pair<std::string, core::TaskId>> refused_;
};

}  // namespace collbing::app::detail
