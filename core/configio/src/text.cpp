#include <charconv>
#include <cmath>
#include <system_error>

#include "collbing/configio/numbers.h"
#include "collbing/configio/text.h"

namespace collbing::configio {

namespace {

std::string_view trimAny(std::string_view text, std::string_view blanks) {
  const auto b = text.find_first_not_of(blanks);
  if (b == std::string_view::npos) {
    return {};
  }
  const auto e = text.find_last_not_of(blanks);
  return text.substr(b, e - b + 1);
}

template <typename Int>
std::optional<Int> parseWhole(std::string_view text) {
  Int out{};
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, out);
  if (text.empty() || ec != std::errc() || ptr != end) {
    return std::nullopt;
  }
  return out;
}

struct RealText {
  bool whole = false;     ///< All of the text is one decimal number.
  bool in_range = false;  ///< ... and it fits a double.
  double value = 0.0;
};

RealText readReal(std::string_view text) {
  text = trimBlanks(text);
  if (!text.empty() && text.front() == '+') {
    text.remove_prefix(1);
  }
  RealText out;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, out.value, std::chars_format::general);
  out.whole =
      !text.empty() && ptr == end && (ec == std::errc() || ec == std::errc::result_out_of_range);
  out.in_range = ec == std::errc();
  return out;
}

}  // namespace

std::string_view trimBlanks(std::string_view text) {
  return trimAny(text, " \t");
}

std::string_view trimSpace(std::string_view text) {
  return trimAny(text, " \t\r\n");
}

std::vector<std::string> splitList(std::string_view text) {
  std::vector<std::string> out;
  std::string cur;
  for (const char c : text) {
    if (c == ',' || c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      if (!cur.empty()) {
        out.push_back(cur);
        cur.clear();
      }
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) {
    out.push_back(cur);
  }
  return out;
}

std::optional<double> parseReal(std::string_view text) {
  const RealText r = readReal(text);
  if (!r.whole || !r.in_range || !std::isfinite(r.value)) {
    return std::nullopt;
  }
  return r.value;
}

bool isNonFiniteReal(std::string_view text) {
  const RealText r = readReal(text);
  return r.whole && (!r.in_range || !std::isfinite(r.value));
}

std::optional<std::int64_t> parseInteger(std::string_view text) {
  return parseWhole<std::int64_t>(text);
}

std::optional<std::uint64_t> parseUnsigned(std::string_view text) {
  return parseWhole<std::uint64_t>(text);
}

std::string formatNumber(double v) {
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 6);
  return ec == std::errc() ? std::string(buf, ptr) : std::string("?");
}

std::string formatExact(double v) {
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, ptr) : std::string("?");
}

}  // namespace collbing::configio
