// Writing plan parameters into the events plans raise (reading them: parameters.h, PlanArgs).
#pragma once

#include <cstdio>
#include <string>

namespace collbing::plans::detail {

/// Decimal text for a coordinate: fixed 3 decimals, so every robot writes the same string.
inline std::string formatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

}  // namespace collbing::plans::detail
