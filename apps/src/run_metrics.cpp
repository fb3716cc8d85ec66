#include "run_metrics.h"

#include <algorithm>

namespace collbing::app::detail {

const std::vector<std::pair<core::TaskId, int>>& RunMetrics::countOverlaps(
    const std::vector<std::unique_ptr<Robot>>& robots) {
  began_.clear();
  // The executing robots' task ids, sorted: equal ids are neighbours, in the id order a map
  // of counts would give, without a node and an id copy per robot and turn.
  executing_.clear();
  for (const auto& r : robots) {
    if (!r->failed() && r->executing()) {
      executing_.push_back(&r->executing()->id);
    }
  }
  std::sort(executing_.begin(), executing_.end(),
            [](const core::TaskId* a, const core::TaskId* b) { return *a < *b; });
  std::set<core::TaskId> now_overlapping;
  for (std::size_t i = 0; i < executing_.size();) {
    std::size_t j = i + 1;
    while (j < executing_.size() && *executing_[j] == *executing_[i]) {
      ++j;
    }
    const int n = static_cast<int>(j - i);
    const core::TaskId& id = *executing_[i];
    i = j;
    if (n > 1) {
      now_overlapping.insert(id);
      overlap_turns_ += n - 1;
      if (overlapping_.count(id) == 0) {
        ++overlaps_;
        began_.emplace_back(id, n);
      }
    }
  }
  if (!now_overlapping.empty() || !overlapping_.empty()) {
    overlapping_ = std::move(now_overlapping);
  }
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
