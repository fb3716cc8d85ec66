// Batch experiments: `collbing batch`, `collbing merge`, `collbing summarize`. The logic lives in
// batch_sweep, batch_csv, batch_run and batch_stats (library collbing_batch); this file is the
// command line. Exit codes: 0 ok (for batch: every run of the slice has a row, completed or
// not), 1 some runs raised errors (batch; they have no row, --resume retries them), 2 bad input.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>

#include "batch_csv.h"
#include "batch_run.h"
#include "batch_stats.h"
#include "batch_sweep.h"
#include "collbing/app/allocators.h"
#include "collbing/app/applications.h"
#include "commands.h"
#include "option_values.h"

namespace collbing::app {

namespace {

struct BatchArgs {
  std::string experiment;
  ScenarioFiles files;
  std::string label;
  bool shuffle_robots = false;
  std::string loss, failures, seed_list, allocator, window, shard = "1/1", progress = "auto";
  std::string scenarios;  ///< --scenarios: labels to keep
  std::optional<int> seeds;
  std::optional<core::Turn> max_turns;
  std::optional<double> range;
  BatchOptions options;
  bool dry_run = false;
};

int fail(const std::string& message) {
  std::cerr << message << "\n";
  return 2;
}

/// The sweep from the experiment file and/or the command-line lists (which override the file).
std::optional<Sweep> buildSweep(const BatchArgs& a, int* code) {
  *code = 2;
  Sweep sweep;
  const bool scenario_options = !a.files.environment.empty() || !a.files.agents.empty() ||
                                !a.files.costs.empty() || !a.files.goals.empty() ||
                                !a.files.roles.empty() || !a.label.empty() || a.shuffle_robots;
  if (!a.experiment.empty()) {
    if (scenario_options) {
      fail(
          "batch: --env/--agents/--costs/--goals/--roles/--label/--shuffle-robots describe the "
          "scenario of a sweep without an experiment file; " +
          a.experiment + " has its own <scenario> elements");
      return std::nullopt;
    }
    SweepLoad load = loadExperiment(a.experiment);
    if (!load.sweep) {
      std::cerr << load.diagnostics.str();
      return std::nullopt;
    }
    sweep = std::move(*load.sweep);
    for (auto& s : sweep.scenarios) {
      s.files.application = a.files.application;
    }
  } else {
    ScenarioSpec s;
    s.files = a.files;
    s.label = a.label.empty() ? "default" : a.label;
    s.shuffle_robots = a.shuffle_robots;
    sweep.scenarios = {s};
    sweep.allocators = {AllocatorRegistry::builtin().entries().front().name};
    sweep.failures = {FailureSetting{"0", 0, {}, 0}};
    sweep.losses = {0.0};
    sweep.seeds = {1};
  }
  std::string error;
  if (!a.loss.empty()) {
    auto v = parseLossList(a.loss, "--loss", &error);
    if (!v) {
      fail(error);
      return std::nullopt;
    }
    sweep.losses = *v;
  }
  if (!a.failures.empty()) {
    auto v = parseCountList(a.failures, "--failures", &error);
    if (!v) {
      fail(error);
      return std::nullopt;
    }
    sweep.failures.clear();
    for (int c : *v) {
      sweep.failures.push_back(FailureSetting{std::to_string(c), c, {}, 0});
    }
  }
  if (a.seeds && !a.seed_list.empty()) {
    fail("batch: give --seeds N or --seed-list LIST, not both");
    return std::nullopt;
  }
  if (a.seeds) {
    sweep.seeds = firstSeeds(*a.seeds);
  }
  if (!a.seed_list.empty()) {
    auto v = parseSeedList(a.seed_list, "--seed-list", &error);
    if (!v) {
      fail(error);
      return std::nullopt;
    }
    sweep.seeds = *v;
  }
  if (!a.allocator.empty()) {
    sweep.allocators.clear();
    std::string cur;
    for (char c : a.allocator + ",") {
      if (c == ',') {
        if (!cur.empty()) {
          sweep.allocators.push_back(cur);
        }
        cur.clear();
      } else {
        cur += c;
      }
    }
  }
  if (!a.window.empty()) {
    auto w = parseWindow(a.window, &error);
    if (!w) {
      fail(error);
      return std::nullopt;
    }
    sweep.window = *w;
  }
  if (a.max_turns) {
    sweep.max_turns = *a.max_turns;
  }
  if (!a.scenarios.empty()) {
    std::vector<ScenarioSpec> kept;
    std::string cur;
    for (char c : a.scenarios + ",") {
      if (c != ',') {
        cur += c;
        continue;
      }
      const auto it = std::find_if(sweep.scenarios.begin(), sweep.scenarios.end(),
                                   [&](const ScenarioSpec& s) { return s.label == cur; });
      if (it == sweep.scenarios.end()) {
        std::string labels;
        for (const auto& s : sweep.scenarios) {
          labels += " " + s.label;
        }
        fail("--scenarios: no scenario labelled '" + cur + "' (scenarios:" + labels + ")");
        return std::nullopt;
      }
      kept.push_back(*it);
      cur.clear();
    }
    sweep.scenarios = std::move(kept);
  }
  if (a.range) {
    sweep.range = a.range;
  }
  if (auto d = checkSweep(sweep, a.experiment.empty() ? "batch" : a.experiment); !d.ok()) {
    std::cerr << d.str();
    return std::nullopt;
  }
  *code = 0;
  return sweep;
}

int runBatchCommand(BatchArgs& a) {
  int code = 0;
  auto sweep = buildSweep(a, &code);
  if (!sweep) {
    return code;
  }
  std::string error;
  const auto shard = parseShard(a.shard, &error);
  if (!shard) {
    return fail(error);
  }
  a.options.shard = *shard;
  if (a.progress == "auto") {
    a.options.progress = ProgressStyle::kAuto;
  } else if (a.progress == "bar") {
    a.options.progress = ProgressStyle::kBar;
  } else if (a.progress == "lines") {
    a.options.progress = ProgressStyle::kLines;
  } else if (a.progress == "none") {
    a.options.progress = ProgressStyle::kNone;
  } else {
    return fail("--progress '" + a.progress + "': expected auto, bar, lines or none");
  }
  if (a.dry_run) {
    const auto runs = shardRuns(expandSweep(*sweep), *shard);
    ScenarioCache cache;
    if (auto d = prepareRuns(*sweep, runs, cache); !d.ok()) {
      std::cerr << d.str();
      return 2;
    }
    std::cout << "loss,failures,seed,allocator,scenario,schedule\n";
    for (const RunSpec& r : runs) {
      const RunPlan plan = planRun(*sweep, r, cache);
      std::cout << formatReal(r.key.loss) << "," << r.key.failures << "," << r.key.seed << ","
                << r.key.allocator << "," << r.key.scenario << "," << plan.schedule << "\n";
    }
    return 0;
  }
  if (a.options.out.empty()) {
    return fail("batch: --out FILE.csv is required (or --dry-run to list the runs)");
  }
  const BatchResult r = runBatch(*sweep, a.options, stderr);
  return r.exit_code;
}

/// Reads every file (all problems reported) and merges the rows; nullopt on any problem.
std::optional<MergeResult> readAndMerge(const std::vector<std::string>& files) {
  std::vector<ResultRow> rows;
  core::Diagnostics d;
  for (const auto& f : files) {
    CsvLoad load = readCsv(f);
    d.append(load.diagnostics);
    rows.insert(rows.end(), std::make_move_iterator(load.rows.begin()),
                std::make_move_iterator(load.rows.end()));
  }
  if (!d.ok()) {
    std::cerr << d.str();
    return std::nullopt;
  }
  MergeResult merged = mergeRows(std::move(rows));
  if (!merged.diagnostics.ok()) {
    std::cerr << merged.diagnostics.str();
    return std::nullopt;
  }
  return merged;
}

}  // namespace

std::vector<ExtraCommand> addBatchCommands(CLI::App& cli) {
  std::vector<ExtraCommand> out;

  // batch
  auto args = std::make_shared<BatchArgs>();
  CLI::App* batch = cli.add_subcommand(
      "batch", "run a sweep of simulations (loss x failures x seeds) in parallel into a CSV");
  batch->add_option("experiment", args->experiment,
                    "experiment file (configs/experiments/*.xml); the list options below "
                    "override its elements");
  batch->add_option("--out,-o", args->options.out,
                    "results CSV, one row per run, written as runs "
                    "finish (rewritten in canonical order at the end)");
  batch->add_option("--loss", args->loss, "loss rates, e.g. 0,0.25,0.5,0.75");
  batch->add_option("--failures", args->failures,
                    "failure counts, e.g. 0,1,2: that many robots fail, chosen per seed");
  batch->add_option("--failure-window", args->window,
                    "turns in which per-seed failures happen, FROM-TO (default 100-1500)");
  batch->add_option("--seeds", args->seeds, "seeds 1..N")->check(CLI::Range(1, 1000000));
  batch->add_option("--seed-list", args->seed_list, "explicit seeds, e.g. 4,9");
  batch->add_option("--allocator", args->allocator,
                    "allocators, comma-separated: " + AllocatorRegistry::builtin().namesText(", "));
  batch
      ->add_option(
          "--max-turns", args->max_turns,
          "turn limit per run (default: the experiment's maxTurns, else each scenario's, as "
          "in collbing run --help)")
      ->check(CLI::Validator([](std::string& t) { return checkMaxTurnsOption(t); }, "[1, 1e8]"));
  batch->add_option("--range", args->range, "radio range in metres (0: unlimited)")
      ->check(CLI::Validator([](std::string& t) { return checkRangeOption(t); }, "[0, 1e6]"));
  batch->add_option("--scenarios", args->scenarios,
                    "run only the experiment's scenarios with these labels, e.g. r06,r12");
  batch->add_option("--env", args->files.environment, "environment file (default: built in)");
  batch->add_option("--agents", args->files.agents, "agents file (default: built in)");
  batch->add_option("--costs", args->files.costs, "cost-function file (default: built in)");
  batch->add_option("--goals", args->files.goals, "GMoDS goal model (default: built in)");
  batch->add_option("--roles", args->files.roles, "OMACS role model (default: built in)");
  batch
      ->add_option("--app", args->files.application,
                   "the application of every scenario (default: construction): " +
                       ApplicationRegistry::builtin().namesText(", "))
      ->check(CLI::IsMember(ApplicationRegistry::builtin().names()));
  batch->add_option("--label", args->label, "scenario label in the CSV (default: default)");
  batch->add_flag("--shuffle-robots", args->shuffle_robots,
                  "per seed, permute the robots' start poses");
  batch
      ->add_option("--jobs,-j", args->options.jobs,
                   "parallel runs (default: the cores / --threads, at least 1)")
      ->check(CLI::NonNegativeNumber);
  batch
      ->add_option("--threads", args->options.threads,
                   "threads each run steps its robots on; the results do not depend on it "
                   "(default: 1)")
      ->check(CLI::Range(1, 256));
  batch->add_flag("--resume", args->options.resume, "keep the rows in --out, run the missing ones");
  batch->add_flag("--overwrite", args->options.overwrite, "replace an existing --out");
  batch->add_option("--shard", args->shard, "run slice I of N (1-based) of the sweep, e.g. 3/16");
  batch->add_option("--progress", args->progress, "auto (bar on a terminal), bar, lines, none");
  batch->add_flag("--dry-run", args->dry_run, "print the runs of the slice as CSV, run nothing");
  out.push_back({batch, [args] { return runBatchCommand(*args); }});

  // merge
  auto merge_files = std::make_shared<std::vector<std::string>>();
  auto merge_out = std::make_shared<std::string>();
  CLI::App* merge = cli.add_subcommand("merge", "join batch CSVs (e.g. shards) in canonical order");
  merge->add_option("files", *merge_files, "results CSVs")->required();
  merge->add_option("--out,-o", *merge_out, "merged CSV (default: standard output)");
  out.push_back({merge, [merge_files, merge_out] {
                   auto merged = readAndMerge(*merge_files);
                   if (!merged) {
                     return 2;
                   }
                   const std::string text = formatCsv(merged->rows);
                   if (merge_out->empty() || *merge_out == "-") {
                     std::cout << text;
                   } else {
                     std::FILE* f = std::fopen(merge_out->c_str(), "wb");
                     if (f == nullptr) {
                       return fail(*merge_out + ": cannot open for writing");
                     }
                     std::fwrite(text.data(), 1, text.size(), f);
                     std::fclose(f);
                     std::cerr << "merged " << merge_files->size()
                               << " files: " << merged->rows.size() << " rows";
                     if (merged->duplicates > 0) {
                       std::cerr << " (" << merged->duplicates << " identical duplicates dropped)";
                     }
                     std::cerr << " -> " << *merge_out << "\n";
                   }
                   return 0;
                 }});

  // summarize
  auto sum_files = std::make_shared<std::vector<std::string>>();
  auto plots = std::make_shared<std::string>();
  auto markdown = std::make_shared<bool>(false);
  CLI::App* summarize = cli.add_subcommand(
      "summarize", "per-cell statistics of batch CSVs: completion rate and time, messages, plots");
  summarize->add_option("files", *sum_files, "results CSVs (merged first)")->required();
  summarize->add_option("--plots", *plots, "write gnuplot data, script and PNG plots here");
  summarize->add_flag("--markdown", *markdown, "print the table as Markdown");
  out.push_back({summarize, [sum_files, plots, markdown] {
                   auto merged = readAndMerge(*sum_files);
                   if (!merged) {
                     return 2;
                   }
                   if (merged->rows.empty()) {
                     return fail("summarize: no rows in " + sum_files->front());
                   }
                   const auto cells = summarizeRows(merged->rows);
                   std::cout << merged->rows.size() << " runs in " << cells.size()
                             << " cells. Completion time: simulated seconds, completed runs "
                                "only; mean ± half-width of the 95% Student-t interval. "
                                "Completed: count (rate). msgs/task: messages sent / tasks "
                                "achieved, all runs. overlaps/run: mean episodes of a task "
                                "executed twice at once. mean m: metres travelled by the team, "
                                "completed runs only. x / "
                             << AllocatorRegistry::builtin().baseline()
                             << ": mean over mean of the "
                             << AllocatorRegistry::builtin().baseline()
                             << " cell with the same failures and loss.\n\n";
                   std::cout << formatTable(cells, *markdown);
                   if (const std::string side = formatComparison(cells, *markdown); !side.empty()) {
                     std::cout << "\nThe allocators side by side (x / "
                               << AllocatorRegistry::builtin().baseline()
                               << ": as above; done: completion rate):\n\n"
                               << side;
                   }
                   if (!plots->empty()) {
                     const PlotOutcome p = writePlots(cells, *plots);
                     std::cout << "\n" << p.note << "\n";
                   }
                   return 0;
                 }});
  return out;
}

}  // namespace collbing::app
