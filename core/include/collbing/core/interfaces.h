// The interfaces a DEMiR-CF client implements (seed 2.3.2.2): the agent / task listener,
// message output, clock and cost functions; plus an optional observer for traces.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "collbing/core/message.h"
#include "collbing/core/states.h"
#include "collbing/core/task.h"
#include "collbing/core/types.h"

namespace collbing::core {

/// The execution side of a robot (the seed's Agent, which extends TaskListener).
/// DEMiR-CF calls it; it must not call back into DEMiR-CF synchronously except through the
/// documented task-update methods (taskReadyForExec etc.), which are safe to call from inside.
class Agent {
 public:
  virtual ~Agent() = default;
  /// Start executing `task` (the previous one, if any, has been cancelled or achieved).
  /// The agent answers with DEMiRCF::taskReadyForExec when it has started.
  virtual void changeTask(const Task& task) = 0;
  /// Stop executing `task` now (another agent continues it, or it was achieved elsewhere).
  virtual void cancelTaskExecution(const Task& task) = 0;
  /// The turn at which this agent expects to achieve `task`. For a task it does not execute,
  /// an estimate 100 turns ahead is the seed's convention.
  virtual Turn estimateAchievementTime(const Task& task) = 0;
  /// A task this agent learned from another agent's message (not through newTask/addTask).
  /// A goal-model client creates the matching instance goal here. Default: ignore.
  virtual void taskDiscovered(const Task& /*task*/) {}
  /// `task` was achieved by another agent (first notice only). Default: ignore.
  virtual void taskAchievedByOther(const Task& /*task*/) {}
};

/// The radio: DEMiR-CF hands every message it sends to this interface.
class MessageOutput {
 public:
  virtual ~MessageOutput() = default;
  /// By value: the framework hands over each message it sends (a sink may keep it).
  virtual void broadcast(Message message) = 0;
};

/// Time in turns (the seed's Clock capability).
class Clock {
 public:
  virtual ~Clock() = default;
  virtual Turn now() const = 0;
};

/// What DEMiR-CF knows about one other agent, as a cost function may see it.
struct AgentView {
  AgentId id;
  Vec2 location;
  CapabilitySet capabilities;
  AgentState state = AgentState::kIdle;
  TaskId task;  ///< The task it is believed to execute; empty when idle.
  Turn last_heard = 0;
};

/// Everything a cost function may look at: the agent whose cost is wanted (this agent, or
/// another when DPTSS builds a rough schedule), its current commitment, and every agent model.
struct CostContext {
  AgentId agent;
  Vec2 location;
  /// The task the agent currently executes or is committed to, if any.
  const Task* current_task = nullptr;
  /// Every agent model this agent holds (not including itself), in id order.
  const std::vector<AgentView>* others = nullptr;
  Turn now = 0;
};

/// A task's cost for an agent: lower is better. Must be deterministic for equal inputs.
class CostFunction {
 public:
  virtual ~CostFunction() = default;
  virtual double getCost(const Task& task, const CostContext& context) const = 0;
  /// Many costs at once: out[i * contexts.size() + j] = getCost(*tasks[i], contexts[j]), for
  /// callers that price many (task, agent) pairs (DPTSS: its own cost of every eligible task,
  /// the rough schedule's pairs). An override may share work between the pairs (a task's or an
  /// agent's part of a hash) but gives exactly getCost's values. The default calls getCost.
  /// REQUIRES: out.size() == tasks.size() * contexts.size().
  virtual void getCosts(std::span<const Task* const> tasks, std::span<const CostContext> contexts,
                        std::span<double> out) const {
    std::size_t k = 0;
    for (const Task* t : tasks) {
      for (const CostContext& c : contexts) {
        out[k++] = getCost(*t, c);
      }
    }
  }
};

/// Optional hooks for traces and metrics. Default implementations do nothing.
class Observer {
 public:
  virtual ~Observer() = default;
  virtual void taskStateChanged(const AgentId& /*agent*/, const Task& /*task*/, TaskState /*from*/,
                                TaskState /*to*/, Turn /*now*/) {}
  virtual void messageSent(const Message& /*message*/) {}
  virtual void warningIssued(const AgentId& /*agent*/, const Message& /*warning*/) {}
};

}  // namespace collbing::core
