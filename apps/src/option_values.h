// Checked parsing of the numbers given on the command line (--seed, --loss, --range,
// --max-turns): the whole text must be a number of the option's kind within its limits, so that
// "-1" is not taken as a seed of 2^64 - 1 and "nan" is not taken as a loss rate. Each returns
// the value, or nullopt with `error` saying what is wrong ("'-1' is not ...").
// The limits are documented in docs/configs.md.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "collbing/capabilities/agents_config.h"
#include "collbing/core/types.h"

namespace collbing::app {

/// Largest --max-turns (and experiment maxTurns): 10^8 turns, about 116 days simulated.
inline constexpr core::Turn kMaxTurnLimit = 100'000'000;

/// A seed: decimal digits only, at most 2^64 - 1.
std::optional<std::uint64_t> parseSeedValue(std::string_view text, std::string* error);
/// A finite decimal number in [lo, hi].
std::optional<double> parseRealIn(std::string_view text, double lo, double hi, std::string* error);
/// A whole number in [lo, hi].
std::optional<std::int64_t> parseIntegerIn(std::string_view text, std::int64_t lo, std::int64_t hi,
                                           std::string* error);

/// CLI11 check functions (empty string: accepted) for the options above.
std::string checkSeedOption(const std::string& text);
std::string checkLossOption(const std::string& text);
std::string checkRangeOption(const std::string& text);
std::string checkMaxTurnsOption(const std::string& text);

}  // namespace collbing::app
