// Watching runs: `collbing view TRACE` (replay in the browser), `collbing run --serve` (a live
// run streamed to the same page) and the progress line of long runs on a terminal.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "collbing/app/scenario.h"
#include "collbing/app/simulation.h"
#include "commands.h"

namespace collbing::app {

/// Options of `collbing run` for watching it.
struct WatchOptions {
  std::optional<int> serve_port;   ///< --serve [PORT]: stream the run (0: any free port).
  std::string host = "127.0.0.1";  ///< --host
  bool start = false;              ///< --start: run at once instead of waiting for the page.
  double speed = 1.0;              ///< --speed: multiple of real time, 0 as fast as possible.
  double linger = -1;              ///< --linger S: serve S seconds after the run (-1: until ^C).
  bool progress = false;           ///< --progress: the progress line even off a terminal.
  bool quiet_progress = false;     ///< no progress line at all (e.g. --json)
};

void addWatchOptions(CLI::App& run, WatchOptions& options);

/// Drives one run as asked: a plain loop, with the progress line on a terminal, and with the
/// live server. Construct before the Simulation (it sets RunOptions::trace_listener).
class RunWatcher {
 public:
  /// Null with `error` set when the server cannot start.
  static std::unique_ptr<RunWatcher> make(const WatchOptions& watch, const Scenario& scenario,
                                          RunOptions& options, std::string* error);
  ~RunWatcher();
  /// Runs `sim` to its end (and, when serving, keeps serving as --linger says).
  RunSummary run(Simulation& sim);

  struct Impl;

 private:
  explicit RunWatcher(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// `collbing view TRACE.jsonl [--port P] [--host H]`.
ExtraCommand addViewCommand(CLI::App& cli);

}  // namespace collbing::app
