// Simulation time.
#pragma once

#include <cstdint>

namespace collbing::base {

/// Simulation time in turns. One turn is one control step of every robot.
using Turn = std::int64_t;

}  // namespace collbing::base
