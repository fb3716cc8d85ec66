// The run's scheduled failures and recoveries (RunOptions::failures): which take effect in a
// turn, and whether a robot will still recover. Applying one is the simulation's
// (Simulation::failRobot and recoverRobot do the same for a hook).
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "collbing/app/simulation.h"

namespace collbing::app::detail {

class FailureSchedule {
 public:
  explicit FailureSchedule(const std::vector<FailureSpec>& failures) {
    for (const auto& f : failures) {
      by_turn_.emplace(f.turn, Change{f.robot, true});
      if (f.recover) {
        by_turn_.emplace(*f.recover, Change{f.robot, false});
      }
    }
  }

  /// Calls `apply(robot, fail)` for every change scheduled at `turn`, in the order given
  /// (failures of one spec before its recovery).
  template <typename Apply>
  void due(core::Turn turn, Apply&& apply) const {
    for (auto [it, end] = by_turn_.equal_range(turn); it != end; ++it) {
      apply(it->second.robot, it->second.fail);
    }
  }

  /// Whether `robot` has a recovery scheduled at `turn` or later (the changes of `turn` apply
  /// at the start of the step that begins at it).
  bool recoversFrom(const std::string& robot, core::Turn turn) const {
    for (auto it = by_turn_.lower_bound(turn); it != by_turn_.end(); ++it) {
      if (it->second.robot == robot && !it->second.fail) {
        return true;
      }
    }
    return false;
  }

 private:
  struct Change {
    std::string robot;
    bool fail = true;  ///< false: recover
  };
  std::multimap<core::Turn, Change> by_turn_;
};

}  // namespace collbing::app::detail
