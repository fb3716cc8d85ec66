// Running a sweep: every run planned (scenario loaded for its seed, robots shuffled, failures
// chosen), executed on worker threads (one Simulation per thread), and appended to the CSV as
// it finishes; resume skips runs already in the file.
#pragma once

#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "batch_csv.h"
#include "batch_sweep.h"

namespace collbing::app {

/// What a run needs: its scenario (loaded for the run's seed) and options.
struct RunPlan {
  Scenario scenario;
  RunOptions options;
  std::string schedule;  ///< formatSchedule(options.failures)
};

/// Scenarios loaded per (scenario index, seed); filled by prepareRuns.
using ScenarioCache = std::map<std::pair<std::size_t, std::uint64_t>, Scenario>;

/// Loads the scenario of every run for its seed and checks what the sweep asks of it: schedules
/// name agents of the team, failure counts are possible (chooseFailures). Problems are reported
/// with the experiment file's lines where there are any, or the scenario files' own.
core::Diagnostics prepareRuns(const Sweep& sweep, const std::vector<RunSpec>& runs,
                              ScenarioCache& cache);

/// The plan of one run. REQUIRES: prepareRuns succeeded for it.
RunPlan planRun(const Sweep& sweep, const RunSpec& run, const ScenarioCache& cache);

/// Plans and runs one simulation (its robots on `threads` threads: RunOptions::threads); the
/// row has no file or line.
ResultRow executeRun(const Sweep& sweep, const RunSpec& run, const ScenarioCache& cache,
                     int threads = 1);

enum class ProgressStyle {
  kAuto,   ///< A bar when the log is a terminal, else lines.
  kBar,    ///< One line redrawn: done/total, rate, ETA.
  kLines,  ///< One line per finished run.
  kNone,
};

struct BatchOptions {
  std::string out;      ///< The results CSV.
  int jobs = 0;         ///< Runs at once; 0: hardware threads / `threads` (at least 1).
  int threads = 1;      ///< Threads of each run (RunOptions::threads); jobs x threads in all.
  bool resume = false;  ///< Keep the file's rows and run only the missing ones.
  bool overwrite = false;
  Shard shard;
  ProgressStyle progress = ProgressStyle::kAuto;
};

struct BatchResult {
  int exit_code = 0;  ///< 0 every run has a row, 1 some runs raised errors, 2 bad input.
  int planned = 0;    ///< Runs in this shard.
  int skipped = 0;    ///< Already in the file (resume).
  int ran = 0;
  int completed = 0;              ///< Of those ran, missions completed.
  int errors = 0;                 ///< Runs that threw; they have no row (rerun with --resume).
  core::Diagnostics diagnostics;  ///< Bad input (exit code 2), also written to the log.
};

/// Runs the shard of the sweep into options.out; messages and progress go to `log` (null:
/// silent). When every run has a row, the file is rewritten in canonical order.
BatchResult runBatch(const Sweep& sweep, const BatchOptions& options, std::FILE* log);

}  // namespace collbing::app
