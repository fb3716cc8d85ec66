// What a run's summary counts as it goes (RunSummary): tasks achieved, robots failed, overlaps
// (one task executed by two or more live robots at once). Fed by the simulation, which wires
// the robots' reports to it; it writes no trace.
#pragma once

#include <memory>
#include <set>
#include <utility>
#include <vector>

#include "collbing/app/simulation.h"
#include "robot.h"

namespace collbing::app::detail {

class RunMetrics {
 public:
  void taskAchieved(const core::TaskId& task) { achieved_.insert(task); }
  void robotFailed() { ++robots_failed_; }
  int tasksAchieved() const { return static_cast<int>(achieved_.size()); }

  /// Counts this turn's overlaps among the live robots' executed tasks. Returns the episodes
  /// that began this turn: (task, robots executing it), in task order.
  const std::vector<std::pair<core::TaskId, int>>& countOverlaps(
      const std::vector<std::unique_ptr<Robot>>& robots);

  /// Fills the counted fields of `s` (tasks_achieved, robots_failed, overlaps,
  /// overlap_turns, distance_m).
  void fill(RunSummary& s, const std::vector<std::unique_ptr<Robot>>& robots) const;

 private:
  std::set<core::TaskId> achieved_;
  std::set<core::TaskId> overlapping_;  // tasks in an overlap episode after the last turn
  std::vector<std::pair<core::TaskId, int>> began_;
  std::vector<const core::TaskId*> executing_;  // scratch of countOverlaps
  int overlaps_ = 0;
  int overlap_turns_ = 0;
  int robots_failed_ = 0;
};

}  // namespace collbing::app::detail
