// The subcommands of the collbing program other than the run loop itself.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "collbing/app/scenario.h"
#include "collbing/app/simulation.h"

namespace CLI {
class App;
}

namespace collbing::app {

/// `collbing validate [FILE...]`: checks files (any kind, chosen by root element) or, with
/// none, the whole scenario. Prints a summary line per file; errors go to stderr. Exit 0 or 2.
int validateCommand(const ScenarioFiles& files, const std::vector<std::string>& paths, bool list);
/// `collbing tree [FILE] [--dot] [--app NAME]`: prints a goal model's specification tree (no
/// FILE: the application's built-in goal model; `application` empty: the default).
int treeCommand(const std::string& path, bool dot, const std::string& application = {});

/// A subcommand defined in its own file: registered on the program's CLI, run when parsed.
struct ExtraCommand {
  CLI::App* command = nullptr;
  /// Returns the exit code (0 ok, 1 some run did not complete, 2 bad input).
  std::function<int()> run;
};

/// `collbing batch`, `collbing merge`, `collbing summarize` (batch.cpp).
std::vector<ExtraCommand> addBatchCommands(CLI::App& cli);
/// `collbing scenario` (scenario_command.cpp).
ExtraCommand addScenarioCommand(CLI::App& cli);

/// Frame dumping options of `collbing run`.
struct FrameOptions {
  std::string dir;               ///< --frames DIR; empty: no frames.
  int every = 10;                ///< --frame-every K
  std::string size = "800x800";  ///< --frame-size WxH
  bool draw_sonar = false;       ///< --draw-sonar
  std::string video;             ///< --video FILE.mp4|.gif
};

void addFrameOptions(CLI::App& run, FrameOptions& options);

/// Writes frames while a run goes on (the implementation lives in frames.cpp).
class FrameRecorder {
 public:
  virtual ~FrameRecorder() = default;
};
/// Hooks frame writing into `sim` (nothing when options.dir is empty). On bad options or a
/// directory that cannot be created, returns null and sets `error`.
std::unique_ptr<FrameRecorder> attachFrames(Simulation& sim, const Scenario& scenario,
                                            const FrameOptions& options, std::string* error);
/// Writes the last frame and assembles the video if asked; returns a note for the user.
std::string finishFrames(FrameRecorder& recorder, const FrameOptions& options);

}  // namespace collbing::app
