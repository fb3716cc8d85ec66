// A sweep of runs for `collbing batch`: its dimensions (scenarios, allocators, failure
// settings, loss rates, seeds), read from an experiment file or from command-line lists,
// expanded into runs in a fixed order, and cut into deterministic shards for a cluster.
#pragma once

#include <compare>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "collbing/app/construction/generator.h"
#include "collbing/app/scenario.h"
#include "collbing/app/simulation.h"
#include "collbing/capabilities/agents_config.h"
#include "collbing/core/diagnostics.h"
#include "collbing/core/types.h"

namespace collbing::app {

/// One scenario of a sweep: its configuration files (empty = built in) and how it is varied.
struct ScenarioSpec {
  std::string label = "default";
  ScenarioFiles files;
  /// Per seed, permute the robots' start poses among themselves (the set of start poses stays,
  /// so the start is always valid; who starts where changes).
  bool shuffle_robots = false;
  /// A generated environment and team (<generate .../>) instead of files.environment and
  /// files.agents. Its seed is the run's seed unless `generate_seed` fixes it.
  std::optional<GeneratorOptions> generate;
  bool generate_seed = false;
  int line = 0;  ///< Line of its <scenario> element (0 from the command line).
};

/// A failure setting: either `count` robots chosen per seed (chooseFailures) or a fixed schedule.
struct FailureSetting {
  std::string label;  ///< The count ("0", "1", ...) or the schedule's name.
  int count = 0;      ///< Used when `schedule` is empty.
  std::vector<FailureSpec> schedule;
  int line = 0;
  bool isSchedule() const { return !schedule.empty(); }
};

/// Where per-seed failures happen: turns uniform in [from, to], both inclusive.
struct FailureWindow {
  core::Turn from = 100;
  core::Turn to = 1500;
};

struct Sweep {
  std::string name = "sweep";
  std::string source = "command line";  ///< The experiment file, for diagnostics.
  std::vector<ScenarioSpec> scenarios;
  std::vector<std::string> allocators;  ///< Names of AllocatorRegistry::builtin().
  std::vector<FailureSetting> failures;
  std::vector<double> losses;
  std::vector<std::uint64_t> seeds;
  FailureWindow window;
  /// Turn limit of every run; default: each scenario's defaultMaxTurns.
  std::optional<core::Turn> max_turns;
  std::optional<double> range;  ///< Radio range for every run (default: the agents file's).
};

/// The parameters that identify a run: the key of a CSV row (`--resume`, merge).
struct RunKey {
  std::string scenario;
  std::string allocator;
  std::string failures;
  double loss = 0.0;
  std::uint64_t seed = 0;
  bool operator==(const RunKey&) const = default;
};

/// The canonical order of runs: scenario, allocator, failure setting (counts by value before
/// named schedules, names alphabetically), loss, seed. merge and summarize sort by it.
std::weak_ordering compareKeys(const RunKey& a, const RunKey& b);
inline bool canonicalLess(const RunKey& a, const RunKey& b) {
  return compareKeys(a, b) < 0;
}
/// "scenario=default allocator=NAME failures=1 loss=0.25 seed=7", for messages.
std::string describeKey(const RunKey& key);

/// One run of an expanded sweep.
struct RunSpec {
  RunKey key;
  std::size_t scenario = 0;  ///< Index into Sweep::scenarios.
  std::size_t failure = 0;   ///< Index into Sweep::failures.
};

/// Every run of the sweep, in expansion order: scenarios, then allocators, failure settings,
/// losses and seeds, the last varying fastest. The order is part of the shard contract.
std::vector<RunSpec> expandSweep(const Sweep& sweep);

/// Shard I of N (1-based): runs whose expansion index i has i % N == I - 1. Round robin, so
/// every shard gets a similar mix of cheap and expensive settings.
struct Shard {
  int index = 1;
  int count = 1;
};
/// Parses "I/N" with 1 <= I <= N.
std::optional<Shard> parseShard(std::string_view text, std::string* error);
std::vector<RunSpec> shardRuns(const std::vector<RunSpec>& runs, Shard shard);

/// Checks a sweep for problems that would stop it: empty dimensions, duplicate values or
/// labels, unknown allocators. Reported as `where: problem` (file:line for experiment files).
core::Diagnostics checkSweep(const Sweep& sweep, std::string_view where);

/// Chooses `count` robots to fail for `seed`, with the stream
/// Rng(Rng::deriveSeed(seed, "failures")): one at a time, uniformly among the robots that are
/// still alive and whose agent type has another living robot (so every agent type keeps at least
/// one robot), each at a turn uniform in the window. Sorted by turn, then name. nullopt (and
/// `error`) when fewer than `count` robots can fail under that rule.
std::optional<std::vector<FailureSpec>> chooseFailures(const caps::AgentsConfig& agents, int count,
                                                       std::uint64_t seed, FailureWindow window,
                                                       std::string* error);

/// The largest failure count the rule of chooseFailures allows for this team.
int maxFailures(const caps::AgentsConfig& agents);

/// Permutes the start poses (position and heading) among the agents, with the stream
/// Rng(Rng::deriveSeed(seed, "placement")) (Fisher-Yates).
void shuffleStarts(caps::AgentsConfig& agents, std::uint64_t seed);

/// "ac1@523;b2@1201-1400": a schedule as written to the CSV (empty for none).
std::string formatSchedule(const std::vector<FailureSpec>& schedule);

/// List parsers for the command line; each accepts comma- or space-separated values and sets
/// `error` ("--loss: '0.x' is not a number in [0, 1]") on the first bad one.
std::optional<std::vector<double>> parseLossList(std::string_view text, std::string_view option,
                                                 std::string* error);
std::optional<std::vector<int>> parseCountList(std::string_view text, std::string_view option,
                                               std::string* error);
std::optional<std::vector<std::uint64_t>> parseSeedList(std::string_view text,
                                                        std::string_view option,
                                                        std::string* error);
/// "FROM-TO" with 0 <= FROM <= TO.
std::optional<FailureWindow> parseWindow(std::string_view text, std::string* error);
/// Seeds 1..count.
std::vector<std::uint64_t> firstSeeds(int count);

/// The shortest decimal that reads back as exactly `value` ("0.25", "1e-05").
std::string formatReal(double value);

struct SweepLoad {
  std::optional<Sweep> sweep;
  core::Diagnostics diagnostics;
};

/// Parses an experiment file (format: docs/experiments.md). Relative scenario file paths are
/// taken relative to `base_dir` (the file's folder). Never throws on bad input; every problem
/// is reported as `filename:line: <element>: problem`.
SweepLoad parseExperiment(std::string_view xml, std::string_view filename,
                          const std::string& base_dir);
/// Reads and parses an experiment file; a missing file is a diagnostic.
SweepLoad loadExperiment(const std::string& path);

}  // namespace collbing::app
