// Typed attribute reading over pugixml for the collbing XML loaders, reporting every problem as
// "file:line: what is wrong" instead of throwing.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <pugixml.hpp>

#include "collbing/base/diagnostics.h"
#include "collbing/configio/numbers.h"

namespace collbing::configio {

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

  bool contains(double v) const;
};

/// "in [0, 1]", ">= 0", "< 5", "finite".
std::string describe(const Bounds& b);

/// The first element child of `doc` (a null node when there is none).
pugi::xml_node rootElement(const pugi::xml_document& doc);

class XmlReader {
 public:
  /// Reads `text` (which must outlive the reader) from the file named `file`, adding problems
  /// to `diagnostics`.
  XmlReader(std::string_view text, std::string_view file, base::Diagnostics& diagnostics)
      : text_(text), file_(file), diagnostics_(diagnostics) {}

  /// Parses the text into `doc`; on malformed XML reports it (with its line) and returns false.
  bool load(pugi::xml_document& doc);

  /// The 1-based line of `node` in the text (a binary search in the text's line starts, which
  /// the first call collects: a file of n elements costs n log n, not n squared).
  int line(const pugi::xml_node& node) const;
  /// Adds "file:line: <name>: message" at `node`.
  void error(const pugi::xml_node& node, const std::string& message);
  /// Adds "file:line: message" at `node` (the message names the element itself).
  void report(const pugi::xml_node& node, std::string message);
  /// Adds "file: message" (no line).
  void errorAtFile(const std::string& message) { diagnostics_.add(file_, 0, message); }
  base::Diagnostics& diagnostics() { return diagnostics_; }
  const std::string& file() const { return file_; }

  /// A required string attribute; reports it missing (or empty) and returns nullopt.
  std::optional<std::string> text(const pugi::xml_node& node, const char* name);

  /// A required number attribute within `bounds`.
  std::optional<double> real(const pugi::xml_node& node, const char* name, Bounds bounds);

  /// An optional number attribute: `fallback` when absent, and also (after reporting) when bad.
  double real(const pugi::xml_node& node, const char* name, double fallback, Bounds bounds);

  /// An optional integer attribute in [lo, hi]: `fallback` when absent or (after reporting) bad.
  std::int64_t integer(const pugi::xml_node& node, const char* name, std::int64_t fallback,
                       std::int64_t lo, std::int64_t hi);

  /// A required integer attribute in [lo, hi].
  std::optional<std::int64_t> integer(const pugi::xml_node& node, const char* name, std::int64_t lo,
                                      std::int64_t hi);

  /// An optional unsigned 64-bit attribute (seeds).
  std::optional<std::uint64_t> unsigned64(const pugi::xml_node& node, const char* name);

  /// Reports every attribute of `node` not in `allowed` (catches typos).
  void onlyAttributes(const pugi::xml_node& node, std::initializer_list<std::string_view> allowed);

 private:
  std::optional<double> check(const pugi::xml_node& node, const pugi::xml_attribute& a,
                              const Bounds& b);
  std::optional<std::int64_t> checkInteger(const pugi::xml_node& node, const pugi::xml_attribute& a,
                                           std::int64_t lo, std::int64_t hi);

  std::string_view text_;
  std::string file_;
  base::Diagnostics& diagnostics_;
  mutable std::vector<std::size_t> line_starts_;  ///< offsets where lines 2, 3, ... begin
  mutable bool lines_known_ = false;
};

}  // namespace collbing::configio
