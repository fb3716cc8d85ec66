// The summary columns, defined once: the CSV header, the row writer and parser, merge's
// comparison and the JSON summary all follow the one list.
#include <doctest/doctest.h>

#include <set>
#include <string>

#include "batch_csv.h"
#include "summary_columns.h"

using namespace collbing;
using namespace collbing::app;

namespace {

/// A value of `c` that differs from what a default RunSummary holds.
std::string otherText(const SummaryColumn& c) {
  if (std::holds_alternative<bool RunSummary::*>(c.field)) {
    return "1";
  }
  if (std::holds_alternative<std::string RunSummary::*>(c.field)) {
    return "why, \"quoted\"";
  }
  if (c.hex) {
    return "00000000000000ff";
  }
  if (std::holds_alternative<double RunSummary::*>(c.field)) {
    return "12.5";
  }
  return "42";
}

}  // namespace

TEST_CASE("the CSV's columns are the six parameters followed by every summary column") {
  const auto& csv = csvColumns();
  const auto summary = summaryColumns();
  REQUIRE(csv.size() == 6 + summary.size());
  for (std::size_t i = 0; i < summary.size(); ++i) {
    CHECK(csv[6 + i] == summary[i].name);
  }
}

TEST_CASE("the JSON summary has a key per summary column, then allocator and seed") {
  RunSummary s;
  s.reason = "stalled";
  s.allocator = "some-allocator";
  s.seed = 9;
  const auto j = summaryJson(s);
  std::vector<std::string> keys;
  for (const auto& [key, value] : j.items()) {
    keys.push_back(key);
  }
  std::vector<std::string> expected;
  for (const auto& c : summaryColumns()) {
    expected.emplace_back(c.name);
  }
  expected.insert(expected.end(), {"allocator", "seed"});
  CHECK(keys == expected);
  CHECK(j["reason"] == "stalled");
  CHECK(j["trace_hash"] == "0000000000000000");
  s.reason.clear();
  CHECK(summaryJson(s).contains("reason") == false);
}

TEST_CASE("every summary column reads back what it writes") {
  for (const auto& c : summaryColumns()) {
    CAPTURE(c.name);
    RunSummary a;
    REQUIRE(parseField(c, otherText(c), a).empty());
    CHECK_FALSE(sameField(c, a, RunSummary{}));
    RunSummary b;
    REQUIRE(parseField(c, formatField(c, a), b).empty());
    CHECK(sameField(c, a, b));
  }
}

TEST_CASE("two rows of one run conflict on any outcome column but not on wall time") {
  std::set<std::string> ignored;
  for (const auto& c : summaryColumns()) {
    ResultRow a;
    a.key = {"default", "x", "0", 0.0, 1};
    ResultRow b = a;
    REQUIRE(parseField(c, otherText(c), b.summary).empty());
    if (sameOutcome(a, b)) {
      ignored.insert(std::string(c.name));
    }
  }
  CHECK(ignored == std::set<std::string>{"wall_seconds"});
}

TEST_CASE("a summary field that cannot be read says what it should be") {
  RunSummary s;
  const auto column = [](std::string_view name) {
    for (const auto& c : summaryColumns()) {
      if (c.name == name) {
        return c;
      }
    }
    FAIL("no column " << name);
    return SummaryColumn{};
  };
  CHECK(parseField(column("completed"), "yes", s) == "1 or 0");
  CHECK(parseField(column("turns"), "-3", s) == "a whole number >= 0");
  CHECK(parseField(column("messages_sent"), "-3", s) == "a whole number >= 0");
  CHECK(parseField(column("distance_m"), "far", s) == "a number >= 0");
  CHECK(parseField(column("trace_hash"), "abc", s) == "16 hex digits");
}
