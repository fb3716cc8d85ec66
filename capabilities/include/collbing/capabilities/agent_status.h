// AgentStatus: the robot's own health, as needed by the organization layer.
#pragma once

#include "collbing/capabilities/types.h"

namespace collbing::caps {

class AgentStatus {
 public:
  virtual ~AgentStatus() = default;
  virtual RobotId robot() const = 0;
  /// True once the robot has failed (it can neither move nor hold blocks).
  virtual bool failed() const = 0;
};

}  // namespace collbing::caps
