// DEMiRCF: one robot's instance of the Distributed Efficient Multi-Robot Cooperation Framework
// (Sariel 2007; seed report section 2). It allocates single-robot tasks among robots by
// auctions, keeps finite-state models of tasks and of the other robots, repairs inconsistent
// knowledge with the Plan-B precaution rules, and picks this robot's task with DPTSS.
//
// Every robot owns one instance. It knows the world only through setLocation() and the
// messages passed to receive(); it speaks only through MessageOutput. There is no global state.
//
// Calling order each turn (see docs/architecture.md): setLocation(), receive() for every
// message delivered this turn, then tick(), which runs due timeouts and cycles and lets DPTSS
// choose. Task updates (taskAchieved, ...) may be called whenever the execution side has news.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include <spdlog/common.h>

#include "collbing/core/config.h"
#include "collbing/core/interfaces.h"
#include "collbing/core/log_config.h"
#include "collbing/core/message.h"
#include "collbing/core/states.h"
#include "collbing/core/task.h"
#include "collbing/core/types.h"

namespace collbing::core {

/// What this instance has sent, by message type, plus warnings and auctions.
struct Counters {
  std::array<std::int64_t, 9> sent_by_type{};  ///< indexed by MessageType
  std::int64_t sent = 0;
  std::int64_t received = 0;
  std::int64_t warnings = 0;
  std::int64_t auctions_started = 0;
  std::int64_t auctions_awarded = 0;
  std::int64_t auctions_canceled = 0;
};

/// One task as this agent's model holds it.
struct TaskView {
  Task task;
  TaskState state = TaskState::kAvailable;
  AgentId executor;  ///< Executor or auctioneer, when the state names one.
  double executor_cost = 0.0;
  bool local = false;  ///< Added with addTask: executed by every agent, never auctioned.
};

/// Who knows a task given to DEMiRCF::newTask besides this agent.
enum class TaskOrigin {
  kFoundHere,   ///< Only this agent, maybe (e.g. its plan found the object the task is about).
  kKnownToAll,  ///< Every agent derives it from what all agents know (e.g. a replicated model).
};

namespace detail {
struct TaskBase;
}

/// Tasks that every agent derives alike and learns as known to all (TaskOrigin::kKnownToAll),
/// made once and shared, immutable, by every DEMiRCF instance given them with
/// DEMiRCF::newCommonTasks: an agent reads a task's model from here until the task first
/// concerns it (a message about it, a selection, an update), and then from a copy of its own.
/// No agent writes it, so none sees another's changes (docs/performance.md, "Loading and
/// memory per robot").
class CommonTasks {
 public:
  /// `tasks`: distinct ids; kept in this order (the order newTask would have been called in).
  explicit CommonTasks(std::vector<Task> tasks);
  ~CommonTasks();
  const std::vector<Task>& tasks() const { return tasks_; }
  const detail::TaskBase& base() const { return *base_; }

 private:
  std::vector<Task> tasks_;
  std::unique_ptr<const detail::TaskBase> base_;
};

class DEMiRCF {
 public:
  struct Dependencies {
    Agent& agent;
    MessageOutput& output;
    const Clock& clock;
    const CostFunction& costs;
    Observer* observer = nullptr;
  };

  /// Refuses an invalid timing configuration in every build: throws std::invalid_argument
  /// naming every violated constraint of validate(timing) (seed 3.2.3). `dptss`: bounds on the
  /// rough schedule (none by default: the seed's).
  DEMiRCF(AgentId self, CapabilitySet capabilities, TimingConfig timing, Dependencies deps,
          LogConfig log = {}, DptssConfig dptss = {});
  ~DEMiRCF();
  DEMiRCF(const DEMiRCF&) = delete;
  DEMiRCF& operator=(const DEMiRCF&) = delete;

  /// Creates the capability called `name`; equal names give equal capabilities everywhere.
  static Capability createCapability(std::string_view name) { return makeCapability(name); }

  // --- Initialization: no allocation is triggered -------------------------------------------
  /// A task every agent executes itself, without auction (e.g. Load-scenario). It is passed
  /// straight back to Agent::changeTask unless this agent is busy, then as soon as it is idle.
  void addTask(const Task& task);
  /// Makes another agent known before any message from it arrives.
  void addAgent(const AgentId& id, const CapabilitySet& capabilities, Vec2 location);

  // --- Agent updates ------------------------------------------------------------------------
  /// This robot has failed: the instance sends nothing and ignores messages and events.
  void agentFailed();
  /// This robot works again. Its old commitments are dropped, each with a CancelExec (others
  /// have likely taken them over); it listens for commsTimeout turns to repair its knowledge
  /// before it selects tasks.
  void agentRecovered();
  /// The seed's agentRecovered(Task): as agentRecovered(), but the client goes on with
  /// `resume`, which stays this agent's if it executed or was awarded it when it failed (its
  /// Execution message goes out at once; rule C2 settles it with any agent that took it over).
  /// Any other commitment is dropped. An unknown or no longer held `resume` is dropped too.
  void agentRecovered(const TaskId& resume);

  // --- Task updates -------------------------------------------------------------------------
  /// A task to be allocated by auction. Known tasks are ignored (the same task may be learned
  /// from a message first). A task found here that this agent will not take soon is
  /// announced (auctioned so that the others learn it); one known to all is not: it is
  /// auctioned when some agent's DPTSS selects it.
  void newTask(const Task& task, TaskOrigin origin = TaskOrigin::kFoundHere);
  /// The same as newTask(task, kKnownToAll) for every task of `tasks` in order, but an instance
  /// that knows none of them yet (and was given no other CommonTasks) shares their models with
  /// every other instance given the same object, copying one only when it first changes it.
  void newCommonTasks(std::shared_ptr<const CommonTasks> tasks);
  /// This agent achieved `id` (it must be its current task or a local task). `created`: the
  /// tasks its achievement created (goal events raised while executing it); every AchievedTask
  /// message about `id`, from any agent, carries them.
  void taskAchieved(const TaskId& id, std::vector<Task> created = {});
  /// The execution side has started `id` after changeTask.
  void taskReadyForExec(const TaskId& id);
  /// The execution side found `id` infeasible for this agent; other agents may take it.
  void taskUnachievable(const TaskId& id);
  /// The execution side may try `id` again (some time after taskUnachievable): this agent
  /// selects and bids on it as on any other task. Unknown tasks are ignored.
  void taskRetryable(const TaskId& id);
  /// The execution side stopped `id` on its own (e.g. for a higher-priority task).
  void taskExecutionCanceled(const TaskId& id);

  // --- Message input and sensors ------------------------------------------------------------
  void receive(const Message& message);
  void setLocation(Vec2 location);
  /// The resource capacity this agent offers (seed 2.2.5). Tasks with a non-zero
  /// required_capacity are eligible only up to it. Default 0: no resource.
  void setResourceCapacity(double capacity);

  /// Runs every event due at clock.now(), then task selection if something changed.
  /// Call once per turn, after this turn's messages.
  void tick();

  // --- Queries (for the client, traces and tests) ------------------------------------------
  const AgentId& id() const;
  const CapabilitySet& capabilities() const;
  SelfState selfState() const;
  /// The task this agent executes now, if any.
  std::optional<TaskId> currentTask() const;
  std::optional<TaskState> taskState(const TaskId& id) const;
  std::optional<TaskView> task(const TaskId& id) const;
  /// task(id)->executor without copying the task: the executor or auctioneer this agent's
  /// model names (empty if none, or if the task is unknown).
  AgentId executorOf(const TaskId& id) const;
  /// Every task this agent knows, in id order.
  std::vector<TaskView> tasks() const;
  /// Every other agent this agent knows, in id order.
  std::vector<AgentView> agents() const;
  const Counters& counters() const;
  const TimingConfig& timing() const;

 private:
  void recover(const std::optional<TaskId>& resume);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace collbing::core
