// CSV writing, reading (RFC 4180 subset: quoted fields, doubled quotes, CRLF tolerated),
// canonical sorting and merging of batch results.
#include "batch_csv.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <map>
#include <optional>

#include "collbing/configio/files.h"
#include "collbing/configio/numbers.h"
#include "summary_columns.h"

namespace collbing::app {

namespace {

/// The parameter columns, before the summary columns (summary_columns.h).
enum Column { kLoss, kFailures, kSeed, kAllocator, kScenario, kSchedule, kParameterCount };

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

/// The index in csvColumns() of the column a header calls `name`: its name or, for a renamed
/// summary column, its former name (SummaryColumn::former).
std::optional<std::size_t> columnNamed(const std::string& name) {
  const auto& columns = csvColumns();
  if (const auto it = std::find(columns.begin(), columns.end(), name); it != columns.end()) {
    return static_cast<std::size_t>(it - columns.begin());
  }
  const auto summary = summaryColumns();
  for (std::size_t i = 0; i < summary.size(); ++i) {
    if (!summary[i].former.empty() && summary[i].former == name) {
      return kParameterCount + i;
    }
  }
  return std::nullopt;
}

}  // namespace

const std::vector<std::string>& csvColumns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> out = {"loss",      "failures", "seed",
                                    "allocator", "scenario", "schedule"};
    for (const auto& c : summaryColumns()) {
      out.emplace_back(c.name);
    }
    return out;
  }();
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
  std::vector<std::string> f(kParameterCount);
  f[kLoss] = formatReal(row.key.loss);
  f[kFailures] = row.key.failures;
  f[kSeed] = std::to_string(row.key.seed);
  f[kAllocator] = row.key.allocator;
  f[kScenario] = row.key.scenario;
  f[kSchedule] = row.schedule;
  for (const auto& c : summaryColumns()) {
    f.push_back(formatField(c, row.summary));
  }
  std::string out;
  for (std::size_t i = 0; i < f.size(); ++i) {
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
  std::vector<int> position(columns.size(), -1);
  for (std::size_t i = 0; i < header.fields.size(); ++i) {
    const std::optional<std::size_t> found = columnNamed(header.fields[i]);
    if (!found) {
      out.diagnostics.add(file, header.line,
                          "unknown column '" + header.fields[i] + "' in the header");
      continue;
    }
    const std::size_t c = *found;
    if (position[c] >= 0) {
      out.diagnostics.add(file, header.line, "column '" + header.fields[i] + "' appears twice");
    }
    position[c] = static_cast<int>(i);
  }
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (position[c] < 0) {
      std::string message = "missing column '" + columns[c] + "' in the header";
      if (columns[c] == "distance_m") {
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
    const auto get = [&](std::size_t c) -> const std::string& { return rec.fields[position[c]]; };
    bool ok = true;
    const auto bad = [&](std::size_t c, const std::string& what) {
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
    for (std::size_t c = kParameterCount; c < columns.size(); ++c) {
      const std::string expected = parseField(summaryColumns()[c - kParameterCount], get(c), s);
      if (!expected.empty()) {
        bad(c, expected);
      }
    }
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
  if (!(a.key == b.key && a.schedule == b.schedule)) {
    return false;
  }
  for (const auto& c : summaryColumns()) {
    if (c.outcome && !sameField(c, a.summary, b.summary)) {
      return false;
    }
  }
  return true;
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
