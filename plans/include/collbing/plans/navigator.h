// Reactive navigation shared by the plans: head for a target, steer around what the sonar sees,
// and take a short detour when no progress is made for a while.
#pragma once

#include <array>
#include <cassert>
#include <optional>
#include <set>
#include <vector>

#include "collbing/plans/plan.h"

namespace collbing::plans {
// Vec2 arithmetic lives in physics/geometry.h; core::Vec2's own namespace does not have it.
using physics::operator+;
using physics::operator-;
using physics::operator*;
}  // namespace collbing::plans

namespace collbing::plans::detail {

class Navigator {
 public:
  explicit Navigator(const PlanEnv& env) : env_(env) {}

  /// Forget progress tracking (a new target, or a new phase).
  void reset();
  /// One turn toward `target` at `speed`. `avoid`: steer around sonar obstacles, except what
  /// `ignore` names. Returns the distance to the target before this turn's motion.
  double drive(Vec2 target, double speed, bool avoid,
               std::optional<std::uint32_t> ignore_block = std::nullopt);
  /// True when the last drive() calls made no progress for stall_turns.
  bool stalled() const { return stalled_; }
  void stop();
  /// The next point to head for on the way from `pos` to `target`: `target` itself, or a
  /// corner of a structure's row (grown by the robot's reach) when the straight way crosses it.
  Vec2 route(Vec2 pos, Vec2 target) const;
  /// Distance from `p` to the centre line of the nearest structure row, minus half a cell:
  /// how far `p` is outside the band of cells (negative inside it). Large when there is none.
  double structureClearance(Vec2 p) const;

 private:
  const PlanEnv& env_;
  double best_ = 1e18;
  int since_best_ = 0;
  int detour_left_ = 0;
  Vec2 detour_dir_;
  bool stalled_ = false;
};

/// At most kMaxStructures structures, iterable like a vector of pointers; no allocation (the
/// navigator asks for them several times per robot and turn).
class Structures {
 public:
  static constexpr std::size_t kMaxStructures = 8;
  /// REQUIRES (asserted): fewer than kMaxStructures so far.
  void push_back(caps::StructureStatus* s) {
    assert(size_ < kMaxStructures);
    items_[size_++] = s;
  }
  caps::StructureStatus* const* begin() const { return items_.data(); }
  caps::StructureStatus* const* end() const { return items_.data() + size_; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }

 private:
  std::array<caps::StructureStatus*, kMaxStructures> items_{};
  std::size_t size_ = 0;
};

/// The structures a plan can see (PlanCapabilities::zones, in zone order), skipping absent or
/// empty ones.
Structures structures(const PlanCapabilities& caps);
/// The point of `row`'s centre line, from cell 0's centre to the last cell's, closest to `p`.
Vec2 closestOnRow(const caps::StructureStatus& row, Vec2 p);

/// Clamp a point into `r` shrunk by `margin`.
Vec2 clampInto(Vec2 p, const physics::Rect& r, double margin);

}  // namespace collbing::plans::detail
