// CBLocation: the robot's own pose, optionally with Gaussian noise.
#pragma once

#include "collbing/capabilities/types.h"

namespace collbing::caps {

class Location {
 public:
  virtual ~Location() = default;
  /// Own position (m). Each call may draw fresh noise, hence non-const.
  virtual Vec2 position() = 0;
  /// Own heading (rad, direction of travel).
  virtual double heading() = 0;
};

}  // namespace collbing::caps
