// Clock: turns elapsed.
#pragma once

#include "collbing/core/types.h"

namespace collbing::caps {

class Clock {
 public:
  virtual ~Clock() = default;
  /// Turns elapsed since the start of the run.
  virtual core::Turn turns() const = 0;
};

}  // namespace collbing::caps
