// The object construction application's task cost functions (seed 3.2.4), a registry of
// them by name, and the cost-function file (the seed's CollBing-CostFunctions.xml) that maps
// each specification goal to one.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "collbing/base/named_list.h"
#include "collbing/core/diagnostics.h"
#include "collbing/core/interfaces.h"

namespace collbing::app {

/// What a cost function may know about the scenario.
struct CostSettings {
  core::Vec2 building;         ///< Centre of the building site's first cell, m.
  std::uint64_t seed = 1;      ///< The run's seed (RandomCost).
  double busy_penalty = 10.0;  ///< Added (m) when the agent is busy with a task of unknown extent.
};

/// Distance (m) from the agent to the task's pickup location, the (x, y) parameters. An agent
/// already committed to a delivery pays for finishing it first: its way to that pickup, on to
/// the building, then to this pickup.
class DistanceToObjectCost final : public core::CostFunction {
 public:
  explicit DistanceToObjectCost(CostSettings s) : s_(s) {}
  double getCost(const core::Task& task, const core::CostContext& c) const override;

 private:
  CostSettings s_;
};

/// DistanceToObjectCost plus kPenalty metres: for the tasks of an upper layer that compete for the
/// same robots as a lower one (Push-object-C and Push-object-A both need an ACProd). A robot
/// takes such a task only where no lower-layer task is offered within kPenalty metres more, so
/// the lower layer, which gates the ones above it, is done first.
class UpperLayerDistanceCost final : public core::CostFunction {
 public:
  static constexpr double kPenalty = 30.0;
  explicit UpperLayerDistanceCost(CostSettings s) : distance_(s) {}
  double getCost(const core::Task& task, const core::CostContext& c) const override {
    return distance_.getCost(task, c) + kPenalty;
  }

 private:
  DistanceToObjectCost distance_;
};

/// `task` with its pickup parameters "x" and "y" set to `at` (shortest exact decimal text), for
/// pricing a task whose object is no longer where the task says it was found. A task without
/// both parameters is returned as it is.
core::Task withPickupAt(const core::Task& task, core::Vec2 at);

/// A pseudo-random cost in [0, 10) that is stable for one (seed, task, agent): the same agent
/// always bids the same on the same task, so costs in Bid and Execution messages agree.
/// Busy agents add busy_penalty.
class RandomCost final : public core::CostFunction {
 public:
  explicit RandomCost(CostSettings s) : s_(s) {}
  double getCost(const core::Task& task, const core::CostContext& c) const override;
  /// getCost's values, each task's and each agent's name hashed once (not once per pair).
  void getCosts(std::span<const core::Task* const> tasks,
                std::span<const core::CostContext> contexts, std::span<double> out) const override;

 private:
  CostSettings s_;
};

/// One cost function: the name the cost file uses, what it computes, and how to make it.
struct CostFunctionEntry {
  std::string name;
  std::string description;
  std::unique_ptr<core::CostFunction> (*make)(const CostSettings&) = nullptr;
};

/// Named cost-function factories; the cost file refers to them by name.
class CostFunctionRegistry : public base::NamedList<CostFunctionEntry> {
 public:
  using Entry = CostFunctionEntry;
  using Factory = decltype(Entry::make);
  /// The built-in cost functions: DistanceToObjectCost, RandomCost.
  static const CostFunctionRegistry& builtin();
};

/// The parsed cost-function file: specification goal name -> cost function name.
struct CostMapping {
  std::map<std::string, std::string> by_goal;
  std::map<std::string, int> line_of_goal;  ///< For diagnostics about goals.
};

struct CostMappingLoad {
  std::optional<CostMapping> mapping;
  core::Diagnostics diagnostics;
};

/// Parses a cost-function file. Unknown cost functions and goals mapped twice are errors.
CostMappingLoad parseCostMapping(std::string_view xml, std::string_view filename,
                                 const CostFunctionRegistry& registry);
CostMappingLoad loadCostMapping(const std::string& path, const CostFunctionRegistry& registry);

/// The cost function the allocators see: dispatches on Task::kind through a CostMapping. It
/// remembers its last look-up, so each simulation (thread) needs its own.
class TaskCostFunction final : public core::CostFunction {
 public:
  /// REQUIRES: every name in `mapping` is in `registry`.
  TaskCostFunction(const CostMapping& mapping, const CostFunctionRegistry& registry,
                   const CostSettings& settings);
  /// REQUIRES: task.kind is mapped (asserted; the loader checks every auctioned goal).
  double getCost(const core::Task& task, const core::CostContext& c) const override;
  /// One look-up per run of tasks of one kind; each run priced by its function's getCosts.
  void getCosts(std::span<const core::Task* const> tasks,
                std::span<const core::CostContext> contexts, std::span<double> out) const override;

 private:
  const core::CostFunction& of(const std::string& kind) const;
  std::unordered_map<std::string, const core::CostFunction*> by_goal_;
  /// Tells this instance's entry of the per-thread look-up cache from any other's (robots of
  /// one simulation may ask on several threads: RunOptions::threads).
  std::uint64_t serial_;
  std::vector<std::unique_ptr<core::CostFunction>> owned_;
};

}  // namespace collbing::app
