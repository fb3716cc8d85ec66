// DPTSS module (seed 2.3.3.5): Dynamic Priority-based Task Selection. Four steps:
// getEligibleTasks, generateCriticalTaskList, generateRoughSchedule, generatePriorityList.
// The first entry of the priority list is this agent's optimum task.
#pragma once

#include <vector>

#include "allocation.h"
#include "collbing/core/config.h"
#include "context.h"
#include "model.h"

namespace collbing::core::detail {

struct EligibleTask {
  const TaskModel* model = nullptr;
  double cost = 0.0;  ///< This agent's cost.
};

struct CriticalTask {
  const TaskModel* model = nullptr;
  double cost = 0.0;
};

struct ScheduledTask {
  const TaskModel* model = nullptr;
  AgentId agent;      ///< Tentative executor in the rough schedule.
  double cost = 0.0;  ///< That agent's estimated cost.
  bool critical = false;
};

struct Selection {
  enum class Kind {
    kNone,            ///< Nothing eligible.
    kKeep,            ///< The optimum is the task already under this agent's auction.
    kExecuteAwarded,  ///< The optimum was awarded to this agent: execute without auction.
    kAuction,         ///< The optimum is free: auction it.
  };
  Kind kind = Kind::kNone;
  const TaskModel* task = nullptr;
  double cost = 0.0;
};

class Dptss {
 public:
  Dptss(const Context& ctx, const ModelManager& models, const AuctionManager& auctions,
        DptssConfig config = {});

  /// Tasks this agent may take: not achieved, not local, not excluded, capable, enough
  /// resource capacity, and free (Available/Uncertain), awarded to it, or under its auction.
  std::vector<EligibleTask> getEligibleTasks() const;
  /// Eligible free tasks that no other live agent this agent knows is capable of: only this
  /// agent can do them, so the rough schedule gives them to it first.
  std::vector<CriticalTask> generateCriticalTaskList(const std::vector<EligibleTask>& e) const;
  /// A tentative one-task-per-agent allocation of the free eligible tasks among this agent and
  /// the idle agents it knows, by estimated cost (cost functions see each agent's reported
  /// location), critical tasks first.
  /// `until_self`: stop once this agent has its task (all that selectTask needs).
  /// With config.schedule_tasks (k) only this agent's k cheapest free tasks, and with
  /// config.schedule_agents (m) only the m nearest idle agents, are paired (critical tasks are
  /// not cut).
  std::vector<ScheduledTask> generateRoughSchedule(const std::vector<EligibleTask>& e,
                                                   const std::vector<CriticalTask>& c,
                                                   bool until_self = false) const;
  /// This agent's candidates, best first: AWARDED tasks before FREE ones; among FREE, tasks the
  /// rough schedule gives this agent before the others; within each group, lowest cost, then id.
  /// The first entry of generatePriorityList(e, schedule) (e not empty), without the sort.
  ScheduledTask bestPriority(const std::vector<EligibleTask>& e,
                             const std::vector<ScheduledTask>& schedule) const;
  std::vector<ScheduledTask> generatePriorityList(const std::vector<EligibleTask>& e,
                                                  const std::vector<ScheduledTask>& s) const;
  /// The eligible tasks awarded to this agent or under its own open auction.
  std::vector<EligibleTask> committedEligibleTasks() const;
  /// Runs the four steps and says what to do.
  Selection selectTask() const;

 private:
  /// Calls f(group, eligible task) for every eligible task with its priority group (dptss.cpp).
  template <class F>
  void rank(const std::vector<EligibleTask>& e, const std::vector<ScheduledTask>& schedule,
            F&& f) const;
  const Context& ctx_;
  const ModelManager& models_;
  const AuctionManager& auctions_;
  DptssConfig config_;
};

}  // namespace collbing::core::detail
