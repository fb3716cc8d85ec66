// System Consistency module (seed 2.3.3.6): the Plan-B precaution rules. check() looks at a
// received message against this agent's models before the models are updated. It may send a
// Warning, cancel this agent's own auction, or stop its own execution; it says whether the
// message should then be applied. docs/demircf.md lists the rules as C1..C7.
#pragma once

#include <functional>

#include "allocation.h"
#include "context.h"
#include "model.h"

namespace collbing::core::detail {

enum class Verdict { kConsistent, kInconsistent };

class SystemConsistencyMgr {
 public:
  /// `stop_execution(id)`: this agent loses a conflict over `id`, which it executes or was
  /// awarded; the hook stops the execution side, clears this agent's current task and tells
  /// the others with CancelExec (so that no bystander keeps this agent as the executor).
  SystemConsistencyMgr(Context& ctx, ModelManager& models, AuctionManager& auctions,
                       std::function<void(const TaskId&)> stop_execution);

  Verdict check(const Message& m);
  /// The same, given the model of m.task that this agent holds (learn(m.task)'s).
  Verdict check(const Message& m, TaskModel& t);

  /// True when this agent keeps a task it executes at `own_cost` against `other` at `cost`.
  bool ownExecutionWins(double own_cost, const AgentId& other, double cost) const;
  /// True when this agent's auction beats `other`'s, who knows `other_known` agents: the
  /// auctioneer with more agent models continues; equal counts go to the lower id.
  bool ownAuctionWins(const AgentId& other, int other_known) const;

 private:
  /// True when this agent's model of `id` is Failed (an agent never heard of is not).
  bool takenAsFailed(const AgentId& id) const;
  void warn(const Message& about, WarningKind kind, const AgentId& subject, double cost);
  double ownCost(const Task& task) const;
  Context& ctx_;
  ModelManager& models_;
  AuctionManager& auctions_;
  std::function<void(const TaskId&)> stop_execution_;
};

}  // namespace collbing::core::detail
