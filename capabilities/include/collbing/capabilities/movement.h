// CBMovement: holonomic driving of the robot's own body.
#pragma once

#include "collbing/capabilities/types.h"

namespace collbing::caps {

class Movement {
 public:
  virtual ~Movement() = default;
  /// Drive at `velocity` (m/s, world frame) from the next turn on, until told otherwise. The
  /// speed is clamped to maxSpeed(). Has no effect while the robot is failed.
  virtual void setVelocity(Vec2 velocity) = 0;
  /// Head straight for `target` (m) at `speed` (m/s, clamped to maxSpeed()), slowing down in
  /// the last turn so as to stop on the target instead of overshooting it. Call once per turn.
  /// Returns the distance still to go (m) before this turn's motion.
  virtual double moveToward(Vec2 target, double speed) = 0;
  /// Stop (velocity 0).
  virtual void stop() = 0;
  /// Maximum speed, m/s.
  virtual double maxSpeed() const = 0;
};

}  // namespace collbing::caps
