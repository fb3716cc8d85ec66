#include "run_metrics.h"

#include <map>

namespace collbing::app::detail {

const std::vector<std::pair<core::TaskId, int>>& RunMetrics::countOverlaps(
    const std::vector<std::unique_ptr<Robot>>& robots) {
  began_.clear();
  std::map<core::TaskId, int> executing;
  for (const auto& r : robots) {
    if (!r->failed() && r->executing()) {
      ++executing[r->executing()->id];
    }
  }
  std::set<core::TaskId> now_overlapping;
  for (const auto& [id, n] : executing) {
    if (n > 1) {
      now_overlapping.insert(id);
      overlap_turns_ += n - 1;
      if (overlapping_.count(id) == 0) {
        ++overlaps_;
        began_.emplace_back(id, n);
      }
    }
  }
  overlapping_ = std::move(now_overlapping);
  return began_;
}

void RunMetrics::fill(RunSummary& s, const std::vector<std::unique_ptr<Robot>>& robots) const {
  s.tasks_achieved = tasksAchieved();
  s.robots_failed = robots_failed_;
  s.overlaps = overlaps_;
  s.overlap_turns = overlap_turns_;
  s.distance_m = 0.0;
  for (const auto& r : robots) {
    s.distance_m += r->distance();
  }
}

}  // namespace collbing::app::detail
