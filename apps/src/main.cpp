// collbing: run the object construction application, validate configuration files.
// Exit codes: 0 the mission completed (or the files are valid), 1 it did not, 2 bad input.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "application.h"
#include "collbing/app/allocators.h"
#include "collbing/app/applications.h"
#include "collbing/app/scenario.h"
#include "collbing/app/simulation.h"
#include "collbing/organization/model_io.h"
#include "commands.h"
#include "option_values.h"
#include "summary_columns.h"
#include "watch.h"

namespace {

using namespace collbing;

int reportDiagnostics(const core::Diagnostics& d) {
  std::cerr << d.str();
  return 2;
}

/// The summary in the words of the run's application (`words`: its Appearance).
void printSummary(const app::RunSummary& s, const app::detail::Application::Appearance& words) {
  std::printf("%s %s after %lld turns (%.1f s simulated, %.2f s wall)\n", words.mission.c_str(),
              s.completed ? "complete" : "NOT complete", static_cast<long long>(s.turns),
              s.sim_seconds, s.wall_seconds);
  if (!s.completed) {
    std::printf("  why:             %s\n", s.reason.c_str());
  }
  std::printf("  %-17s%d of %d\n", (words.progress + ":").c_str(), s.items_done, s.items_total);
  std::printf("  tasks achieved:  %d\n", s.tasks_achieved);
  std::printf("  messages:        %llu sent, %llu copies lost\n",
              static_cast<unsigned long long>(s.messages_sent),
              static_cast<unsigned long long>(s.messages_lost));
  std::printf("  robots failed:   %d\n", s.robots_failed);
  std::printf("  overlaps:        %d (%d extra robot-turns)\n", s.overlaps, s.overlap_turns);
  std::printf("  distance:        %.1f m travelled by all robots (%s allocation)\n", s.distance_m,
              s.allocator.c_str());
  std::printf("  seed:            %llu   trace hash %016llx\n",
              static_cast<unsigned long long>(s.seed),
              static_cast<unsigned long long>(s.trace_hash));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{
      "collbing: multi-robot task allocation and object construction on a Box2D simulator"};
  cli.require_subcommand(1);
  cli.set_version_flag("--version", "collbing 0.1.0");

  app::ScenarioFiles files;
  std::string applications_help =
      "the application (mission) whose built-in files fill the ones "
      "not given:";
  for (const auto& e : app::ApplicationRegistry::builtin().entries()) {
    const bool first = &e == &app::ApplicationRegistry::builtin().entries().front();
    applications_help += " " + e.name + (first ? " (default)" : "") + ": " + e.description + ";";
  }
  applications_help.back() = '.';
  const auto addFiles = [&](CLI::App* c) {
    c->add_option("--env", files.environment, "environment file (default: built in)");
    c->add_option("--agents", files.agents, "agents file (default: built in)");
    c->add_option("--costs", files.costs, "cost-function file (default: built in)");
    c->add_option("--goals", files.goals, "GMoDS goal model (default: built in)");
    c->add_option("--roles", files.roles, "OMACS role model (default: built in)");
    c->add_option("--app", files.application, applications_help)
        ->check(CLI::IsMember(app::ApplicationRegistry::builtin().names()));
  };

  CLI::App* run =
      cli.add_subcommand("run", "run a mission headless (default: object construction)");
  addFiles(run);
  app::RunOptions options;
  std::optional<std::uint64_t> seed;
  std::optional<double> loss, range;
  std::vector<std::string> fails;
  bool json = false;
  app::FrameOptions frames;
  // Checked on the text before CLI11 converts it: "-1" is no seed, "nan" no loss rate.
  const auto checked = [](std::string (*check)(const std::string&), const char* what) {
    return CLI::Validator([check](std::string& text) { return check(text); }, what);
  };
  run->add_option("--seed", seed, "random seed (default: the environment's)")
      ->check(checked(app::checkSeedOption, "UINT64"));
  run->add_option("--loss", loss, "message loss probability per receiver")
      ->check(checked(app::checkLossOption, "[0, 1]"));
  run->add_option("--range", range, "radio range in metres (0: unlimited)")
      ->check(checked(app::checkRangeOption, "[0, 1e6]"));
  run->add_option("--fail", fails, "fail NAME at TURN, optionally recovering: NAME@TURN[-TURN]");
  run->add_option("--max-turns", options.max_turns,
                  "turn limit (default: the application's; construction: 20000 x (blocks / 7) x "
                  "(sqrt(arena area) / 20 m) x (4 / robots with ACProd or BProd), rounded up to a "
                  "thousand, at least 20000; its default scenario gets 20000)")
      ->check(checked(app::checkMaxTurnsOption, "[1, 1e8]"));
  run->add_option(
         "--stall-turns", options.stall_turns,
         "end the run (exit 1) when no block came 0.5 m closer to its place, none was "
         "found or placed, no task reached a new state and no search covered new ground for "
         "this many turns, or when nothing but the searches progressed for twice as long (at "
         "least three passes of one searcher over the search area); 0: never "
         "(default: max(3000, the plans' give-up time + 1000) = " +
             std::to_string(app::defaultStallTurns()) + ")")
      ->check(CLI::NonNegativeNumber);
  run->add_option("--trace", options.trace_path, "write a JSON-lines trace of the run");
  run->add_option("--log-dir", options.log_dir, "write per-agent allocator logs here");
  run->add_option("--threads", options.threads,
                  "threads the robots decide and act on; the results (trace, hashes, summary) "
                  "do not depend on it; the central allocator always uses 1 (default: 1)")
      ->check(CLI::Range(1, 256));
  run->add_flag("--json", json, "print the summary as one JSON object");
  std::string allocators_help = "the task allocation method:";
  for (const auto& e : app::AllocatorRegistry::builtin().entries()) {
    const bool first = &e == &app::AllocatorRegistry::builtin().entries().front();
    allocators_help += " " + e.name + (first ? " (default)" : "") + ": " + e.description + ";";
  }
  allocators_help.back() = '.';
  run->add_option("--allocator", options.allocator, allocators_help)
      ->check(CLI::IsMember(app::AllocatorRegistry::builtin().names()));
  app::addFrameOptions(*run, frames);
  app::WatchOptions watch;
  app::addWatchOptions(*run, watch);

  CLI::App* validate = cli.add_subcommand("validate", "check configuration files without running");
  std::vector<std::string> to_validate;
  validate->add_option("files", to_validate,
                       "files to check: environment, agents, cost-function, goal or role files; "
                       "with none, the built-in scenario (or the --env/... files) is checked");
  addFiles(validate);
  bool list = false;
  validate->add_flag("--list", list,
                     "list the applications, plans, cost functions and allocators the program "
                     "knows");

  CLI::App* tree = cli.add_subcommand("tree", "print a goal model's specification tree");
  std::string tree_file;
  bool dot = false;
  tree->add_option("file", tree_file, "goal model (default: built in)");
  tree->add_flag("--dot", dot, "Graphviz DOT instead of text");
  std::string tree_app;
  tree->add_option("--app", tree_app, "the application whose built-in goal model is shown")
      ->check(CLI::IsMember(app::ApplicationRegistry::builtin().names()));

  auto extra = app::addBatchCommands(cli);
  extra.push_back(app::addViewCommand(cli));
  extra.push_back(app::addScenarioCommand(cli));

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? 0 : 2;
  }

  if (validate->parsed()) {
    return app::validateCommand(files, to_validate, list);
  }
  if (tree->parsed()) {
    return app::treeCommand(tree_file, dot, tree_app);
  }
  for (const auto& e : extra) {
    if (e.command->parsed()) {
      return e.run();
    }
  }

  // run
  for (const auto& f : fails) {
    std::string error;
    auto spec = app::parseFailure(f, &error);
    if (!spec) {
      std::cerr << error << "\n";
      return 2;
    }
    options.failures.push_back(*spec);
  }
  options.seed = seed;
  options.loss = loss;
  options.range = range;
  auto load = app::loadScenario(files, seed);
  if (!load.scenario) {
    return reportDiagnostics(load.diagnostics);
  }
  if (auto unknown = app::Simulation::findUnknownRobot(*load.scenario, options.failures)) {
    const std::string where =
        files.agents.empty() ? "<built-in CollBing-Agents.xml>" : files.agents;
    std::cerr << "--fail: no agent called '" << *unknown << "' in " << where << " (agents:";
    for (const auto& a : load.scenario->agents.agents) {
      std::cerr << " " << a.name;
    }
    std::cerr << ")\n";
    return 2;
  }
  std::string watch_error;
  auto watcher = app::RunWatcher::make(watch, *load.scenario, options, &watch_error);
  if (!watcher) {
    std::cerr << watch_error << "\n";
    return 2;
  }
  app::Simulation sim(*load.scenario, options);
  std::string frame_error;
  auto recorder = app::attachFrames(sim, *load.scenario, frames, &frame_error);
  if (!frame_error.empty()) {
    std::cerr << frame_error << "\n";
    return 2;
  }
  const app::RunSummary summary = watcher->run(sim);
  if (recorder) {
    const std::string note = app::finishFrames(*recorder, frames);
    if (!note.empty()) {
      std::cerr << note << "\n";
    }
  }
  if (json) {
    std::cout << app::summaryJson(summary).dump() << "\n";
  } else {
    printSummary(summary, app::detail::makeApplication(load.scenario->application)->appearance());
  }
  if (!summary.completed && !json) {
    std::cerr << "collbing: " << summary.reason << "\n";
  }
  return summary.completed ? 0 : 1;
}
