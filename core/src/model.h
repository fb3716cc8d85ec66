// Model module (seed 2.3.3.3): this agent's knowledge of tasks and of the other agents, as
// finite-state machines. The task FSM is one table (transition()), mirrored in docs/demircf.md.
#pragma once

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "collbing/core/demircf.h"
#include "context.h"
#include "event_manager.h"
#include "id_index.h"

namespace collbing::core::detail {

/// What happens to a task, as its model sees it.
enum class TaskEvent {
  kSelectedForAuction,  ///< This agent opens an auction for it.
  kAuctionReceived,     ///< Another agent's Auction arrives (and wins any conflict).
  kAwardedToSelf,       ///< This agent wins: its own auction, or another's AwardCoalLeader.
  kAwardedToOther,      ///< The winner of this agent's auction confirmed.
  kAuctionCanceled,     ///< This agent's auction ended without a winner.
  kReadyForExec,        ///< The execution side started it (taskReadyForExec).
  kAddedLocal,          ///< A task every agent executes (addTask) is started.
  kExecutionReceived,   ///< Another agent's Execution arrives (and wins any conflict).
  kAchieved,            ///< Achieved here or elsewhere.
  kCancelExecReceived,  ///< Its executor or auctioneer cancelled.
  kSelfCanceled,        ///< This agent stopped it (cancel, unachievable, lost conflict, reset).
  kAuctionTimeout,      ///< Another agent's auction produced no Execution in time.
  kExecutorFailed,      ///< Its executor or auctioneer went silent.
  kExecutionSilent,     ///< No Execution from its executor for commsTimeout turns, or the
                        ///< executor's estimated achievement is more than auctionTimeout past.
  kExecutorIdle,        ///< Its executor sent MyLocation (no commitment) after its last claim.
};

std::string_view nameOf(TaskEvent e);

/// The task FSM: the next state, or nullopt when `event` does not apply in `from` (ignored).
std::optional<TaskState> transition(TaskState from, TaskEvent event);

/// Who a message names as the task's executor or auctioneer, and what it says.
struct Claim {
  AgentId who;
  double cost = 0.0;
  /// When the claim was made (the message's sent_at); -1: now.
  Turn sent_at = -1;
  /// Execution: the executor's estimated achievement turn; 0: unknown.
  Turn estimate = 0;
  /// The claim reached this agent only relayed: a Warning from a third agent repeated it.
  bool relayed = false;
};

struct TaskModel {
  Task task;
  TaskState state = TaskState::kAvailable;
  AgentId executor;  ///< Executor or auctioneer named by the state (Others*, Awarded via msg).
  double executor_cost = 0.0;
  Turn estimated_achievement = 0;  ///< OthersInexec: the executor's estimate; 0: unknown.
  /// Others*: when the newest message naming `executor` was sent. A MyLocation or CancelExec
  /// from the executor sent before it is stale.
  Turn claim_at = 0;
  /// Others*: this agent heard the claimant make its latest claim itself (not only relayed).
  bool claim_direct = false;
  /// Until this turn, this agent neither selects nor announces the task: a claim on it reached
  /// it only relayed, so silence here says nothing of the executor (see relayHold()).
  Turn relay_hold_until = 0;
  Turn last_update = 0;
  bool local = false;       ///< addTask: every agent executes it, never auctioned or broadcast.
  bool introduced = false;  ///< Found here and given by newTask: announced if not taken soon.
  /// Given by newTask as known to all (TaskOrigin::kKnownToAll): never adopted, since every
  /// agent derives it itself.
  bool known_to_all = false;
  /// This agent found it unachievable: it neither selects nor bids on it (until taskRetryable).
  bool excluded = false;
  /// Tasks this task's achievement created; carried by every AchievedTask message about it.
  std::vector<Task> created;
  /// Every task in `created` is known to this agent: a message that carried the same list was
  /// learned here. The bucket brigade repeats the list in every AchievedTask message, so this
  /// spares the receiver a look-up per created task (ModelUpdateMgr::receive).
  bool created_known = false;
  /// idHash(task.id), for the model look-ups and the event look-ups (set when learn() or
  /// CommonTasks makes the model; a copy keeps it).
  std::uint64_t id_hash = 0;
};

/// What an IdIndex of task models reads as the key.
struct TaskModelId {
  std::string_view operator()(const TaskModel& t) const { return t.task.id.value; }
};

/// The models of tasks many agents share (CommonTasks): immutable, in id order.
struct TaskBase {
  std::vector<TaskModel> models;                ///< In id order, all Available.
  IdIndex<const TaskModel, TaskModelId> index;  ///< Id -> model in models.
  std::vector<std::size_t> given;               ///< Position in models of CommonTasks::tasks()[k].
  /// The model of the task whose id is `id`, whose idHash is `h`; nullptr if none.
  const TaskModel* find(std::string_view id, std::uint64_t h) const { return index.find(id, h); }
  const TaskModel* find(std::string_view id) const { return index.find(id); }
};

/// What this agent knows of another agent. It is the view cost functions get: the models are
/// kept in one vector in id order, so agentViews() hands it out without copying.
using AgentModel = AgentView;

/// Task models ordered by id (the order in which the task map holds them).
struct ById {
  bool operator()(const TaskModel* a, const TaskModel* b) const { return a->task.id < b->task.id; }
};
using TaskIndex = std::set<TaskModel*, ById>;

/// Called whenever a task may have become selectable or stopped being so: on every state change
/// (`from` is the state left), when a task is learned (`from` = Available) and when a relayed-claim
/// hold ends (`from` = its current state: the state did not change). DPTSS uses it to know when to
/// select again; a user that records state changes must compare `from` with the model's state.
using TaskChangeHook = std::function<void(const TaskModel&, TaskState from)>;

class ModelManager {
 public:
  ModelManager(Context& ctx, EventManager& events);

  // --- tasks -------------------------------------------------------------------------------
  TaskModel* find(const TaskId& id);
  const TaskModel* find(const TaskId& id) const;
  /// The same, given what is probably idHash(id) (a message's task_id_hash; 0: not given): a
  /// wrong value costs a second look-up, never a wrong answer.
  TaskModel* find(const TaskId& id, std::uint64_t hash_hint);
  /// Adds `task` if unknown. `discovered`: learned from a message (the Agent is told).
  /// `hash_hint` as for find().
  TaskModel& learn(const Task& task, bool discovered, std::uint64_t hash_hint = 0);
  /// Applies `event` to the task's FSM. Returns whether the state changed or was refreshed.
  /// `who` and `cost` record the executor or auctioneer for the Others* states.
  bool apply(const TaskId& id, TaskEvent event, const AgentId& who = {}, double cost = 0.0);
  bool apply(const TaskId& id, TaskEvent event, const Claim& claim);
  /// The same for a model this agent holds (what the non-const find() or learn() returned, e.g.
  /// the one a message was learned into), without looking its id up again.
  bool apply(TaskModel& t, TaskEvent event, const Claim& claim = {});
  /// Calls f(const TaskModel&) for every task model, in id order: the shared ones this agent
  /// has not changed and its own. Read-only: states change through apply(), which keeps the
  /// indexes below.
  template <class F>
  void forEachTask(F&& f) const;
  /// How many tasks this agent knows.
  std::size_t taskCount() const;
  /// Shares `common`'s models (see CommonTasks): false, with nothing changed, when this agent
  /// already shares others or knows one of them (then learn them one by one).
  bool shareCommon(std::shared_ptr<const CommonTasks> common);
  /// How many task models this agent holds copies of (changed shared ones and its own).
  std::size_t ownTaskCount() const { return tasks_.size(); }
  /// The tasks in state `s`, in id order (kept as states change: no walk over every task).
  /// Shared models this agent has not changed are Available and in none of these indexes:
  /// inState(kAvailable) lists only Available tasks it holds a copy of.
  const TaskIndex& inState(TaskState s) const { return by_state_[static_cast<std::size_t>(s)]; }
  /// Marks `t` as found here and given by newTask (see TaskModel::introduced).
  void introduce(TaskModel& t);
  /// The tasks introduce() marked, in id order.
  const TaskIndex& introduced() const { return introduced_; }

  // --- other agents -------------------------------------------------------------------------
  /// Any message is a sign of life: discovers or refreshes its sender, resets its comms timeout.
  AgentModel& heard(const Message& m);
  AgentModel& addAgent(const AgentId& id, const CapabilitySet& caps, Vec2 location);
  /// The comms timeout of `id` fired: the agent is taken as failed and its tasks are Uncertain.
  void agentSilent(const AgentId& id);
  /// Every agent model, in id order.
  const std::vector<AgentModel>& agents() const { return agents_; }
  const AgentModel* agent(const AgentId& id) const;
  bool alive(const AgentId& id) const;
  int liveAgentCount() const;
  /// Every agent model as cost functions see it, in id order (the same vector as agents()).
  const std::vector<AgentView>& agentViews() const { return agents_; }
  /// Restarts every comms timeout from now (after this agent recovers).
  void restartCommsTimeouts();

  // --- this agent (ThisAgentModel) ----------------------------------------------------------
  /// The task this agent executes (after changeTask), if any.
  std::optional<TaskId> current;
  /// Sends Execution for every task this agent is committed to, or MyLocation when it has none.
  void broadcastStatus();
  /// Sends one Execution message for `t` (this agent executes or was awarded it).
  void sendExecution(const TaskModel& t);
  /// This agent's cost for `task` given its current commitment: the one basis of bids,
  /// Execution messages and the conflict rules C2 and C5.
  double commitmentCost(const Task& task) const;
  /// (Re)starts the execution timeout of an OthersInexec task (see kExecutionSilent).
  void scheduleExecutionTimeout(const TaskModel& t);
  /// The relayed-claim hold: a claim this agent knows only by relay keeps the task from its own
  /// selection and announcements until the claim's turn plus this (see docs/demircf.md).
  Turn relayHold() const;
  /// Whether `t` is held back from this agent's own auctions now (relay_hold_until).
  bool heldByRelay(const TaskModel& t) const { return t.relay_hold_until > ctx_.now(); }
  /// Ends every relayed-claim hold (after this agent recovers).
  void clearRelayHolds();
  /// Tasks this agent executes or has been awarded (non-local), in id order.
  std::vector<const TaskModel*> commitments() const;
  /// The task of `current`, when there is one.
  const Task* currentTask() const;

  void setChangeHook(TaskChangeHook hook) { on_change_ = std::move(hook); }

 private:
  void scheduleCommsTimeout(AgentModel& a);
  /// Holds `t` back from own auctions until claim_at + relayHold() (never shortens a hold).
  void holdForRelay(TaskModel& t, Turn claim_at);
  /// `id` said at `idle_since` that it holds no commitment: every OthersInexec task whose
  /// claim by `id` is older becomes Available.
  void releaseClaimsOf(const AgentId& id, Turn idle_since);
  /// The model of shared task `shared`, copied into tasks_ (its first change here).
  TaskModel& materialize(const TaskModel& shared);
  /// find() given h = idHash(id.value) (or a guess of it: then a miss may be wrong).
  TaskModel* findHashed(std::string_view id, std::uint64_t h);
  Context& ctx_;
  EventManager& events_;
  std::shared_ptr<const CommonTasks> common_;  ///< Shared models, read until changed here.
  std::map<TaskId, TaskModel> tasks_;          ///< This agent's own models (shadow common_'s).
  /// Id -> model in tasks_, for look-ups (map nodes never move).
  IdIndex<TaskModel, TaskModelId> by_id_;
  std::array<TaskIndex, 8> by_state_;  ///< Indexed by TaskState.
  TaskIndex introduced_;
  /// An agent's name where it stays put (agents_ moves its models on an insert), with its
  /// idHash and the position of its model in agents_.
  struct AgentName {
    std::string name;
    std::uint64_t hash = 0;
    std::size_t pos = 0;
  };
  struct AgentNameId {
    std::string_view operator()(const AgentName& a) const { return a.name; }
  };
  /// The name record of `id`; nullptr for an agent never heard of.
  const AgentName* findName(const AgentId& id) const;
  AgentModel* findAgent(const AgentId& id);
  std::vector<AgentModel> agents_;                       ///< In id order.
  std::vector<std::unique_ptr<AgentName>> agent_names_;  ///< In discovery order.
  IdIndex<AgentName, AgentNameId> index_;                ///< Id -> its name record.
  /// The name record findName() found last (a cache: a sender's messages come one after
  /// another); nullptr: none.
  mutable const AgentName* last_agent_ = nullptr;
  TaskChangeHook on_change_;
};

template <class F>
void ModelManager::forEachTask(F&& f) const {
  auto o = tasks_.begin();
  if (!common_) {
    for (; o != tasks_.end(); ++o) {
      f(static_cast<const TaskModel&>(o->second));
    }
    return;
  }
  const auto& shared = common_->base().models;
  auto b = shared.begin();
  while (b != shared.end() || o != tasks_.end()) {
    if (o == tasks_.end() || (b != shared.end() && b->task.id < o->first)) {
      f(*b);
      ++b;
      continue;
    }
    if (b != shared.end() && b->task.id == o->first) {
      ++b;  // shadowed by this agent's copy
    }
    f(static_cast<const TaskModel&>(o->second));
    ++o;
  }
}

}  // namespace collbing::core::detail
