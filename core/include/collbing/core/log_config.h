// Logging settings shared by the allocation algorithms of core (DEMiR-CF, CBBA) and whatever
// hosts them, so that a host can pass them on without naming an algorithm.
#pragma once

#include <memory>

#include <spdlog/common.h>

namespace spdlog::sinks {
class sink;
}

namespace collbing::core {

/// Logging for one instance. Loggers are named after the seed's packages
/// ("demircf.allocation", "demircf.dptss", ...) with the agent's name appended.
struct LogConfig {
  /// Where log lines go; null means no logging at all (the default; costs one branch per site).
  std::shared_ptr<spdlog::sinks::sink> sink;
  spdlog::level::level_enum level = spdlog::level::info;
};

}  // namespace collbing::core
