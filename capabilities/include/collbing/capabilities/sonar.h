// Sonar: a ring of range-finding rays around the robot.
#pragma once

#include <cstdint>
#include <vector>

#include "collbing/capabilities/types.h"

namespace collbing::caps {

struct SonarReading {
  /// Absolute direction of the ray (rad, world frame). Ray i points at 2*pi*i/N.
  double angle = 0.0;
  /// Distance from the robot's centre to the hit point (m); range() when nothing was hit.
  double distance = 0.0;
  HitKind kind = HitKind::None;
  /// RobotId/BlockId value of what was hit (wall index for walls; 0 for None).
  std::uint32_t id = 0;
  /// Hit point (m), or the ray's end when nothing was hit.
  Vec2 point;
};

class Sonar {
 public:
  virtual ~Sonar() = default;
  /// One reading per ray, ray 0 first. The robot's own body and the block it holds are not
  /// seen. The readings are the sonar's own: valid until its next scan() (copy them to keep
  /// them longer), so that a scan allocates nothing.
  virtual const std::vector<SonarReading>& scan() const = 0;
  virtual int rayCount() const = 0;
  /// Range of every ray, m.
  virtual double range() const = 0;
};

}  // namespace collbing::caps
