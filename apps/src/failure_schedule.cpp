#include "failure_schedule.h"

namespace collbing::app {

std::optional<FailureSpec> parseFailure(std::string_view text, std::string* error) {
  const auto fail = [&](const std::string& why) -> std::optional<FailureSpec> {
    if (error != nullptr) {
      *error = "--fail '" + std::string(text) + "': " + why;
    }
    return std::nullopt;
  };
  const auto at = text.rfind('@');
  if (at == std::string_view::npos || at == 0) {
    return fail("expected NAME@TURN or NAME@TURN-RECOVERTURN");
  }
  FailureSpec f;
  f.robot = std::string(text.substr(0, at));
  const std::string_view rest = text.substr(at + 1);
  const auto dash = rest.find('-');
  const auto number = [](std::string_view s, core::Turn& out) {
    if (s.empty() || s.size() > 12) {
      return false;
    }
    core::Turn v = 0;
    for (char c : s) {
      if (c < '0' || c > '9') {
        return false;
      }
      v = v * 10 + (c - '0');
    }
    out = v;
    return true;
  };
  if (!number(rest.substr(0, dash), f.turn)) {
    return fail("the turn must be a whole number");
  }
  if (dash != std::string_view::npos) {
    core::Turn r = 0;
    if (!number(rest.substr(dash + 1), r)) {
      return fail("the recovery turn must be a whole number");
    }
    if (r <= f.turn) {
      return fail("the recovery turn must come after the failure turn");
    }
    f.recover = r;
  }
  return f;
}

}  // namespace collbing::app
