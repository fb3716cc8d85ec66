// When a run ends without completing, besides the impossible cases Simulation checks itself:
// the no-progress watch of the record phase, and the names of the blocks and robots a reason
// gives. The turn limits are in collbing/app/simulation.h (defaultMaxTurns, defaultStallTurns).
#pragma once

#include <functional>
#include <limits>
#include <set>
#include <span>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "collbing/core/states.h"
#include "collbing/core/types.h"
#include "collbing/physics/world.h"

namespace collbing::app::detail {

/// Watches for progress, once per turn in the record phase. Progress is any of: a block comes
/// 0.5 m closer to its place than it has ever been (A: the building; B and C: their tower, then
/// the building), a block is identified, the finished part of the tower grows, a task is
/// achieved, a task reaches a state it has never been in (in any robot's view), or a robot that
/// searches enters a square of the search area (kSquare a side, the sweep's squares) that it
/// has not entered since its search began: a sweep that still covers new ground is progress,
/// one that goes over the same ground again is not. A run with no progress for `window` turns
/// cannot progress any more.
///
/// Searching alone does not keep a run going for ever: a run in which, for searchWindow() turns,
/// nothing progressed but the searches (their new squares, the states of their Find tasks) is
/// stalled too (onlySearching()). Every search starts its sweep anew, so searchers whose Find
/// tasks are traded among them, or that start over, sweep new ground for ever while nothing is
/// left to find (a block whose report died with its finder). The bound is the larger of
/// kSearchOnlyWindows windows and kSearchOnlyPasses passes of one searcher over the search area
/// (kSweepWidth wide at kSweepSpeed): 6,000 turns for the default scenario (a pass: 703 turns).
///
/// Cheap at any team size: the (task, state) pairs seen are one bit mask per task, the blocks
/// are looked at every kBlockPeriod turns (and never again once in place), and a searcher costs
/// one bit per square of its own sweep.
class ProgressWatch {
 public:
  /// Side of a square of the search area, m (the Find plans' sweep squares).
  static constexpr double kSquare = 2.0;
  /// The blocks are looked at every this many turns.
  static constexpr core::Turn kBlockPeriod = 10;
  /// A run in which nothing but searching progressed for this many windows, and for this many
  /// passes of one searcher over the search area, is stalled.
  static constexpr core::Turn kSearchOnlyWindows = 2;
  /// A larger --stall-turns window counts as this one for the search-only bound (no overflow).
  static constexpr core::Turn kMaxWindow = std::numeric_limits<core::Turn>::max() / 4;
  static constexpr int kSearchOnlyPasses = 3;
  /// The Find plans' sweep: a strip 4 m wide (their squares) at cruise speed, m and m/s.
  static constexpr double kSweepWidth = 4.0;
  static constexpr double kSweepSpeed = 0.8;

  /// How far a block is from its place (0: in place); the application's
  /// (Application::objectPotential). Empty: blocks never count as progress.
  using Potential = std::function<double(const physics::World&, physics::BlockId)>;

  ProgressWatch(const physics::World& world, core::Turn window, Potential potential = {});

  /// Task `task` reached `state`; `search`: it is a search (Application::isSearch).
  void taskState(const core::TaskId& task, core::TaskState state, core::Turn now,
                 bool search = false);
  /// Robot `robot` (an index) starts a search: its sweep starts over.
  void searchStarted(std::size_t robot);
  /// Robot `robot`, searching, stands at `p` this turn.
  void searching(std::size_t robot, physics::Vec2 p, core::Turn now);
  /// True once `window` turns passed without progress, or searchWindow() turns with no
  /// progress but the searches'. REQUIRES: called once per turn.
  bool stalled(const physics::World& world, int placed, int achieved);
  core::Turn window() const { return window_; }
  /// max(kSearchOnlyWindows x window(), kSearchOnlyPasses x one searcher's pass over the
  /// search area); 0 when window() is.
  core::Turn searchWindow() const { return search_window_; }
  /// Whether the last stalled() that said true did so because only the searches progressed.
  bool onlySearching() const { return only_searching_; }

 private:
  double potential(const physics::World& world, physics::BlockId block) const;

  core::Turn window_;
  core::Turn search_window_ = 0;
  core::Turn last_progress_ = 0;
  Potential potential_;
  core::Turn last_work_ = 0;  ///< The last progress that was not a search's.
  bool only_searching_ = false;
  std::vector<double> best_;  ///< Per block, the lowest potential so far (0: in place).
  int placed_ = 0;
  int achieved_ = 0;
  int identified_ = 0;
  std::unordered_map<std::string, unsigned> seen_;  ///< Task id -> bit per TaskState seen.
  physics::Rect area_;
  int cols_ = 1;
  int rows_ = 1;
  std::vector<std::vector<bool>> swept_;  ///< Per robot, the squares of its current sweep.
};

}  // namespace collbing::app::detail
