// Fuzzes the batch results reader; rows that load are merged and written back, and what is
// written must read back as the same rows.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "batch_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace collbing::app;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const CsvLoad load = parseCsv(text, "fuzz.csv");
  if (!load.diagnostics.ok() && !load.rows.empty()) {
    __builtin_trap();  // rows are kept only without diagnostics
  }
  if (load.rows.empty()) {
    return 0;
  }
  const MergeResult merged = mergeRows(load.rows);
  const std::string again = formatCsv(merged.rows);
  const CsvLoad reread = parseCsv(again, "again.csv");
  if (!reread.diagnostics.ok() || reread.rows.size() != merged.rows.size()) {
    __builtin_trap();
  }
  for (std::size_t i = 0; i < merged.rows.size(); ++i) {
    if (!sameOutcome(merged.rows[i], reread.rows[i])) {
      __builtin_trap();
    }
  }
  return 0;
}
