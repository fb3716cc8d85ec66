// The results file of `collbing batch`: one CSV row per run (RFC 4180 quoting, a header line),
// read back with file:line diagnostics, sorted canonically and merged across shards.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "batch_sweep.h"
#include "collbing/app/simulation.h"
#include "collbing/core/diagnostics.h"

namespace collbing::app {

/// One run: its parameters, the failure schedule it used, and its summary.
struct ResultRow {
  RunKey key;
  std::string schedule;  ///< formatSchedule() of the failures applied ("" for none).
  RunSummary summary;    ///< seed and allocator equal the key's (one CSV column holds each).
  std::string file;      ///< Where the row was read from (empty when not read).
  int line = 0;
};

/// The column names, in file order: the parameters (loss, failures, seed, allocator, scenario),
/// the schedule, then every RunSummary field except seed and allocator (parameter columns).
const std::vector<std::string>& csvColumns();
/// The header line, ending in '\n'.
std::string csvHeader();
/// One row, ending in '\n'. Hashes as 16 hex digits, reals as their shortest exact decimal,
/// completed as 1 or 0.
std::string formatCsvRow(const ResultRow& row);

struct CsvLoad {
  std::vector<ResultRow> rows;
  core::Diagnostics diagnostics;  ///< "file:line: problem"; rows are kept only when empty.
};

/// Parses a results file. Requires the header with exactly the columns of csvColumns() (in any
/// order). Every row must have one field per column with a value of the column's type. Files
/// from before distance_m was recorded are refused (missing column), not read with a guess.
CsvLoad parseCsv(std::string_view text, std::string_view filename);
/// Reads and parses a results file; a missing file is a diagnostic.
CsvLoad readCsv(const std::string& path);

/// Sorts by the canonical run order (canonicalLess on the keys).
void sortRows(std::vector<ResultRow>& rows);
/// True when the rows describe the same run with the same outcome; wall_seconds is ignored.
bool sameOutcome(const ResultRow& a, const ResultRow& b);

struct MergeResult {
  std::vector<ResultRow> rows;    ///< Canonically sorted, one per run key.
  core::Diagnostics diagnostics;  ///< Conflicting duplicates.
  int duplicates = 0;             ///< Identical duplicates dropped.
};
/// Joins rows from several files: sorts them, drops duplicates of the same run with the same
/// outcome (keeping the first), and reports duplicates whose outcomes differ.
MergeResult mergeRows(std::vector<ResultRow> rows);

/// The whole file text for `rows` (header included).
std::string formatCsv(const std::vector<ResultRow>& rows);

}  // namespace collbing::app
