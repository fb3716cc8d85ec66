// Planning and executing the runs of a sweep on worker threads, with resume and progress.
#include "batch_run.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

namespace collbing::app {

namespace {

std::string agentList(const Scenario& s) {
  std::string out;
  for (const auto& a : s.agents.agents) {
    out += (out.empty() ? "" : " ") + a.name;
  }
  return out;
}

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) {
    return "?";
  }
  const long long s = std::llround(seconds);
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", s / 3600, (s / 60) % 60, s % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%lld:%02lld", s / 60, s % 60);
  }
  return buf;
}

}  // namespace

core::Diagnostics prepareRuns(const Sweep& sweep, const std::vector<RunSpec>& runs,
                              ScenarioCache& cache) {
  core::Diagnostics d;
  std::set<std::size_t> broken;
  std::set<std::size_t> checked;
  for (const RunSpec& run : runs) {
    const auto key = std::make_pair(run.scenario, run.key.seed);
    if (broken.count(run.scenario) != 0 || cache.count(key) != 0) {
      continue;
    }
    const ScenarioSpec& spec = sweep.scenarios[run.scenario];
    ScenarioLoad load = loadScenario(spec.files, run.key.seed);
    if (load.scenario && spec.generate) {
      GeneratorOptions g = *spec.generate;
      if (!spec.generate_seed) {
        g.seed = run.key.seed;
      }
      GeneratorResult generated = generateScenario(g);
      if (!generated.scenario) {
        d.add(
            sweep.source, spec.line,
            "scenario '" + spec.label + "': " + generated.error + " (" + describeOptions(g) + ")");
        broken.insert(run.scenario);
        continue;
      }
      load.scenario->environment = std::move(generated.scenario->environment);
      load.scenario->agents = std::move(generated.scenario->agents);
    }
    if (!load.scenario) {
      d.append(load.diagnostics);
      d.add(sweep.source, spec.line,
            "scenario '" + spec.label + "' does not load for seed " + std::to_string(run.key.seed));
      broken.insert(run.scenario);
      continue;
    }
    if (checked.insert(run.scenario).second) {
      const Scenario& s = *load.scenario;
      for (const FailureSetting& f : sweep.failures) {
        if (f.isSchedule()) {
          if (auto unknown = Simulation::findUnknownRobot(s, f.schedule)) {
            d.add(sweep.source, f.line,
                  "schedule '" + f.label + "': no agent called '" + *unknown + "' in scenario '" +
                      spec.label + "' (agents: " + agentList(s) + ")");
          }
        } else if (f.count > maxFailures(s.agents)) {
          d.add(sweep.source, f.line,
                "failure count " + f.label + ": at most " + std::to_string(maxFailures(s.agents)) +
                    " robots of scenario '" + spec.label +
                    "' can fail while every agent type keeps a living robot");
        }
      }
    }
    cache.emplace(key, std::move(*load.scenario));
  }
  return d;
}

RunPlan planRun(const Sweep& sweep, const RunSpec& run, const ScenarioCache& cache) {
  RunPlan plan{cache.at({run.scenario, run.key.seed}), RunOptions{}, {}};
  const ScenarioSpec& spec = sweep.scenarios[run.scenario];
  if (spec.shuffle_robots) {
    shuffleStarts(plan.scenario.agents, run.key.seed);
  }
  const FailureSetting& f = sweep.failures[run.failure];
  if (f.isSchedule()) {
    plan.options.failures = f.schedule;
  } else {
    std::string error;
    // prepareRuns checked the count against maxFailures, so this cannot fail.
    plan.options.failures =
        chooseFailures(plan.scenario.agents, f.count, run.key.seed, sweep.window, &error)
            .value_or(std::vector<FailureSpec>{});
  }
  plan.schedule = formatSchedule(plan.options.failures);
  plan.options.seed = run.key.seed;
  plan.options.loss = run.key.loss;
  plan.options.range = sweep.range;
  plan.options.max_turns = sweep.max_turns;
  plan.options.allocator = run.key.allocator;
  return plan;
}

ResultRow executeRun(const Sweep& sweep, const RunSpec& run, const ScenarioCache& cache,
                     int threads) {
  RunPlan plan = planRun(sweep, run, cache);
  plan.options.threads = threads;
  Simulation sim(plan.scenario, plan.options);
  ResultRow row;
  row.key = run.key;
  row.schedule = plan.schedule;
  row.summary = sim.run();
  row.summary.seed = run.key.seed;
  return row;
}

namespace {

/// Progress output: a redrawn bar on a terminal, a line per run otherwise.
class Progress {
 public:
  Progress(std::FILE* log, ProgressStyle style, int total)
      : log_(log), total_(total), start_(std::chrono::steady_clock::now()) {
    if (style == ProgressStyle::kAuto) {
      style = (log != nullptr && isatty(fileno(log)) != 0) ? ProgressStyle::kBar
                                                           : ProgressStyle::kLines;
    }
    style_ = log == nullptr ? ProgressStyle::kNone : style;
  }

  void finished(const ResultRow& row) {
    ++done_;
    if (style_ == ProgressStyle::kLines) {
      const RunSummary& s = row.summary;
      std::fprintf(log_, "[%d/%d] %s: %s, %lld turns, %.2f s wall\n", done_, total_,
                   describeKey(row.key).c_str(), s.completed ? "completed" : "NOT completed",
                   static_cast<long long>(s.turns), s.wall_seconds);
      std::fflush(log_);
    } else if (style_ == ProgressStyle::kBar) {
      draw();
    }
  }
  void failed(const RunSpec& run, const std::string& what) {
    ++done_;
    if (log_ != nullptr) {
      if (style_ == ProgressStyle::kBar) {
        std::fprintf(log_, "\r\033[K");
      }
      std::fprintf(log_, "error: %s: %s\n", describeKey(run.key).c_str(), what.c_str());
      if (style_ == ProgressStyle::kBar) {
        draw();
      }
    }
  }
  void end() {
    if (style_ == ProgressStyle::kBar && total_ > 0) {
      std::fprintf(log_, "\n");
    }
  }
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  void draw() {
    const double t = elapsed();
    const double rate = t > 0 ? done_ / t : 0.0;
    const double eta = rate > 0 ? (total_ - done_) / rate : NAN;
    constexpr int kWidth = 30;
    const int filled = total_ > 0 ? done_ * kWidth / total_ : kWidth;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, '.');
    std::fprintf(log_, "\r[%s] %d/%d  %.2f runs/s  elapsed %s  ETA %s\033[K", bar.c_str(), done_,
                 total_, rate, formatDuration(t).c_str(), formatDuration(eta).c_str());
    std::fflush(log_);
  }

  std::FILE* log_;
  ProgressStyle style_ = ProgressStyle::kNone;
  int total_;
  int done_ = 0;
  std::chrono::steady_clock::time_point start_;
};

void say(std::FILE* log, const std::string& text) {
  if (log != nullptr) {
    std::fprintf(log, "%s\n", text.c_str());
    std::fflush(log);
  }
}

BatchResult badInput(BatchResult r, core::Diagnostics d, std::FILE* log) {
  if (log != nullptr) {
    std::fprintf(log, "%s", d.str().c_str());
  }
  r.diagnostics = std::move(d);
  r.exit_code = 2;
  return r;
}

}  // namespace

BatchResult runBatch(const Sweep& sweep, const BatchOptions& options, std::FILE* log) {
  BatchResult result;
  {
    core::Diagnostics d = checkSweep(sweep, sweep.source);
    if (options.out.empty()) {
      d.add("--out", 0, "a results file is required");
    }
    if (options.resume && options.overwrite) {
      d.add("--resume", 0, "--resume keeps the file's rows, --overwrite discards them: give one");
    }
    if (options.shard.count < 1 || options.shard.index < 1 ||
        options.shard.index > options.shard.count) {
      d.add("--shard", 0, "bad shard");
    }
    if (!d.ok()) {
      return badInput(std::move(result), std::move(d), log);
    }
  }
  const std::vector<RunSpec> runs = shardRuns(expandSweep(sweep), options.shard);
  result.planned = static_cast<int>(runs.size());
  ScenarioCache cache;
  if (core::Diagnostics d = prepareRuns(sweep, runs, cache); !d.ok()) {
    return badInput(std::move(result), std::move(d), log);
  }

  // The results file: new, overwritten, or resumed.
  namespace fs = std::filesystem;
  const fs::path out_path(options.out);
  std::vector<ResultRow> rows;  // every row the file will hold
  std::error_code ec;
  const bool exists = fs::exists(out_path, ec);
  if (exists && !options.resume && !options.overwrite) {
    core::Diagnostics d;
    d.add(options.out, 0,
          "already exists (use --resume to add the missing runs, --overwrite to "
          "start again)");
    return badInput(std::move(result), std::move(d), log);
  }
  bool write_header = true;
  if (exists && options.resume) {
    std::ifstream in(out_path, std::ios::binary);
    std::ostringstream buf;
    buf << in.rdbuf();
    std::string text = buf.str();
    // A sweep killed while writing may leave a partial last line: drop it, the run is redone.
    const auto last_newline = text.rfind('\n');
    const std::size_t keep = last_newline == std::string::npos ? 0 : last_newline + 1;
    if (keep < text.size()) {
      say(log, options.out + ": dropping an incomplete last line (" +
                   std::to_string(text.size() - keep) + " bytes); that run will be redone");
      text.resize(keep);
      fs::resize_file(out_path, keep, ec);
      if (ec) {
        core::Diagnostics d;
        d.add(options.out, 0, "cannot truncate: " + ec.message());
        return badInput(std::move(result), std::move(d), log);
      }
    }
    if (!text.empty()) {
      CsvLoad load = parseCsv(text, options.out);
      if (!load.diagnostics.ok()) {
        return badInput(std::move(result), std::move(load.diagnostics), log);
      }
      rows = std::move(load.rows);
      write_header = false;
    }
  } else if (out_path.has_parent_path()) {
    fs::create_directories(out_path.parent_path(), ec);
  }

  std::vector<RunSpec> todo;
  std::set<RunKey, decltype(&canonicalLess)> done(&canonicalLess);
  for (const ResultRow& r : rows) {
    done.insert(r.key);
  }
  for (const RunSpec& run : runs) {
    if (done.count(run.key) != 0) {
      ++result.skipped;
    } else {
      todo.push_back(run);
    }
  }

  std::FILE* out = std::fopen(options.out.c_str(), write_header ? "wb" : "ab");
  if (out == nullptr) {
    core::Diagnostics d;
    d.add(options.out, 0, "cannot open for writing");
    return badInput(std::move(result), std::move(d), log);
  }
  if (write_header) {
    const std::string header = csvHeader();
    std::fwrite(header.data(), 1, header.size(), out);
    std::fflush(out);
  }

  const int run_threads = std::max(1, options.threads);
  int jobs = options.jobs > 0 ? options.jobs
                              : static_cast<int>(std::thread::hardware_concurrency()) / run_threads;
  jobs = std::clamp(jobs, 1, std::max(1, static_cast<int>(todo.size())));
  if (options.shard.count > 1 || result.skipped > 0) {
    say(log, "shard " + std::to_string(options.shard.index) + "/" +
                 std::to_string(options.shard.count) + ": " + std::to_string(runs.size()) +
                 " runs, " + std::to_string(result.skipped) + " already in " + options.out + ", " +
                 std::to_string(todo.size()) + " to run on " + std::to_string(jobs) +
                 (jobs == 1 ? " thread" : " threads"));
  } else {
    say(log, std::to_string(todo.size()) + " runs on " + std::to_string(jobs) +
                 (jobs == 1 ? " thread" : " threads"));
  }

  Progress progress(log, options.progress, static_cast<int>(todo.size()));
  std::mutex mutex;
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= todo.size()) {
        return;
      }
      try {
        ResultRow row = executeRun(sweep, todo[i], cache, run_threads);
        const std::string line = formatCsvRow(row);
        std::lock_guard lock(mutex);
        std::fwrite(line.data(), 1, line.size(), out);
        std::fflush(out);
        ++result.ran;
        result.completed += row.summary.completed ? 1 : 0;
        progress.finished(row);
        rows.push_back(std::move(row));
      } catch (const std::exception& e) {
        std::lock_guard lock(mutex);
        ++result.errors;
        progress.failed(todo[i], e.what());
      }
    }
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < jobs; ++t) {
    threads.emplace_back(worker);
  }
  for (auto& t : threads) {
    t.join();
  }
  progress.end();
  std::fclose(out);

  if (result.errors > 0) {
    say(log, std::to_string(result.errors) +
                 " runs raised errors and have no row; rerun with --resume to retry them");
    result.exit_code = 1;
    return result;
  }
  // Every run has a row: rewrite the file in canonical order (atomically).
  sortRows(rows);
  const std::string tmp = options.out + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f << formatCsv(rows);
    f.close();
    if (!f) {
      say(log, "could not write " + tmp + "; " + options.out + " keeps its rows in finish order");
      return result;
    }
  }
  fs::rename(tmp, out_path, ec);
  if (ec) {
    say(log, "could not replace " + options.out + ": " + ec.message());
  }
  say(log, std::to_string(result.ran) + " runs done in " + formatDuration(progress.elapsed()) +
               " (" + std::to_string(result.completed) + " completed), " +
               std::to_string(result.skipped) + " skipped; " + std::to_string(rows.size()) +
               " rows in " + options.out);
  return result;
}

}  // namespace collbing::app
