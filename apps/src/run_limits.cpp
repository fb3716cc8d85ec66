#include "run_limits.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "application.h"
#include "collbing/app/simulation.h"
#include "collbing/plans/plan.h"

namespace collbing::app {

core::Turn defaultMaxTurns(const Scenario& scenario) {
  return detail::makeApplication(scenario.application)->defaultMaxTurns(scenario);
}

core::Turn defaultStallTurns() {
  return std::max<core::Turn>(3000, plans::PlanSettings{}.give_up_turns + 1000);
}

namespace detail {

ProgressWatch::ProgressWatch(const physics::World& world, core::Turn window,
                             Potential object_potential)
    : window_(window),
      last_progress_(world.turn()),
      potential_(std::move(object_potential)),
      last_work_(world.turn()),
      area_(world.environment().search_area) {
  for (const physics::BlockId b : world.blocks()) {
    best_.push_back(potential(world, b));
    identified_ += world.identified(b) ? 1 : 0;
  }
  const double pass = area_.width() * area_.height() /
                      (kSweepWidth * kSweepSpeed * world.environment().physics.turn_seconds);
  search_window_ = window_ <= 0
                       ? 0
                       : std::max(kSearchOnlyWindows * std::min(window_, kMaxWindow),
                                  static_cast<core::Turn>(std::ceil(kSearchOnlyPasses * pass)));
  cols_ = std::max(1, static_cast<int>(std::ceil(area_.width() / kSquare)));
  rows_ = std::max(1, static_cast<int>(std::ceil(area_.height() / kSquare)));
}

double ProgressWatch::potential(const physics::World& world, physics::BlockId block) const {
  return potential_ ? potential_(world, block) : 0.0;
}

void ProgressWatch::taskState(const core::TaskId& task, core::TaskState state, core::Turn now,
                              bool search) {
  unsigned& bits = seen_[task.value];
  const unsigned bit = 1u << static_cast<unsigned>(state);
  if ((bits & bit) == 0) {
    bits |= bit;
    last_progress_ = now;
    if (!search) {
      last_work_ = now;
    }
  }
}

void ProgressWatch::searchStarted(std::size_t robot) {
  if (swept_.size() <= robot) {
    swept_.resize(robot + 1);
  }
  swept_[robot].assign(static_cast<std::size_t>(cols_ * rows_), false);
}

void ProgressWatch::searching(std::size_t robot, physics::Vec2 p, core::Turn now) {
  if (swept_.size() <= robot || swept_[robot].empty()) {
    searchStarted(robot);
  }
  const int col = static_cast<int>(std::floor((p.x - area_.min.x) / kSquare));
  const int row = static_cast<int>(std::floor((p.y - area_.min.y) / kSquare));
  if (col < 0 || col >= cols_ || row < 0 || row >= rows_) {
    return;
  }
  std::vector<bool>& swept = swept_[robot];
  const auto square = static_cast<std::size_t>(row * cols_ + col);
  if (!swept[square]) {
    swept[square] = true;
    last_progress_ = now;
  }
}

bool ProgressWatch::stalled(const physics::World& world, int placed, int achieved) {
  const core::Turn now = world.turn();
  bool progress = placed > placed_ || achieved > achieved_;
  placed_ = std::max(placed_, placed);
  achieved_ = std::max(achieved_, achieved);
  if (now % kBlockPeriod == 0) {
    int identified = 0;
    for (const physics::BlockId b : world.blocks()) {
      identified += world.identified(b) ? 1 : 0;
      double& best = best_[b.value];
      if (best == 0.0) {
        continue;  // in place: nothing left to gain
      }
      const double v = potential(world, b);
      if (v < best - 0.5) {
        best = v;
        progress = true;
      }
    }
    if (identified > identified_) {
      identified_ = identified;
      progress = true;
    }
  }
  if (progress) {
    last_progress_ = now;
    last_work_ = now;
  }
  if (window_ <= 0) {
    return false;
  }
  only_searching_ = now - last_progress_ < window_ && now - last_work_ >= search_window_;
  return now - last_progress_ >= window_ || only_searching_;
}

}  // namespace detail
}  // namespace collbing::app
