// Small text helpers for configuration values.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace collbing::configio {

/// `text` without leading and trailing spaces and tabs.
std::string_view trimBlanks(std::string_view text);

/// `text` without leading and trailing whitespace (space, tab, CR, LF).
std::string_view trimSpace(std::string_view text);

/// The pieces of `text` between commas and whitespace (space, tab, CR, LF), empty ones dropped:
/// "a, b,,c" gives {"a", "b", "c"}.
std::vector<std::string> splitList(std::string_view text);

}  // namespace collbing::configio
