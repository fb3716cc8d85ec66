// The bridge between a robot's organization (its own GMoDS goal tree and OMACS view) and its
// DEMiR-CF instance (seed report 2.4). One ControlComponent per robot; no robot reads
// another's replica: robots learn each other's goals only through DEMiR-CF's messages.
//
// Wiring (two-phase, because DEMiRCF takes its core::Agent in its constructor):
//
//   ControlComponent control(id, goals, roles, scores, execution);
//   core::DEMiRCF demircf(id, control.capabilities(), timing,
//                         {control, radio, clock, costs});
//   control.attach(demircf);
//   control.initialize();              // hands the first active leaves to DEMiR-CF
//   each turn: control.step(location, inbox)   // or setLocation/receive/tick + flush()
//   plans:     control.raiseEvent(task, "foundA", {{"object","A2"},{"x","3.5"},{"y","7"}});
//              control.achieved(task);
#pragma once

#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "collbing/core/demircf.h"
#include "collbing/core/interfaces.h"
#include "collbing/organization/goal_tree.h"
#include "collbing/organization/role_model.h"
#include "collbing/organization/task_identity.h"

namespace collbing::org {

/// The execution side of a robot (the application's plan runner). ControlComponent relays
/// DEMiR-CF's task decisions to it.
class ExecutionComponent {
 public:
  virtual ~ExecutionComponent() = default;
  /// Start executing `task`; `params` are the instance goal's parameters (the same as
  /// task.params unless the local replica knows more). The control component reports the
  /// task ready for execution to DEMiR-CF right after this returns.
  virtual void start(const core::Task& task, const Params& params) = 0;
  /// Stop executing `task` now (another robot continues it, or it was achieved elsewhere).
  virtual void stop(const core::Task& task) = 0;
  /// The turn at which this robot expects to achieve `task`. For a task it is not executing,
  /// the seed's convention is now + 100.
  virtual core::Turn estimate(const core::Task& task) = 0;
};

/// Goal events raised in one go: (event, parameters), in order.
using EventList = std::vector<std::pair<std::string, Params>>;

/// A run of goal events with one parameter counting up: event(param = first),
/// event(param = first + 1), ..., event(param = last); none when last < first. Load-scenario's
/// loadA(n = 1..N) is one run: a replica hands on three runs instead of one event per block.
struct EventRun {
  std::string event;
  std::string param;
  int first = 1;
  int last = 0;
  bool operator==(const EventRun&) const = default;
};
using EventRuns = std::vector<EventRun>;

/// The events of `runs`, one by one, in order.
EventList expand(const EventRuns& runs);

/// The initial snapshots the replicas of one run share (docs/performance.md, "Loading and
/// memory per robot"). A goal every robot executes (Load-scenario) raises the same events in
/// every replica's initial tree, so every replica computes the same instances: the first to
/// raise them builds, once, the tree after the events and after the goal's achievement, the
/// leaf index and the tasks handed to DEMiR-CF, all immutable; the others take pointers to
/// them and copy an instance or a task only when they first change it. Holds no robot's
/// changing state. Thread-safe (robots stepped on several threads may load at once); what it
/// holds does not depend on which robot builds it.
class SharedLoads {
 public:
  struct Load;
  /// The load of `events` raised by `from` in a tree equal to `origin` (built on first use).
  /// Null when it cannot be shared (an event is refused, or the events or the achievement
  /// change more than they do in a fresh tree): the replica then raises them itself.
  std::shared_ptr<const Load> get(const GoalTree& origin, InstanceId from, const EventList& events,
                                  const RoleModel& roles);
  /// The same for the events of `runs` (matched by the runs: O(runs), not O(events), per call).
  std::shared_ptr<const Load> get(const GoalTree& origin, InstanceId from, const EventRuns& runs,
                                  const RoleModel& roles);
  /// How many loads were built (for tests).
  std::size_t built() const;

 private:
  /// Under the mutex: the load whose origin and events `matches` accepts, else a new one built
  /// from `events` (made only then).
  template <class Matches, class Events>
  std::shared_ptr<const Load> find(const GoalTree& origin, InstanceId from, Matches&& matches,
                                   Events&& events, std::optional<EventRuns> runs,
                                   const RoleModel& roles);
  mutable std::mutex mutex_;
  std::vector<std::shared_ptr<const Load>> loads_;
};

struct SharedLoads::Load {
  GoalTree origin;  ///< The tree the events were raised in.
  InstanceId from = 0;
  EventList events;
  std::optional<EventRuns> runs;                   ///< When it was asked for by runs.
  GoalTree::Snapshot raised;                       ///< After the events.
  GoalTree::Snapshot achieved;                     ///< After the events and `from`'s achievement.
  std::map<core::TaskId, InstanceId> by_task;      ///< The leaves the events created, by task id.
  std::set<InstanceId> created;                    ///< Every instance the events created.
  std::shared_ptr<const core::CommonTasks> tasks;  ///< The leaves the achievement activated.
  std::set<core::TaskId> known;                    ///< Their ids.
};

struct ControlConfig {
  RcfKind rcf = RcfKind::kGeometricMean;
  /// Turns (step() calls) an achievement may be held back while the goals its events created
  /// are not yet announced to the team (see docs/organization.md, "Bridge").
  int hold_limit = 5;
  /// Where replicas share their initial snapshot (one object for all robots of a run); null:
  /// every replica builds its own.
  std::shared_ptr<SharedLoads> loads;
};

/// Prefix of the ids of notice tasks: a held-back (Triggered) leaf created by one of our
/// events is announced to the team as a task nobody can execute, so that other replicas create
/// the instance goal too.
inline constexpr std::string_view kNoticePrefix = "held:";
/// The capability a notice task requires (no robot has it).
inline constexpr std::string_view kNoticeCapability = "collbing.org.held-back";

class ControlComponent final : public core::Agent {
 public:
  /// `scores`: this robot's possesses scores (e.g. RoleModel::possesses("ACAgent")).
  ControlComponent(core::AgentId self, GoalModel goals, RoleModel roles, Possesses scores,
                   ExecutionComponent& execution, ControlConfig config = {});

  /// Connects the DEMiR-CF instance built with this object as its core::Agent. Required
  /// before initialize() and every other call that talks to DEMiR-CF.
  void attach(core::DEMiRCF& demircf);

  /// Starts the goal tree and hands its active leaves to DEMiR-CF: non-auctioned goals with
  /// addTask (every robot executes them), others with newTask. Returns the tree's changes.
  TreeChanges initialize(const Params& root_params = {});

  /// A plan raised `event(params)` while pursuing `from`: new goals are created in the local
  /// tree and their active leaves handed to DEMiR-CF (other robots learn them from its
  /// messages). False, with a problem recorded, when the tree refuses the event.
  bool raiseEvent(const core::TaskId& from, const std::string& event, const Params& params);
  /// raiseEvent for each of `events` in order (false when one was refused). With
  /// ControlConfig::loads, events of a goal every robot executes raised in a fresh tree are
  /// taken from the shared snapshot instead (the same state, not copied).
  /// `before(k)`, when given, is called before event k is raised (for a shared load: for
  /// every k first, since the shared events change nothing DEMiR-CF sees).
  bool raiseEvents(const core::TaskId& from, const EventList& events,
                   const std::function<void(std::size_t)>& before = {});
  /// raiseEvents for the events of `runs`, in order; `before(k)` is called before the events of
  /// run k (for a shared load: for every k first). A shared load is found by the runs, so a
  /// replica's cost does not grow with the events.
  bool raiseEvents(const core::TaskId& from, const EventRuns& runs,
                   const std::function<void(std::size_t)>& before = {});
  /// A plan achieved `id`: ACHIEVED in the local tree, then DEMiRCF::taskAchieved.
  bool achieved(const core::TaskId& id);
  /// Relays of the execution side's task updates to DEMiR-CF.
  void readyForExec(const core::TaskId& id);
  void unachievable(const core::TaskId& id);
  void executionCanceled(const core::TaskId& id);

  /// One turn: DEMiRCF::setLocation, receive() for every message of `inbox`, tick(), with
  /// flush() after receiving and after ticking.
  void step(core::Vec2 location, const std::vector<core::Message>& inbox);
  /// The same, with the messages passed by pointer (a radio that shares one copy of each).
  void step(core::Vec2 location, std::span<const core::Message* const> inbox);
  /// step() in three calls, for an inbox kept in another form: beginStep(location), receive()
  /// for each message in order, endStep().
  void beginStep(core::Vec2 location);
  void receive(const core::Message& m);
  void endStep();
  /// Performs the DEMiR-CF calls deferred while DEMiR-CF was calling this object (new tasks
  /// learned while receiving, ready-for-execution reports). Call it after DEMiRCF::receive and
  /// DEMiRCF::tick when not using step().
  void flush();

  // --- core::Agent (called by DEMiR-CF) ---------------------------------------------------
  void changeTask(const core::Task& task) override;
  void cancelTaskExecution(const core::Task& task) override;
  core::Turn estimateAchievementTime(const core::Task& task) override;
  void taskDiscovered(const core::Task& task) override;
  void taskAchievedByOther(const core::Task& task) override;

  // --- Queries ----------------------------------------------------------------------------
  const core::AgentId& id() const { return self_; }
  /// The capabilities this robot possesses (score > 0), for the DEMiRCF constructor.
  core::CapabilitySet capabilities() const;
  const GoalTree& goalTree() const { return tree_; }
  const Organization& organization() const { return org_; }
  /// The instance goal of a task, if the local tree has it.
  std::optional<InstanceId> instanceOf(const core::TaskId& id) const;
  /// The task of a leaf instance goal.
  core::Task taskOf(InstanceId goal) const;
  /// The task being executed, if any.
  const std::optional<core::TaskId>& executing() const { return executing_; }
  /// Leaves handed to DEMiR-CF that later left the active set without being achieved
  /// (obviated or removed), in order.
  const std::vector<core::TaskId>& withdrawn() const { return withdrawn_; }
  /// Refused events and inconsistencies met so far, one sentence each.
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  /// kNewCommonTask: a task every replica creates by itself (newTask with kKnownToAll).
  enum class Op { kNewTask, kNewCommonTask, kAddTask, kReady, kAchieved, kUnachievable, kCanceled };
  struct Pending {
    Op op;
    core::Task task;
    std::vector<core::Task> created;  ///< kAchieved: tasks the achievement created.
  };
  struct Hold {
    core::Task task;                    ///< The achieved task whose report waits.
    std::vector<core::TaskId> created;  ///< Tasks its events created, handed to DEMiR-CF.
    int waited = 0;
  };
  /// Applies tree changes (DEMiR-CF calls are deferred until it is done) and returns the ids
  /// of the tasks (and notices) created and handed to DEMiR-CF.
  /// `common`: every replica makes the same changes by itself (the initial tree, events raised
  /// by goals every robot executes), so their tasks need no announcing.
  std::vector<core::TaskId> handle(const TreeChanges& changes, bool announce_held = false,
                                   bool common = false);
  std::vector<core::TaskId> handleChanges(const TreeChanges& changes, bool announce_held,
                                          bool common);
  void index(const TreeChanges& changes);
  std::optional<InstanceId> learn(const core::Task& task, bool from_notice = false);
  void retireNotices();
  void releaseHolds(bool count_turn);
  void defer(Op op, core::Task task);
  std::vector<core::Task> tasksOf(const std::vector<core::TaskId>& ids) const;
  void maybeFlush();
  bool isWithdrawn(const core::TaskId& id) const;
  /// Whether DEMiR-CF has `id` from this replica (known_to_core_ or the shared load's).
  bool knownToCore(const core::TaskId& id) const;
  /// Records that DEMiR-CF has `id`; false when it already had.
  bool markKnown(const core::TaskId& id);
  bool isCommon(InstanceId i) const;
  /// The shared achievement of the load's goal, when this replica still holds the load's tree
  /// exactly and nothing waits: true when done.
  bool achieveShared(const core::TaskId& id);
  /// Whether this replica may take a shared load for events raised by `from` now (a fresh
  /// tree, nothing waiting); its instance when it may.
  std::optional<InstanceId> mayShare(const core::TaskId& from, bool nonempty) const;
  /// Takes `load` unless it is null or clashes with a task this replica indexed already.
  bool adoptLoad(std::shared_ptr<const SharedLoads::Load> load);

  core::AgentId self_;
  GoalTree tree_;
  Organization org_;
  ExecutionComponent& execution_;
  core::DEMiRCF* demircf_ = nullptr;
  std::map<core::TaskId, InstanceId> by_task_;  ///< Shadows load_->by_task.
  std::set<core::TaskId> known_to_core_;
  std::shared_ptr<SharedLoads> loads_;
  std::shared_ptr<const SharedLoads::Load> load_;  ///< The shared load this replica took.
  bool load_achieved_ = false;                     ///< It took load_->achieved too.
  std::optional<core::TaskId> executing_;
  std::vector<core::TaskId> withdrawn_;
  std::vector<std::string> problems_;
  std::deque<Pending> pending_;
  std::set<InstanceId> common_;  ///< Instances every replica creates alike (see handle).
  std::map<core::TaskId, InstanceId> notices_;  ///< Our notice tasks not yet retired.
  std::map<core::TaskId, std::vector<core::TaskId>> created_by_;  ///< Raiser -> tasks given.
  std::vector<Hold> holds_;
  int hold_limit_ = 5;
  int in_callback_ = 0;
  bool flushing_ = false;
};

}  // namespace collbing::org
