// Reading plan parameters from a task.
#pragma once

#include <charconv>
#include <optional>
#include <string>

#include "collbing/core/task.h"

namespace collbing::plans::detail {

inline std::optional<double> numberParam(const core::Task& t, const std::string& name) {
  auto it = t.params.find(name);
  if (it == t.params.end()) {
    return std::nullopt;
  }
  try {
    std::size_t used = 0;
    const double v = std::stod(it->second, &used);
    return used == it->second.size() ? std::optional(v) : std::nullopt;
  } catch (...) {
    return std::nullopt;
  }
}

/// Decimal text for a coordinate: fixed 3 decimals, so every robot writes the same string.
inline std::string formatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

}  // namespace collbing::plans::detail
