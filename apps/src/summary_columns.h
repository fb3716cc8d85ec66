// The columns of a run's summary, defined once: the JSON summary (`collbing run --json`), the
// results CSV of `collbing batch` (its writer and its parser) and `merge` (which compares two
// rows' outcomes) all go through this list. Adding a column is one entry in
// summary_columns.cpp (and the RunSummary field it names).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <variant>

#include <nlohmann/json.hpp>

#include "collbing/app/simulation.h"

namespace collbing::app {

struct SummaryColumn {
  using Field =
      std::variant<bool RunSummary::*, int RunSummary::*, core::Turn RunSummary::*,
                   std::uint64_t RunSummary::*, double RunSummary::*, std::string RunSummary::*>;
  std::string_view name;
  Field field;
  /// Written as 16 hex digits (an unsigned field).
  bool hex = false;
  /// Part of the run's outcome: two runs of one key with different values conflict in a merge.
  /// wall_seconds is not (it depends on the machine).
  bool outcome = true;
  /// The column's name in results files written before it was renamed (read, never written;
  /// empty: none): items_done was blocks_placed, items_total blocks_total.
  std::string_view former{};
};

/// Every summary column, in CSV order. The seed and the allocator are not among them: the CSV
/// holds them in its parameter columns and the JSON summary adds them after these.
std::span<const SummaryColumn> summaryColumns();

/// The CSV text of `column` in `s`: booleans as 1 or 0, reals as their shortest exact decimal.
std::string formatField(const SummaryColumn& column, const RunSummary& s);
/// Reads `text` into `column` of `s`. Returns what the text should have been ("a whole number
/// >= 0", ...), or an empty string when it was read.
std::string parseField(const SummaryColumn& column, const std::string& text, RunSummary& s);
/// Whether `a` and `b` hold the same value of `column`.
bool sameField(const SummaryColumn& column, const RunSummary& a, const RunSummary& b);
/// The JSON summary: every column (text columns only when not empty), then allocator and seed.
nlohmann::ordered_json summaryJson(const RunSummary& s);

}  // namespace collbing::app
