// Model Update module (seed 2.3.3.7): every received message first refreshes the sender's
// agent model, then passes the consistency check, then updates the task models. Also the
// bucket-brigade broadcast of achieved tasks.
#pragma once

#include <functional>
#include <map>
#include <optional>

#include "allocation.h"
#include "consistency.h"
#include "context.h"
#include "model.h"

namespace collbing::core::detail {

class ModelUpdateMgr {
 public:
  struct Hooks {
    /// Stop executing `id` (lost a conflict, or achieved elsewhere).
    std::function<void(const TaskId&)> stop_execution;
    /// Whether this agent may take on another task (bid on it, accept an award).
    std::function<bool()> can_accept_more;
  };
  ModelUpdateMgr(Context& ctx, ModelManager& models, AuctionManager& auctions,
                 SystemConsistencyMgr& consistency, Hooks hooks);

  void receive(const Message& m);
  /// BroadcastAchievedTasksEvent: one AchievedTask message per achieved, non-local task (the
  /// seed's), or one listing them all (TimingConfig::achieved_relay kBatched).
  void broadcastAchievedTasks();

 private:
  /// The task part of receive(): `m` about `task` (m.task, or an entry of a batched
  /// AchievedTask, whose `m` then names that entry's id).
  void receiveAbout(const Message& m, const Task& task, std::uint64_t task_id_hash,
                    const std::vector<Task>& created);
  /// A batched AchievedTask: each entry as the single AchievedTask the seed would have sent.
  void receiveBatch(const Message& m);
  void onAuction(const Message& m, TaskModel& t);
  void onAward(const Message& m, TaskModel& t);
  void onExecution(const Message& m, TaskModel& t, const AgentId& executor);
  void onAchieved(TaskModel& t);
  void bidIfCapable(const TaskModel& t);
  Context& ctx_;
  ModelManager& models_;
  AuctionManager& auctions_;
  SystemConsistencyMgr& consistency_;
  Hooks hooks_;
  /// For each task this agent bid on: the task it executed when it bid (none: it was idle). An
  /// award is accepted only on that basis (onAward).
  std::map<TaskId, std::optional<TaskId>> bid_basis_;
};

}  // namespace collbing::core::detail
