// Internal helper shared by the collbing XML loaders (environment, agents): typed attribute
// reading that reports every problem as "file:line: ..." instead of throwing. Not part of the
// simulator's interface; it exposes pugixml.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>

#include <pugixml.hpp>

#include "collbing/core/diagnostics.h"

namespace collbing::physics::detail {

/// An allowed interval for a number; the bounds are inclusive unless marked open.
struct Bounds {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;

  static Bounds positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Bounds nonNegative() { return {0.0, std::numeric_limits<double>::infinity()}; }
  static Bounds unit() { return {0.0, 1.0}; }
  /// [lo, hi].
  static Bounds in(double lo, double hi) { return {lo, hi}; }
  /// (0, hi].
  static Bounds positiveUpTo(double hi) { return {0.0, hi, true, false}; }
  /// [-m, m].
  static Bounds symmetric(double m) { return {-m, m}; }
  static Bounds any() { return {}; }
};

inline std::string formatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

inline std::string describe(const Bounds& b) {
  const bool has_min = std::isfinite(b.min);
  const bool has_max = std::isfinite(b.max);
  if (has_min && has_max) {
    return std::string("in ") + (b.min_open ? "(" : "[") + formatNumber(b.min) + ", " +
           formatNumber(b.max) + (b.max_open ? ")" : "]");
  }
  if (has_min) {
    return std::string(b.min_open ? "> " : ">= ") + formatNumber(b.min);
  }
  if (has_max) {
    return std::string(b.max_open ? "< " : "<= ") + formatNumber(b.max);
  }
  return "finite";
}

/// Parses all of `text` as a finite decimal number (locale independent).
inline std::optional<double> parseReal(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) {
    text.remove_prefix(1);
  }
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) {
    text.remove_suffix(1);
  }
  if (!text.empty() && text.front() == '+') {
    text.remove_prefix(1);
  }
  double value = 0.0;
  const auto* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value, std::chars_format::general);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

class XmlReader {
 public:
  XmlReader(std::string_view text, std::string_view file, core::Diagnostics& diagnostics)
      : text_(text), file_(file), diagnostics_(diagnostics) {}

  /// Parses the text into `doc`; on malformed XML reports it (with its line) and returns false.
  bool load(pugi::xml_document& doc) {
    const pugi::xml_parse_result result = doc.load_buffer(text_.data(), text_.size());
    if (!result) {
      diagnostics_.add(file_, core::lineOfOffset(text_, result.offset),
                       std::string("malformed XML: ") + result.description());
      return false;
    }
    return true;
  }

  int line(const pugi::xml_node& node) const {
    return core::lineOfOffset(text_, node.offset_debug());
  }
  void error(const pugi::xml_node& node, const std::string& message) {
    diagnostics_.add(file_, line(node), "<" + std::string(node.name()) + ">: " + message);
  }
  void errorAtFile(const std::string& message) { diagnostics_.add(file_, 0, message); }
  core::Diagnostics& diagnostics() { return diagnostics_; }
  const std::string& file() const { return file_; }

  /// A required string attribute; reports it missing (or empty) and returns nullopt.
  std::optional<std::string> text(const pugi::xml_node& node, const char* name) {
    const pugi::xml_attribute a = node.attribute(name);
    if (!a) {
      error(node, std::string("missing attribute '") + name + "'");
      return std::nullopt;
    }
    if (a.value()[0] == '\0') {
      error(node, std::string("attribute '") + name + "' is empty");
      return std::nullopt;
    }
    return std::string(a.value());
  }

  /// A required number attribute within `bounds`.
  std::optional<double> real(const pugi::xml_node& node, const char* name, Bounds bounds) {
    const pugi::xml_attribute a = node.attribute(name);
    if (!a) {
      error(node, std::string("missing attribute '") + name + "'");
      return std::nullopt;
    }
    return check(node, a, bounds);
  }

  /// An optional number attribute: `fallback` when absent, and also (after reporting) when bad.
  double real(const pugi::xml_node& node, const char* name, double fallback, Bounds bounds) {
    const pugi::xml_attribute a = node.attribute(name);
    if (!a) {
      return fallback;
    }
    return check(node, a, bounds).value_or(fallback);
  }

  /// An optional integer attribute in [lo, hi]: `fallback` when absent or (after reporting) bad.
  std::int64_t integer(const pugi::xml_node& node, const char* name, std::int64_t fallback,
                       std::int64_t lo, std::int64_t hi) {
    const pugi::xml_attribute a = node.attribute(name);
    if (!a) {
      return fallback;
    }
    return checkInteger(node, a, lo, hi).value_or(fallback);
  }

  /// A required integer attribute in [lo, hi].
  std::optional<std::int64_t> integer(const pugi::xml_node& node, const char* name, std::int64_t lo,
                                      std::int64_t hi) {
    const pugi::xml_attribute a = node.attribute(name);
    if (!a) {
      error(node, std::string("missing attribute '") + name + "'");
      return std::nullopt;
    }
    return checkInteger(node, a, lo, hi);
  }

  /// An optional unsigned 64-bit attribute (seeds).
  std::optional<std::uint64_t> unsigned64(const pugi::xml_node& node, const char* name) {
    const pugi::xml_attribute a = node.attribute(name);
    if (!a) {
      return std::nullopt;
    }
    const std::string_view v = a.value();
    std::uint64_t out = 0;
    const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
    if (v.empty() || ec != std::errc() || ptr != v.data() + v.size()) {
      error(node, std::string("attribute '") + name + "' = \"" + a.value() +
                      "\" is not an unsigned integer");
      return std::nullopt;
    }
    return out;
  }

  /// Reports every attribute of `node` not in `allowed` (catches typos).
  void onlyAttributes(const pugi::xml_node& node, std::initializer_list<std::string_view> allowed) {
    for (const pugi::xml_attribute a : node.attributes()) {
      bool ok = false;
      for (std::string_view name : allowed) {
        ok = ok || name == a.name();
      }
      if (!ok) {
        error(node, std::string("unknown attribute '") + a.name() + "'");
      }
    }
  }

 private:
  std::optional<double> check(const pugi::xml_node& node, const pugi::xml_attribute& a,
                              const Bounds& b) {
    const std::optional<double> v = parseReal(a.value());
    if (!v) {
      error(node, std::string("attribute '") + a.name() + "' = \"" + a.value() +
                      "\" is not a finite number");
      return std::nullopt;
    }
    const bool low = b.min_open ? !(*v > b.min) : !(*v >= b.min);
    const bool high = b.max_open ? !(*v < b.max) : !(*v <= b.max);
    if (low || high) {
      error(node, std::string("attribute '") + a.name() + "' = " + formatNumber(*v) + " must be " +
                      describe(b));
      return std::nullopt;
    }
    return v;
  }

  std::optional<std::int64_t> checkInteger(const pugi::xml_node& node, const pugi::xml_attribute& a,
                                           std::int64_t lo, std::int64_t hi) {
    const std::string_view v = a.value();
    std::int64_t out = 0;
    const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
    if (v.empty() || ec != std::errc() || ptr != v.data() + v.size()) {
      error(node,
            std::string("attribute '") + a.name() + "' = \"" + a.value() + "\" is not an integer");
      return std::nullopt;
    }
    if (out < lo || out > hi) {
      error(node, std::string("attribute '") + a.name() + "' = " + std::to_string(out) +
                      " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
      return std::nullopt;
    }
    return out;
  }

  std::string_view text_;
  std::string file_;
  core::Diagnostics& diagnostics_;
};

}  // namespace collbing::physics::detail
