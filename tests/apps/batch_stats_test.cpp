// Statistics of batch results against hand computations, the table, and the gnuplot output.
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>

#include "batch_stats.h"
#include "batch_test_util.h"

using namespace collbing;
using namespace collbing::app;

namespace {

// Cell demircf/0/0: four runs, three completed in 300, 310 and 350 s after travelling 500, 520
// and 600 m (one ran out of time after 3000 m); messages 1000+2000+3000+4000 over tasks
// 18+18+18+10; overlaps 0, 1, 2, 5. Cell central/0/0: two runs, 200 and 220 s, 400 and 420 m.
// Cell demircf/1/0.5: two runs, none completed.
const char* kFixture =
    "loss,failures,seed,allocator,scenario,schedule,completed,turns,sim_seconds,tasks_achieved,"
    "messages_sent,messages_lost,robots_failed,overlaps,overlap_turns,distance_m,items_done,"
    "items_total,wall_seconds,trace_hash,world_hash,reason\n"
    "0,0,1,demircf,default,,1,3000,300,18,1000,0,0,0,0,500,7,7,0.5,0000000000000001,"
    "0000000000000001,\n"
    "0,0,2,demircf,default,,1,3100,310,18,2000,0,0,1,10,520,7,7,0.5,0000000000000002,"
    "0000000000000002,\n"
    "0,0,4,demircf,default,,0,20000,2000,10,4000,0,0,5,30,3000,3,7,0.5,0000000000000004,"
    "0000000000000004,out of turns\n"
    "0,0,3,demircf,default,,1,3500,350,18,3000,0,0,2,20,600,7,7,0.5,0000000000000003,"
    "0000000000000003,\n"
    "0,0,1,central,default,,1,2000,200,18,500,0,0,0,0,400,7,7,0.2,0000000000000005,"
    "0000000000000005,\n"
    "0,0,2,central,default,,1,2200,220,18,700,0,0,0,0,420,7,7,0.2,0000000000000006,"
    "0000000000000006,\n"
    "0.5,1,1,demircf,default,b1@200,0,20000,2000,0,900,800,1,0,0,900,0,7,1,0000000000000007,"
    "0000000000000007,out of turns\n"
    "0.5,1,2,demircf,default,ac1@300,0,20000,2000,0,1100,900,1,0,0,1100,0,7,1,"
    "0000000000000008,0000000000000008,out of turns\n";

std::vector<CellStats> fixtureCells() {
  const CsvLoad load = parseCsv(kFixture, "fixture.csv");
  INFO(load.diagnostics.str());
  REQUIRE(load.rows.size() == 8);
  return summarizeRows(load.rows);
}

}  // namespace

TEST_CASE("Student t quantiles match the published tables") {
  CHECK(studentTQuantile(0.975, 1) == doctest::Approx(12.7062047362).epsilon(1e-9));
  CHECK(studentTQuantile(0.975, 2) == doctest::Approx(4.30265272975).epsilon(1e-9));
  CHECK(studentTQuantile(0.975, 10) == doctest::Approx(2.22813885196).epsilon(1e-9));
  CHECK(studentTQuantile(0.975, 29) == doctest::Approx(2.04522964213).epsilon(1e-9));
  CHECK(studentTQuantile(0.95, 5) == doctest::Approx(2.01504837333).epsilon(1e-9));
  CHECK(studentTQuantile(0.975, 1e6) == doctest::Approx(1.95996).epsilon(1e-5));
  CHECK(studentTQuantile(0.025, 10) == doctest::Approx(-2.22813885196).epsilon(1e-9));
  CHECK(studentTQuantile(0.5, 3) == 0.0);
}

TEST_CASE("the median of an even count is the mean of the middle two") {
  CHECK(median({3.0, 1.0, 2.0}) == 2.0);
  CHECK(median({4.0, 1.0, 3.0, 2.0}) == 2.5);
  CHECK(median({7.0}) == 7.0);
}

TEST_CASE("the summary's numbers match a hand computation on a fixed CSV") {
  const auto cells = fixtureCells();
  REQUIRE(cells.size() == 3);
  // Canonical order: central before demircf, then failures, then loss.
  const CellStats& central = cells[0];
  const CellStats& base = cells[1];
  const CellStats& lossy = cells[2];
  CHECK(central.allocator == "central");
  CHECK(base.allocator == "demircf");
  CHECK(base.failures == "0");
  CHECK(lossy.failures == "1");
  CHECK(lossy.loss == 0.5);

  CHECK(base.runs == 4);
  CHECK(base.completed == 3);
  CHECK(base.completion_rate == 0.75);
  CHECK(base.rate_low == doctest::Approx(0.300642).epsilon(1e-5));  // Wilson, 3 of 4
  CHECK(base.rate_high == doctest::Approx(0.954413).epsilon(1e-5));
  REQUIRE(base.mean_time);
  CHECK(*base.mean_time == doctest::Approx(320.0));  // (300 + 310 + 350) / 3; 2000 left out
  CHECK(*base.median_time == 310.0);
  // sd = sqrt((20^2 + 10^2 + 30^2) / 2) = sqrt(700); t(0.975, 2) = 4.302653
  REQUIRE(base.time_ci);
  CHECK(*base.time_ci == doctest::Approx(4.302652729749464 * std::sqrt(700.0) / std::sqrt(3.0)));
  CHECK(*base.time_ci == doctest::Approx(65.7241).epsilon(1e-5));
  REQUIRE(base.messages_per_task);
  CHECK(*base.messages_per_task == doctest::Approx(10000.0 / 64.0));
  CHECK(base.overlaps == doctest::Approx(2.0));
  CHECK(base.overlap_turns == doctest::Approx(15.0));
  REQUIRE(base.time_ratio);
  CHECK(*base.time_ratio == doctest::Approx(320.0 / 210.0));
  // Distance: completed runs only, like the time; the 3000 m of the unfinished run is left out.
  REQUIRE(base.mean_distance);
  CHECK(*base.mean_distance == doctest::Approx(540.0));
  // sd = sqrt((40^2 + 20^2 + 60^2) / 2) = sqrt(2800)
  REQUIRE(base.distance_ci);
  CHECK(*base.distance_ci ==
        doctest::Approx(4.302652729749464 * std::sqrt(2800.0) / std::sqrt(3.0)));
  REQUIRE(base.distance_ratio);
  CHECK(*base.distance_ratio == doctest::Approx(540.0 / 410.0));

  CHECK(central.mean_time == 210.0);
  CHECK(*central.time_ci == doctest::Approx(12.7062047362 * std::sqrt(200.0) / std::sqrt(2.0)));
  CHECK_FALSE(central.time_ratio);
  CHECK(central.mean_distance == 410.0);
  CHECK_FALSE(central.distance_ratio);

  CHECK(lossy.completed == 0);
  CHECK(lossy.completion_rate == 0.0);
  CHECK(lossy.rate_low == 0.0);
  CHECK_FALSE(lossy.mean_time);
  CHECK_FALSE(lossy.median_time);
  CHECK_FALSE(lossy.time_ci);
  CHECK_FALSE(lossy.messages_per_task);  // no task achieved
  CHECK_FALSE(lossy.time_ratio);         // no central cell at loss 0.5
  CHECK_FALSE(lossy.mean_distance);      // no completed run
  CHECK_FALSE(lossy.distance_ratio);
}

TEST_CASE("each cell is compared with the central cell of the same failure setting and loss") {
  const CsvLoad load = parseCsv(kFixture, "fixture.csv");
  REQUIRE(load.rows.size() == 8);
  std::vector<ResultRow> rows = load.rows;
  // demircf/0/0.5 completes, but its only neighbours in the baseline are central/0/0 (another
  // loss) and central/1/0 (another failure setting, 100 s): neither is its match.
  ResultRow lossy = rows[0];
  lossy.key.loss = 0.5;
  lossy.summary.sim_seconds = 400;
  ResultRow failing = rows[4];
  failing.key.failures = "1";
  failing.summary.sim_seconds = 100;
  rows.push_back(lossy);
  rows.push_back(failing);
  const auto cells = summarizeRows(rows);
  for (const CellStats& c : cells) {
    CAPTURE(c.allocator + "/" + c.failures + "/" + formatReal(c.loss));
    if (c.allocator == "demircf" && c.failures == "0" && c.loss == 0.0) {
      REQUIRE(c.time_ratio);
      CHECK(*c.time_ratio == doctest::Approx(320.0 / 210.0));
    } else {
      CHECK_FALSE(c.time_ratio);
      CHECK_FALSE(c.distance_ratio);
    }
  }
}

TEST_CASE("the table shows every cell, its interval and the ratio to the baseline") {
  const auto cells = fixtureCells();
  const std::string text = formatTable(cells, false);
  CHECK(text.find("allocator  failures  loss  runs  completed") == 0);
  CHECK(text.find("time / central") != std::string::npos);
  CHECK(text.find("3 (75%)") != std::string::npos);
  CHECK(text.find("320.0 ± 65.7") != std::string::npos);
  CHECK(text.find("1.52") != std::string::npos);
  CHECK(text.find("mean m") != std::string::npos);
  CHECK(text.find("distance / central") != std::string::npos);
  CHECK(text.find("540") != std::string::npos);
  CHECK(text.find("1.32") != std::string::npos);
  CHECK(text.find("scenario") == std::string::npos);  // one scenario: no column
  const std::string md = formatTable(cells, true);
  CHECK(md.find("| allocator | failures | loss |") == 0);
  CHECK(md.find("|---|---|---:|") != std::string::npos);
  CHECK(md.find("| demircf | 1 | 0.5 | 2 | 0 (0%) | - | - | - | 0.00 | - | - | - |") !=
        std::string::npos);
  CHECK(md.find("| demircf | 0 | 0 | 4 | 3 (75%) | 310.0 | 320.0 ± 65.7 | 156 | 2.00 | 540 | "
                "1.52 | 1.32 |") != std::string::npos);
}

TEST_CASE("the side-by-side table gives each allocator's rate, ratios, messages and overlaps") {
  const auto cells = fixtureCells();
  CHECK(formatComparison(cells, true) ==
        "| failures | loss | demircf done | demircf time / central | demircf distance / central "
        "| demircf msgs/task | demircf overlaps/run | central done | central mean s | central "
        "mean m |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n"
        "| 0 | 0 | 75% | 1.52 | 1.32 | 156 | 2.00 | 100% | 210.0 | 410 |\n"
        "| 1 | 0.5 | 0% | - | - | - | 0.00 | - | - | - |\n");
}

TEST_CASE("there is no side-by-side table without the baseline or without another allocator") {
  const auto cells = fixtureCells();
  std::vector<CellStats> only_demircf;
  std::vector<CellStats> only_central;
  for (const auto& c : cells) {
    (c.allocator == "central" ? only_central : only_demircf).push_back(c);
  }
  CHECK(formatComparison(only_demircf, true).empty());
  CHECK(formatComparison(only_central, false).empty());
}

TEST_CASE("the gnuplot script draws one line per failure setting and allocator") {
  const auto cells = fixtureCells();
  const std::string script = gnuplotScript(cells, "pngcairo");
  CHECK(script.find("set terminal pngcairo") != std::string::npos);
  CHECK(script.find("set output 'completion-time.png'") != std::string::npos);
  CHECK(script.find("set output 'completion-rate.png'") != std::string::npos);
  CHECK(script.find("title \"central, 0 failures\"") != std::string::npos);
  CHECK(script.find("title \"demircf, 1 failure\"") != std::string::npos);
  CHECK(script.find("with yerrorlines") != std::string::npos);
  CHECK(script.find("dt 2 title \"central, 0 failures\"") != std::string::npos);  // dashed
  CHECK(script.find("dt 2 title \"demircf") == std::string::npos);
  const std::string data = gnuplotData(cells);
  CHECK(data.find("# demircf, 0 failures\n") != std::string::npos);
  CHECK(data.find("\n0 320 65.") != std::string::npos);
  CHECK(data.find("\n0.5 NaN NaN NaN 0 0 ") != std::string::npos);
  CHECK(data.find(" 4 3 540 ") != std::string::npos);  // runs, completed, mean distance
  CHECK(data.find(" 2 0 NaN NaN\n") != std::string::npos);
  CHECK(script.find("set output 'distance.png'") != std::string::npos);
  CHECK(script.find("):10:11 with yerrorlines") != std::string::npos);
}

TEST_CASE("plots are skipped with a note when gnuplot is missing") {
  testing::ScratchDir dir("plots-missing");
  const auto out = writePlots(fixtureCells(), dir.file("plots"), "/nonexistent/gnuplot");
  CHECK_FALSE(out.rendered);
  CHECK(out.note.find("plots skipped") != std::string::npos);
  CHECK(std::filesystem::exists(dir.file("plots/plots.gp")));
  CHECK(std::filesystem::exists(dir.file("plots/summary.dat")));
}

TEST_CASE("plots are PNG files when gnuplot is installed") {
  if (std::system("gnuplot --version >/dev/null 2>&1") != 0) {
    MESSAGE("gnuplot is not installed: nothing to check");
    return;
  }
  testing::ScratchDir dir("plots");
  const auto out = writePlots(fixtureCells(), dir.file("plots"));
  INFO(out.note);
  REQUIRE(out.rendered);
  for (const char* png :
       {"plots/completion-time.png", "plots/completion-rate.png", "plots/distance.png"}) {
    const std::string bytes = testing::slurp(dir.file(png));
    REQUIRE(bytes.size() > 1000);
    CHECK(bytes.substr(1, 3) == "PNG");
  }
}
