// Running sweeps for real (short runs): expected rows, shards merged equal the whole sweep,
// resume adds only the missing rows, and the results file is protected.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>

#include "batch_run.h"
#include "batch_test_util.h"

using namespace collbing;
using namespace collbing::app;

namespace {

/// Two loss rates x two failure settings x three seeds, 120 turns each.
Sweep smallSweep() {
  Sweep s;
  s.scenarios = {ScenarioSpec{}};
  s.allocators = {"demircf"};
  s.failures = {FailureSetting{"0", 0, {}, 0}, FailureSetting{"1", 1, {}, 0}};
  s.losses = {0.0, 0.5};
  s.seeds = {1, 2, 3};
  s.window = {10, 60};
  s.max_turns = 120;
  return s;
}

BatchOptions optionsFor(const std::string& out, int jobs = 2) {
  BatchOptions o;
  o.out = out;
  o.jobs = jobs;
  o.progress = ProgressStyle::kNone;
  return o;
}

void checkSameRows(const std::vector<ResultRow>& a, const std::vector<ResultRow>& b) {
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    CAPTURE(describeKey(a[i].key));
    CHECK(sameOutcome(a[i], b[i]));
  }
}

}  // namespace

TEST_CASE("a small sweep writes one row per run in canonical order") {
  testing::ScratchDir dir("sweep");
  const Sweep sweep = smallSweep();
  const BatchResult r = runBatch(sweep, optionsFor(dir.file("out/r.csv")), nullptr);
  INFO(r.diagnostics.str());
  REQUIRE(r.exit_code == 0);
  CHECK(r.planned == 12);
  CHECK(r.ran == 12);
  CHECK(r.skipped == 0);
  const auto rows = testing::rowsOf(dir.file("out/r.csv"));
  REQUIRE(rows.size() == 12);
  const auto runs = expandSweep(sweep);
  std::vector<RunKey> expected;
  for (const auto& run : runs) {
    expected.push_back(run.key);
  }
  std::sort(expected.begin(), expected.end(), canonicalLess);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    CHECK(rows[i].key == expected[i]);
    CHECK(rows[i].summary.seed == rows[i].key.seed);
    CHECK(rows[i].summary.turns <= 120);
    CHECK(rows[i].summary.items_total == 7);
    if (rows[i].key.failures == "0") {
      CHECK(rows[i].schedule.empty());
      CHECK(rows[i].summary.robots_failed == 0);
    } else {
      CHECK(rows[i].schedule.find('@') != std::string::npos);
      CHECK(rows[i].summary.robots_failed == 1);
    }
    if (rows[i].key.loss == 0.0) {
      CHECK(rows[i].summary.messages_lost == 0);
    } else {
      CHECK(rows[i].summary.messages_lost > 0);
    }
  }
  for (const auto& row : rows) {
    CHECK(row.summary.distance_m > 0.0);  // 120 turns are enough to start moving
    CHECK(row.summary.allocator == "demircf");
  }
  // The same failure for a seed at every loss rate (a paired design).
  CHECK(rows[6].key.failures == "1");
  CHECK(rows[6].schedule == rows[9].schedule);
}

TEST_CASE("the central baseline runs the same failure schedules as DEMiR-CF") {
  testing::ScratchDir dir("central");
  Sweep sweep = smallSweep();
  sweep.allocators = {"demircf", "central"};
  sweep.losses = {0.5};
  const BatchResult r = runBatch(sweep, optionsFor(dir.file("r.csv")), nullptr);
  INFO(r.diagnostics.str());
  REQUIRE(r.exit_code == 0);
  const auto rows = testing::rowsOf(dir.file("r.csv"));
  REQUIRE(rows.size() == 12);
  // Canonical order: the six central runs first, then the same six keys under DEMiR-CF.
  for (std::size_t i = 0; i < 6; ++i) {
    const ResultRow& central = rows[i];
    const ResultRow& demircf = rows[i + 6];
    CAPTURE(describeKey(demircf.key));
    CHECK(central.key.allocator == "central");
    CHECK(central.summary.allocator == "central");
    CHECK(demircf.key.allocator == "demircf");
    CHECK(central.key.failures == demircf.key.failures);
    CHECK(central.key.seed == demircf.key.seed);
    CHECK(central.schedule == demircf.schedule);
    CHECK(central.summary.distance_m > 0.0);
  }
}

TEST_CASE("the same sweep run as two shards and merged equals the whole sweep row for row") {
  testing::ScratchDir dir("shards");
  const Sweep sweep = smallSweep();
  REQUIRE(runBatch(sweep, optionsFor(dir.file("whole.csv"), 2), nullptr).exit_code == 0);
  BatchOptions one = optionsFor(dir.file("s1.csv"), 1);
  one.shard = {1, 2};
  BatchOptions two = optionsFor(dir.file("s2.csv"), 2);
  two.shard = {2, 2};
  const BatchResult r1 = runBatch(sweep, one, nullptr);
  const BatchResult r2 = runBatch(sweep, two, nullptr);
  CHECK(r1.ran == 6);
  CHECK(r2.ran == 6);
  auto shard_rows = testing::rowsOf(dir.file("s2.csv"));
  const auto first = testing::rowsOf(dir.file("s1.csv"));
  shard_rows.insert(shard_rows.end(), first.begin(), first.end());
  const MergeResult merged = mergeRows(shard_rows);
  CHECK(merged.diagnostics.ok());
  CHECK(merged.duplicates == 0);
  checkSameRows(merged.rows, testing::rowsOf(dir.file("whole.csv")));
}

TEST_CASE("a resumed sweep adds only the missing rows") {
  testing::ScratchDir dir("resume");
  const Sweep sweep = smallSweep();
  const std::string path = dir.file("r.csv");
  REQUIRE(runBatch(sweep, optionsFor(path), nullptr).exit_code == 0);
  const auto whole = testing::rowsOf(path);
  REQUIRE(whole.size() == 12);

  // Keep rows 0, 3, 4 and 11; mark the kept ones so that a rerun would be noticed.
  std::vector<ResultRow> kept = {whole[0], whole[3], whole[4], whole[11]};
  for (auto& r : kept) {
    r.summary.wall_seconds = 1234.5;
  }
  testing::spit(path, formatCsv(kept) + "0.5,1,2,demircf,def");  // and a torn last line
  BatchOptions resume = optionsFor(path);
  resume.resume = true;
  const BatchResult r = runBatch(sweep, resume, nullptr);
  INFO(r.diagnostics.str());
  REQUIRE(r.exit_code == 0);
  CHECK(r.skipped == 4);
  CHECK(r.ran == 8);
  const auto after = testing::rowsOf(path);
  checkSameRows(after, whole);
  CHECK(std::count_if(after.begin(), after.end(), [](const ResultRow& row) {
          return row.summary.wall_seconds == 1234.5;
        }) == 4);

  // Nothing left to do.
  const BatchResult again = runBatch(sweep, resume, nullptr);
  CHECK(again.skipped == 12);
  CHECK(again.ran == 0);
}

TEST_CASE("an existing results file is kept unless resumed or overwritten") {
  testing::ScratchDir dir("protect");
  const std::string path = dir.file("r.csv");
  testing::spit(path, "precious\n");
  Sweep sweep = smallSweep();
  sweep.seeds = {1};
  sweep.losses = {0.0};
  sweep.failures = {FailureSetting{"0", 0, {}, 0}};
  const BatchResult r = runBatch(sweep, optionsFor(path), nullptr);
  CHECK(r.exit_code == 2);
  CHECK(r.diagnostics.mentions("already exists"));
  CHECK(testing::slurp(path) == "precious\n");

  BatchOptions resume = optionsFor(path);
  resume.resume = true;
  const BatchResult bad = runBatch(sweep, resume, nullptr);
  CHECK(bad.exit_code == 2);
  CHECK(bad.diagnostics.mentions("r.csv:1: unknown column 'precious'"));

  BatchOptions overwrite = optionsFor(path);
  overwrite.overwrite = true;
  CHECK(runBatch(sweep, overwrite, nullptr).exit_code == 0);
  CHECK(testing::rowsOf(path).size() == 1);
}

TEST_CASE("a sweep with bad input runs nothing and says why") {
  testing::ScratchDir dir("bad");
  Sweep sweep = smallSweep();
  sweep.allocators = {"greedy"};
  const BatchResult r = runBatch(sweep, optionsFor(dir.file("r.csv")), nullptr);
  CHECK(r.exit_code == 2);
  CHECK(r.diagnostics.mentions("unknown allocator 'greedy'"));
  CHECK_FALSE(std::filesystem::exists(dir.file("r.csv")));

  sweep = smallSweep();
  sweep.scenarios[0].files.environment = "no/such/environment.xml";
  const BatchResult missing = runBatch(sweep, optionsFor(dir.file("r.csv")), nullptr);
  CHECK(missing.exit_code == 2);
  CHECK(missing.diagnostics.mentions("no/such/environment.xml"));
  CHECK_FALSE(std::filesystem::exists(dir.file("r.csv")));
}

namespace {

/// Runs the row of `experiment` with these scenario label, allocator (the file's or another,
/// as `--allocator` gives it), failure setting, loss and seed, as `collbing batch` does (robots
/// shuffled, failures chosen per seed).
ResultRow runRow(const std::string& experiment, const RunKey& key) {
  const auto load = loadExperiment(experiment);
  REQUIRE(load.sweep);
  Sweep sweep = *load.sweep;
  sweep.allocators = {key.allocator};
  const auto runs = expandSweep(sweep);
  const auto run = std::find_if(runs.begin(), runs.end(), [&](const RunSpec& r) {
    return r.key.scenario == key.scenario && r.key.allocator == key.allocator &&
           r.key.failures == key.failures && r.key.loss == key.loss && r.key.seed == key.seed;
  });
  REQUIRE(run != runs.end());
  ScenarioCache cache;
  REQUIRE(prepareRuns(sweep, {*run}, cache).ok());
  return executeRun(sweep, *run, cache);
}

}  // namespace

TEST_CASE(
    "sweep rows whose finder died with its report, or whose report was lost, complete: the "
    "block is reported again") {
  struct Row {
    const char* experiment;
    RunKey key;
    const char* schedule;
    int blocks;
  };
  const std::vector<Row> rows{
      {"configs/experiments/random-placement.xml", {"random", "cbba", "1", 0.75, 9}, "ac2@142", 7},
      // scale.xml's allocators are DEMiR-CF and the baseline; the sweep adds CBBA by --allocator.
      {"configs/experiments/scale.xml", {"r06", "cbba", "2", 0.75, 9}, "ac2@142;searcher1@464", 7},
  };
  for (const Row& r : rows) {
    const ResultRow row = runRow(r.experiment, r.key);
    INFO(r.experiment << " " << r.key.scenario << " " << r.key.allocator << " seed " << r.key.seed
                      << ": " << row.summary.turns << " turns; " << row.summary.reason);
    CHECK(row.schedule == r.schedule);
    CHECK(row.summary.completed);
    CHECK(row.summary.items_done == r.blocks);
  }
}
