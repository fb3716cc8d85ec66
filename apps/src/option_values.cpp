#include "option_values.h"

#include <charconv>
#include <cmath>
#include <system_error>

#include "collbing/configio/numbers.h"

namespace collbing::app {

namespace {

std::optional<std::uint64_t> fail(std::string* error, std::string message) {
  if (error != nullptr) {
    *error = std::move(message);
  }
  return std::nullopt;
}

std::string quoted(std::string_view text) {
  // Long or unprintable texts are cut so the message stays one readable line.
  std::string out = "'";
  for (char c : text.substr(0, 40)) {
    out += (c >= 0x20 && c < 0x7f) ? c : '?';
  }
  return out + (text.size() > 40 ? "...'" : "'");
}

}  // namespace

std::optional<std::uint64_t> parseSeedValue(std::string_view text, std::string* error) {
  std::uint64_t v = 0;
  const bool digits = !text.empty() && text.find_first_not_of("0123456789") == text.npos;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (!digits || ec != std::errc() || ptr != text.data() + text.size()) {
    return fail(error, quoted(text) + " is not a seed (a whole number in [0, " +
                           std::to_string(UINT64_MAX) + "])");
  }
  return v;
}

std::optional<double> parseRealIn(std::string_view text, double lo, double hi, std::string* error) {
  const std::optional<double> v = configio::parseReal(text);
  if (!v || *v < lo || *v > hi) {
    if (error != nullptr) {
      *error = quoted(text) + " is not a number in [" + configio::formatNumber(lo) + ", " +
               configio::formatNumber(hi) + "]";
    }
    return std::nullopt;
  }
  return *v == 0.0 ? 0.0 : *v;  // -0 reads as 0
}

std::optional<std::int64_t> parseIntegerIn(std::string_view text, std::int64_t lo, std::int64_t hi,
                                           std::string* error) {
  std::int64_t v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || v < lo || v > hi) {
    if (error != nullptr) {
      *error = quoted(text) + " is not a whole number in [" + std::to_string(lo) + ", " +
               std::to_string(hi) + "]";
    }
    return std::nullopt;
  }
  return v;
}

std::string checkSeedOption(const std::string& text) {
  std::string error;
  return parseSeedValue(text, &error) ? std::string() : error;
}

std::string checkLossOption(const std::string& text) {
  std::string error;
  return parseRealIn(text, 0.0, 1.0, &error) ? std::string() : error;
}

std::string checkRangeOption(const std::string& text) {
  std::string error;
  return parseRealIn(text, 0.0, caps::kMaxRadioRange, &error) ? std::string() : error;
}

std::string checkMaxTurnsOption(const std::string& text) {
  std::string error;
  return parseIntegerIn(text, 1, kMaxTurnLimit, &error) ? std::string() : error;
}

}  // namespace collbing::app
