// Golden completion times: every row of tests/golden/completion_times.csv is run through the
// library and must give exactly the recorded completion turn. The table changes only on purpose:
// regenerate it with tools/regenerate-golden.sh and say why in the commit message.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "collbing/app/simulation.h"

using namespace collbing;
using namespace collbing::app;

namespace {

struct Row {
  std::string name;
  std::uint64_t seed = 1;
  double loss = 0.0;
  std::vector<FailureSpec> failures;
  bool completed = false;
  core::Turn turns = 0;
};

std::vector<Row> readTable(const std::string& path = "tests/golden/completion_times.csv") {
  std::ifstream in(path);
  REQUIRE_MESSAGE(in.good(), path << " not found (run from the repo root)");
  std::vector<Row> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') {
      continue;
    }
    std::stringstream ss(line);
    std::string f[6];
    for (auto& v : f) {
      std::getline(ss, v, ',');
    }
    Row r;
    r.name = f[0];
    r.seed = std::stoull(f[1]);
    r.loss = std::stod(f[2]);
    std::stringstream fs(f[3]);
    std::string spec;
    while (fs >> spec) {
      auto parsed = parseFailure(spec, nullptr);
      REQUIRE_MESSAGE(parsed.has_value(), "bad failure spec " << spec);
      r.failures.push_back(*parsed);
    }
    r.completed = f[4] == "true";
    r.turns = std::stoll(f[5]);
    rows.push_back(std::move(r));
  }
  return rows;
}

void checkRows(std::size_t first, std::size_t count,
               const std::string& path = "tests/golden/completion_times.csv",
               const std::string& application = "") {
  const auto rows = readTable(path);
  REQUIRE(rows.size() >= (application.empty() ? 20u : 1u));
  ScenarioFiles files;
  files.application = application;
  const auto load = loadScenario(files);
  REQUIRE(load.scenario.has_value());
  for (std::size_t i = first; i < std::min(rows.size(), first + count); ++i) {
    const Row& r = rows[i];
    RunOptions o;
    o.seed = r.seed;
    o.loss = r.loss;
    o.failures = r.failures;
    o.max_turns = 20000;
    const auto s = Simulation(*load.scenario, o).run();
    CAPTURE(r.name);
    CHECK(s.completed == r.completed);
    CHECK(s.turns == r.turns);
  }
}

}  // namespace

TEST_CASE("golden completion times match the table, rows 1 to 6") {
  checkRows(0, 6);
}
TEST_CASE("golden completion times match the table, rows 7 to 12") {
  checkRows(6, 6);
}
TEST_CASE("golden completion times match the table, rows 13 to 18") {
  checkRows(12, 6);
}
TEST_CASE("golden completion times match the table, rows 19 to 24") {
  checkRows(18, 6);
}
TEST_CASE("golden completion times of the foraging application match its table") {
  checkRows(0, 100, "tests/golden/foraging_completion_times.csv", "foraging");
}
