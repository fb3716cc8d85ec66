// The results CSV: round trip, quoting, canonical order, merging, and malformed files.
#include <doctest/doctest.h>

#include "batch_csv.h"
#include "batch_test_util.h"

using namespace collbing;
using namespace collbing::app;

namespace {

ResultRow makeRow(std::string failures, double loss, std::uint64_t seed,
                  std::string allocator = "demircf", std::string scenario = "default") {
  ResultRow r;
  r.key = {std::move(scenario), std::move(allocator), std::move(failures), loss, seed};
  r.summary.completed = seed % 2 == 1;
  r.summary.turns = 1000 + static_cast<core::Turn>(seed);
  r.summary.sim_seconds = r.summary.turns * 0.1;
  r.summary.tasks_achieved = 18;
  r.summary.messages_sent = 12345;
  r.summary.messages_lost = 77;
  r.summary.overlaps = 2;
  r.summary.overlap_turns = 30;
  r.summary.distance_m = 412.75 + static_cast<double>(seed);
  r.summary.items_done = 7;
  r.summary.items_total = 7;
  r.summary.wall_seconds = 0.123456789;
  r.summary.seed = seed;
  r.summary.trace_hash = 0x0123456789abcdefull + seed;
  r.summary.world_hash = 0xfedcba9876543210ull;
  return r;
}

const std::string kHeader =
    "loss,failures,seed,allocator,scenario,schedule,completed,turns,sim_seconds,tasks_achieved,"
    "messages_sent,messages_lost,robots_failed,overlaps,overlap_turns,distance_m,items_done,"
    "items_total,wall_seconds,trace_hash,world_hash,reason\n";

}  // namespace

TEST_CASE("the header lists the parameters first, then every summary field") {
  CHECK(csvHeader() == kHeader);
}

TEST_CASE("a row written and read back is the same row") {
  ResultRow r = makeRow("1", 0.25, 7);
  r.schedule = "ac1@523;b2@1201-1400";
  r.summary.completed = false;
  r.summary.sim_seconds = 305.90000000000003;
  r.summary.reason = "the mission did not complete within 20000 turns (4 of 7 blocks, \"late\")";
  const std::string text = csvHeader() + formatCsvRow(r);
  const CsvLoad load = parseCsv(text, "r.csv");
  INFO(load.diagnostics.str());
  REQUIRE(load.rows.size() == 1);
  const ResultRow& back = load.rows[0];
  CHECK(sameOutcome(back, r));
  CHECK(back.summary.wall_seconds == r.summary.wall_seconds);
  CHECK(back.summary.sim_seconds == 305.90000000000003);
  CHECK(back.summary.distance_m == 419.75);
  CHECK(back.summary.allocator == "demircf");
  CHECK(back.summary.reason == r.summary.reason);
  CHECK(back.line == 2);
  CHECK(back.file == "r.csv");
  CHECK(formatCsvRow(back) == formatCsvRow(r));
}

TEST_CASE("hashes are written as 16 hex digits and reasons with commas are quoted") {
  ResultRow r = makeRow("0", 0.0, 1);
  r.summary.trace_hash = 0xab;
  r.summary.reason = "a, b";
  const std::string line = formatCsvRow(r);
  CHECK(line.find(",00000000000000ab,") != std::string::npos);
  CHECK(line.find(",\"a, b\"\n") != std::string::npos);
  CHECK(line.rfind("0,0,1,demircf,default,,1,1001,100.10000000000001,", 0) == 0);
  CHECK(line.find(",2,30,413.75,7,7,") != std::string::npos);  // overlaps, distance, items
}

TEST_CASE("columns may come in any order but must all be present, once") {
  const std::string row = formatCsvRow(makeRow("0", 0.0, 1));
  // Same file with loss and failures swapped in header and row.
  std::string header = kHeader;
  header.replace(0, std::string("loss,failures").size(), "failures,loss");
  std::string swapped = row;
  swapped.replace(0, 4, "0,0,");
  const CsvLoad load = parseCsv(header + swapped, "s.csv");
  INFO(load.diagnostics.str());
  CHECK(load.rows.size() == 1);

  std::string missing = kHeader;
  missing.replace(missing.find(",reason"), 7, "");
  CHECK(parseCsv(missing, "m.csv").diagnostics.mentions("m.csv:1: missing column 'reason'"));
  CHECK(parseCsv("wat," + kHeader, "u.csv").diagnostics.mentions("u.csv:1: unknown column 'wat'"));
  CHECK(parseCsv("seed," + kHeader, "d.csv").diagnostics.mentions("column 'seed' appears twice"));
}

TEST_CASE("a results file with the former names blocks_placed and blocks_total still reads") {
  std::string header = kHeader;
  header.replace(header.find("items_done,items_total"), 22, "blocks_placed,blocks_total");
  ResultRow r = makeRow("0", 0.0, 1);
  r.summary.items_done = 5;
  const CsvLoad load = parseCsv(header + formatCsvRow(r), "old.csv");
  INFO(load.diagnostics.str());
  REQUIRE(load.rows.size() == 1);
  CHECK(load.rows[0].summary.items_done == 5);
  CHECK(load.rows[0].summary.items_total == 7);
  CHECK(sameOutcome(load.rows[0], r));
}

TEST_CASE("a header naming a column and its former name is refused as naming it twice") {
  std::string header = kHeader;
  header.replace(header.find(",reason"), 0, ",blocks_placed");
  const CsvLoad load = parseCsv(header, "both.csv");
  CHECK(load.diagnostics.mentions("both.csv:1: column 'blocks_placed' appears twice"));
}

TEST_CASE("a results file from before distance_m was recorded is refused with a reason") {
  std::string header = kHeader;
  header.replace(header.find(",distance_m"), 11, "");
  std::string row = formatCsvRow(makeRow("0", 0.0, 1));
  row.replace(row.find(",413.75,"), 7, "");
  const CsvLoad load = parseCsv(header + row, "old.csv");
  INFO(load.diagnostics.str());
  CHECK(load.diagnostics.mentions("old.csv:1: missing column 'distance_m' in the header"));
  CHECK(load.diagnostics.mentions("run its sweep again"));
  CHECK(load.rows.empty());
}

TEST_CASE("malformed CSVs are reported with their file and line") {
  const std::string good = formatCsvRow(makeRow("0", 0.0, 1));
  struct Case {
    std::string text;
    std::string expect;
  };
  const Case cases[] = {
      {"", "x.csv:1: empty file"},
      {kHeader + good + "0,0,2\n", "x.csv:3: expected 22 fields, found 3"},
      {kHeader + good.substr(0, good.find(",413.75")) + ",-1" + good.substr(good.find(",7,7,")),
       "x.csv:2: column 'distance_m' = \"-1\" is not a number >= 0"},
      {kHeader + "\n" + good + good.substr(0, good.find(",1001")) + ",lots" +
           good.substr(good.find(",100.1")),
       "x.csv:4: column 'turns' = \"lots\" is not a whole number"},
      {kHeader + "1.5" + good.substr(1),
       "x.csv:2: column 'loss' = \"1.5\" is not a number in [0, 1]"},
      {kHeader + good.substr(0, good.find(",0123")) + ",xyz" + good.substr(good.find(",fedc")),
       "x.csv:2: column 'trace_hash' = \"xyz\" is not 16 hex digits"},
      {kHeader + good + "0,0,3,demircf,default,,yes" + good.substr(good.find(",1001")),
       "x.csv:3: column 'completed' = \"yes\" is not 1 or 0"},
      {kHeader + good + "0,0,4,\"demircf,default\n", "x.csv:3: a quoted field is never closed"},
      {kHeader + "0,0,5,dem\"ircf" + good.substr(good.find(",default")),
       "x.csv:2: a quote inside an unquoted field"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.text);
    const CsvLoad load = parseCsv(c.text, "x.csv");
    INFO(load.diagnostics.str());
    CHECK(load.diagnostics.mentions(c.expect));
    CHECK(load.rows.empty());
  }
  CHECK(readCsv("no/such.csv").diagnostics.mentions("no/such.csv: cannot open"));
}

TEST_CASE("blank lines and CRLF line ends are accepted") {
  std::string row = formatCsvRow(makeRow("0", 0.0, 1));
  row.insert(row.size() - 1, "\r");
  std::string header = kHeader;
  header.insert(header.size() - 1, "\r");
  const CsvLoad load = parseCsv(header + "\r\n" + row + "\n", "crlf.csv");
  INFO(load.diagnostics.str());
  REQUIRE(load.rows.size() == 1);
  CHECK(load.rows[0].line == 3);
}

TEST_CASE("the canonical order sorts failure counts by value before named schedules") {
  std::vector<ResultRow> rows = {
      makeRow("b1-late", 0.0, 1),
      makeRow("10", 0.0, 1),
      makeRow("2", 0.5, 1),
      makeRow("2", 0.25, 3),
      makeRow("2", 0.25, 1),
      makeRow("0", 0.75, 2, "central"),
      makeRow("0", 0.0, 1, "demircf", "alpha"),
  };
  sortRows(rows);
  std::vector<std::string> order;
  for (const auto& r : rows) {
    order.push_back(r.key.scenario + "/" + r.key.allocator + "/" + r.key.failures + "/" +
                    formatReal(r.key.loss) + "/" + std::to_string(r.key.seed));
  }
  CHECK(order == std::vector<std::string>{"alpha/demircf/0/0/1", "default/central/0/0.75/2",
                                          "default/demircf/2/0.25/1", "default/demircf/2/0.25/3",
                                          "default/demircf/2/0.5/1", "default/demircf/10/0/1",
                                          "default/demircf/b1-late/0/1"});
}

TEST_CASE("merging sorts the rows and drops identical duplicates") {
  ResultRow a = makeRow("0", 0.5, 2);
  ResultRow b = makeRow("0", 0.0, 1);
  ResultRow a_again = a;
  a_again.summary.wall_seconds = 9.0;  // wall time is not part of the outcome
  const MergeResult m = mergeRows({a, b, a_again});
  CHECK(m.diagnostics.ok());
  CHECK(m.duplicates == 1);
  REQUIRE(m.rows.size() == 2);
  CHECK(m.rows[0].key == b.key);
  CHECK(m.rows[1].key == a.key);
}

TEST_CASE("merging reports the same run with two different outcomes") {
  ResultRow a = makeRow("0", 0.5, 2);
  a.file = "s1.csv";
  a.line = 4;
  ResultRow other = a;
  other.file = "s2.csv";
  other.line = 9;
  other.summary.turns += 1;
  const MergeResult m = mergeRows({a, other});
  INFO(m.diagnostics.str());
  ResultRow farther = a;
  farther.summary.distance_m += 0.5;
  CHECK_FALSE(sameOutcome(a, farther));
  CHECK_FALSE(mergeRows({a, farther}).diagnostics.ok());
  CHECK(
      m.diagnostics.mentions("s2.csv:9: the run scenario=default allocator=demircf failures=0 "
                             "loss=0.5 seed=2 is also at s1.csv:4 with a different outcome"));
}
