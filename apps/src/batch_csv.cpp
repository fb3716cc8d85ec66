// CSV writing, reading (RFC 4180 subset: quoted fields, doubled quotes, CRLF tolerated),
// canonical sorting and merging of batch results.
#include "batch_csv.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <map>

#include "collbing/configio/files.h"
#include "collbing/configio/numbers.h"

namespace collbing::app {

namespace {

enum Column {
  kLoss,
  kFailures,
  kSeed,
  kAllocator,
  kScenario,
  kSchedule,
  kCompleted,
  kTurns,
  kSimSeconds,
  kTasksAchieved,
  kMessagesSent,
  kMessagesLost,
  kRobotsFailed,
  kOverlaps,
  kOverlapTurns,
  kDistanceM,
  kBlocksPlaced,
  kBlocksTotal,
  kWallSeconds,
  kTraceHash,
  kWorldHash,
  kReason,
  kColumnCount
};

std::string quote(std::string_view field) {
  if (field.find_first_of(",\"\r\n") == std::string_view::npos) {
    return std::string(field);
  }
  std::string out = "\"";
  for (char c : field) {
    if (c == '"') {
      out += '"';
    }
    out += c;
  }
  out += '"';
  return out;
}

std::string hex16(std::uint64_t v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

/// A record of fields and the line it starts on.
struct Record {
  std::vector<std::string> fields;
  int line = 0;
};

/// Splits the text into records. An unterminated quote is reported at the line it opened.
std::vector<Record> splitRecords(std::string_view text, const std::string& file,
                                 core::Diagnostics& d) {
  std::vector<Record> out;
  Record cur;
  std::string field;
  int line = 1;
  cur.line = 1;
  bool in_quotes = false;
  bool quoted_field = false;
  int quote_line = 0;
  bool record_has_content = false;
  const auto endField = [&] {
    cur.fields.push_back(std::move(field));
    field.clear();
    quoted_field = false;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_quotes) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          ++i;
        } else {
          in_quotes = false;
        }
      } else {
        if (c == '\n') {
          ++line;
        }
        field += c;
      }
      continue;
    }
    if (c == '"') {
      if (!field.empty() || quoted_field) {
        d.add(file, line, "a quote inside an unquoted field (quote the whole field)");
        return {};
      }
      in_quotes = true;
      quoted_field = true;
      quote_line = line;
      record_has_content = true;
    } else if (c == ',') {
      endField();
      record_has_content = true;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') {
        ++i;
      }
      if (record_has_content || !field.empty()) {
        endField();
        out.push_back(std::move(cur));
      }
      cur = Record{};
      ++line;
      cur.line = line;
      record_has_content = false;
    } else {
      if (quoted_field) {
        d.add(file, line, "text after a closing quote (quote the whole field)");
        return {};
      }
      field += c;
      record_has_content = true;
    }
  }
  if (in_quotes) {
    d.add(file, quote_line, "a quoted field is never closed");
    return {};
  }
  if (record_has_content || !field.empty()) {
    endField();
    out.push_back(std::move(cur));
  }
  return out;
}

template <typename Int>
bool readInt(const std::string& s, Int& out) {
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return !s.empty() && ec == std::errc() && ptr == s.data() + s.size();
}

bool readHex(const std::string& s, std::uint64_t& out) {
  if (s.size() != 16) {
    return false;
  }
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out, 16);
  return ec == std::errc() && ptr == s.data() + s.size();
}

}  // namespace

const std::vector<std::string>& csvColumns() {
  static const std::vector<std::string> columns = {
      "loss",          "failures",      "seed",          "allocator",    "scenario",
      "schedule",      "completed",     "turns",         "sim_seconds",  "tasks_achieved",
      "messages_sent", "messages_lost", "robots_failed", "overlaps",     "overlap_turns",
      "distance_m",    "blocks_placed", "blocks_total",  "wall_seconds", "trace_hash",
      "world_hash",    "reason"};
  return columns;
}

std::string csvHeader() {
  std::string out;
  for (const auto& c : csvColumns()) {
    out += out.empty() ? "" : ",";
    out += c;
  }
  return out + "\n";
}

std::string formatCsvRow(const ResultRow& row) {
  const RunSummary& s = row.summary;
  std::vector<std::string> f(kColumnCount);
  f[kLoss] = formatReal(row.key.loss);
  f[kFailures] = row.key.failures;
  f[kSeed] = std::to_string(row.key.seed);
  f[kAllocator] = row.key.allocator;
  f[kScenario] = row.key.scenario;
  f[kSchedule] = row.schedule;
  f[kCompleted] = s.completed ? "1" : "0";
  f[kTurns] = std::to_string(s.turns);
  f[kSimSeconds] = formatReal(s.sim_seconds);
  f[kTasksAchieved] = std::to_string(s.tasks_achieved);
  f[kMessagesSent] = std::to_string(s.messages_sent);
  f[kMessagesLost] = std::to_string(s.messages_lost);
  f[kRobotsFailed] = std::to_string(s.robots_failed);
  f[kOverlaps] = std::to_string(s.overlaps);
  f[kOverlapTurns] = std::to_string(s.overlap_turns);
  f[kDistanceM] = formatReal(s.distance_m);
  f[kBlocksPlaced] = std::to_string(s.blocks_placed);
  f[kBlocksTotal] = std::to_string(s.blocks_total);
  f[kWallSeconds] = formatReal(s.wall_seconds);
  f[kTraceHash] = hex16(s.trace_hash);
  f[kWorldHash] = hex16(s.world_hash);
  f[kReason] = s.reason;
  std::string out;
  for (int i = 0; i < kColumnCount; ++i) {
    if (i > 0) {
      out += ',';
    }
    out += quote(f[i]);
  }
  return out + "\n";
}

CsvLoad parseCsv(std::string_view text, std::string_view filename) {
  CsvLoad out;
  const std::string file(filename);
  auto records = splitRecords(text, file, out.diagnostics);
  if (!out.diagnostics.ok()) {
    return out;
  }
  if (records.empty()) {
    out.diagnostics.add(
        file, 1, "empty file: expected the header line (" + csvHeader().substr(0, 40) + "...)");
    return out;
  }
  const auto& columns = csvColumns();
  // Header: map file position -> column.
  const Record& header = records.front();
  std::vector<int> position(kColumnCount, -1);
  for (std::size_t i = 0; i < header.fields.size(); ++i) {
    const auto it = std::find(columns.begin(), columns.end(), header.fields[i]);
    if (it == columns.end()) {
      out.diagnostics.add(file, header.line,
                          "unknown column '" + header.fields[i] + "' in the header");
      continue;
    }
    const auto c = static_cast<std::size_t>(it - columns.begin());
    if (position[c] >= 0) {
      out.diagnostics.add(file, header.line, "column '" + header.fields[i] + "' appears twice");
    }
    position[c] = static_cast<int>(i);
  }
  for (int c = 0; c < kColumnCount; ++c) {
    if (position[c] < 0) {
      std::string message = "missing column '" + columns[c] + "' in the header";
      if (c == kDistanceM) {
        message +=
            " (a results file from before distance_m was recorded: run its sweep again, the "
            "rows cannot be completed)";
      }
      out.diagnostics.add(file, header.line, message);
    }
  }
  if (!out.diagnostics.ok()) {
    return out;
  }
  for (std::size_t r = 1; r < records.size(); ++r) {
    const Record& rec = records[r];
    if (rec.fields.size() != header.fields.size()) {
      out.diagnostics.add(file, rec.line,
                          "expected " + std::to_string(header.fields.size()) + " fields, found " +
                              std::to_string(rec.fields.size()));
      continue;
    }
    const auto get = [&](int c) -> const std::string& { return rec.fields[position[c]]; };
    bool ok = true;
    const auto bad = [&](int c, const std::string& what) {
      out.diagnostics.add(file, rec.line,
                          "column '" + columns[c] + "' = \"" + get(c) + "\" is not " + what);
      ok = false;
    };
    ResultRow row;
    row.file = file;
    row.line = rec.line;
    RunSummary& s = row.summary;
    if (auto v = configio::parseReal(get(kLoss)); v && *v >= 0.0 && *v <= 1.0) {
      row.key.loss = *v;
    } else {
      bad(kLoss, "a number in [0, 1]");
    }
    row.key.failures = get(kFailures);
    if (row.key.failures.empty()) {
      bad(kFailures, "a failure setting");
    }
    if (!readInt(get(kSeed), row.key.seed)) {
      bad(kSeed, "an unsigned integer");
    }
    s.seed = row.key.seed;
    row.key.allocator = get(kAllocator);
    s.allocator = row.key.allocator;
    if (row.key.allocator.empty()) {
      bad(kAllocator, "an allocator");
    }
    row.key.scenario = get(kScenario);
    if (row.key.scenario.empty()) {
      bad(kScenario, "a scenario label");
    }
    row.schedule = get(kSchedule);
    const std::string& completed = get(kCompleted);
    if (completed == "1" || completed == "true") {
      s.completed = true;
    } else if (completed == "0" || completed == "false") {
      s.completed = false;
    } else {
      bad(kCompleted, "1 or 0");
    }
    const auto integer = [&](int c, auto& field) {
      if (!readInt(get(c), field) || field < 0) {
        bad(c, "a whole number >= 0");
      }
    };
    const auto real = [&](int c, double& field) {
      if (auto v = configio::parseReal(get(c)); v && *v >= 0.0) {
        field = *v;
      } else {
        bad(c, "a number >= 0");
      }
    };
    integer(kTurns, s.turns);
    real(kSimSeconds, s.sim_seconds);
    integer(kTasksAchieved, s.tasks_achieved);
    integer(kMessagesSent, s.messages_sent);
    integer(kMessagesLost, s.messages_lost);
    integer(kRobotsFailed, s.robots_failed);
    integer(kOverlaps, s.overlaps);
    integer(kOverlapTurns, s.overlap_turns);
    real(kDistanceM, s.distance_m);
    integer(kBlocksPlaced, s.blocks_placed);
    integer(kBlocksTotal, s.blocks_total);
    real(kWallSeconds, s.wall_seconds);
    if (!readHex(get(kTraceHash), s.trace_hash)) {
      bad(kTraceHash, "16 hex digits");
    }
    if (!readHex(get(kWorldHash), s.world_hash)) {
      bad(kWorldHash, "16 hex digits");
    }
    s.reason = get(kReason);
    if (ok) {
      out.rows.push_back(std::move(row));
    }
  }
  if (!out.diagnostics.ok()) {
    out.rows.clear();
  }
  return out;
}

CsvLoad readCsv(const std::string& path) {
  CsvLoad out;
  const std::optional<std::string> text =
      configio::readTextFile(path, out.diagnostics, "results file");
  if (!text) {
    return out;
  }
  return parseCsv(*text, path);
}

void sortRows(std::vector<ResultRow>& rows) {
  std::stable_sort(rows.begin(), rows.end(), [](const ResultRow& a, const ResultRow& b) {
    return canonicalLess(a.key, b.key);
  });
}

bool sameOutcome(const ResultRow& a, const ResultRow& b) {
  const RunSummary& x = a.summary;
  const RunSummary& y = b.summary;
  return a.key == b.key && a.schedule == b.schedule && x.completed == y.completed &&
         x.turns == y.turns && x.sim_seconds == y.sim_seconds &&
         x.tasks_achieved == y.tasks_achieved && x.messages_sent == y.messages_sent &&
         x.messages_lost == y.messages_lost && x.robots_failed == y.robots_failed &&
         x.overlaps == y.overlaps && x.overlap_turns == y.overlap_turns &&
         x.distance_m == y.distance_m && x.blocks_placed == y.blocks_placed &&
         x.blocks_total == y.blocks_total && x.seed == y.seed && x.trace_hash == y.trace_hash &&
         x.world_hash == y.world_hash && x.reason == y.reason;
}

MergeResult mergeRows(std::vector<ResultRow> rows) {
  MergeResult out;
  sortRows(rows);
  for (auto& row : rows) {
    if (!out.rows.empty() && out.rows.back().key == row.key) {
      const ResultRow& kept = out.rows.back();
      if (sameOutcome(kept, row)) {
        ++out.duplicates;
      } else {
        out.diagnostics.add(row.file, row.line,
                            "the run " + describeKey(row.key) + " is also at " + kept.file + ":" +
                                std::to_string(kept.line) + " with a different outcome");
      }
      continue;
    }
    out.rows.push_back(std::move(row));
  }
  return out;
}

std::string formatCsv(const std::vector<ResultRow>& rows) {
  std::string out = csvHeader();
  for (const auto& r : rows) {
    out += formatCsvRow(r);
  }
  return out;
}

}  // namespace collbing::app
