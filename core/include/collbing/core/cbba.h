// CBBA, the consensus-based bundle algorithm (Choi, Brunet and How, "Consensus-based
// decentralized auctions for robust task allocation", IEEE T-RO 25(4), 2009), for one agent.
//
// Each agent keeps, for every task it knows, the winning bid y_j and winner z_j it believes, and
// for every agent k the turn s_k of its latest information from k. Each tick it
//  1. builds its bundle (phase 1): while the bundle holds fewer than bundle_size tasks, it adds
//     the task of highest marginal score that it would win (score above y_j, or equal with a
//     smaller agent id than z_j), bidding that score; and
//  2. broadcasts (y, z, s) and the tasks it knows when its table changed, or every heartbeat
//     turns. A receiver applies the paper's conflict-resolution table (Table 1: update, reset or
//     leave per task, decided by who the sender and the receiver believe wins and by whose
//     information about that winner is newer), then releases from its bundle the first task it
//     no longer wins and every task after it (their bids were made assuming the earlier ones).
//
// Scoring. The marginal score of appending task j to bundle b is
//   reward * discount^cost(j | last task of b),
// cost being the client's CostFunction with current_task = the bundle's last task (the one
// before j in the order of execution), capped by the bid of that last task, so that bids never
// increase along a bundle (the paper's diminishing marginal gain, which its convergence
// theorem needs). Tasks are executed in bundle order: the head is the task to execute now.
//
// Convergence (the paper's Theorem 1, checked in tests/core/cbba_test.cpp): for a static task
// set, scores that do not depend on the rest of the bundle, no loss and every agent sending every
// round (heartbeat = 1), all agents agree on a conflict-free assignment, the sequential greedy
// one, within min(N_t, L_t * N_u) * D rounds (N_t tasks, N_u agents, L_t = bundle_size, D the
// network's diameter), plus the first round, in which nothing has been heard yet. Under loss the
// same assignment is reached once every table has got through.
//
// Dynamics, beyond the paper's static setting:
//  - new tasks: addTask() (found here) or learned from a message (the listener is told); the
//    bundle is rebuilt on every change, as the paper's iterations would;
//  - tasks become biddable only when the client says so (Listener::mayBid: e.g. a goal that
//    precedence holds back is known but not allocated until the goal model activates it);
//  - achieved tasks are removed and listed in every later message (receivers learn them);
//  - the executed task's bid is raised to kCommitted so that nobody outbids a robot halfway
//    through its task; two executors of one task (after a partition) keep the smaller id;
//  - an agent not heard of (directly or relayed) for `silence` turns is presumed failed: its
//    winnings are reset, so the others re-bid; a failed agent resets its own table and, on
//    recovery, re-enters with an empty bundle.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "collbing/core/interfaces.h"
#include "collbing/core/task.h"
#include "collbing/core/types.h"

namespace collbing::core {

struct CbbaConfig {
  int bundle_size = 2;     ///< L_t: tasks an agent may hold at once (the executed one included).
  double reward = 100.0;   ///< Score of a task of cost 0.
  double discount = 0.95;  ///< Score factor per unit of cost (e.g. per metre).
  int heartbeat = 10;      ///< Turns between broadcasts while nothing changes.
  int silence = 60;        ///< Turns without news of an agent before its winnings are reset.
};

/// One task's row of a CBBA message: the task, its believed winner (empty: none) and bid.
struct CbbaRow {
  Task task;
  AgentId winner;
  double bid = 0.0;
};

struct CbbaMessage {
  AgentId sender;
  Turn sent_at = 0;
  std::vector<CbbaRow> rows;      ///< Every open task the sender knows.
  std::map<AgentId, Turn> heard;  ///< s: the sender's latest news of each agent.
  std::vector<Task> achieved;     ///< Every achieved task the sender knows.
};

class Cbba {
 public:
  /// Bids of executed tasks: above every score (scores are at most `reward`).
  static constexpr double kCommittedFactor = 2.0;

  class Listener {
   public:
    virtual ~Listener() = default;
    /// May this agent bid on `task` now (e.g. is its goal active here)? Capabilities and
    /// refusals are checked by Cbba before asking.
    virtual bool mayBid(const Task& task) = 0;
    /// A task first heard of in a message (open or achieved): the client may add it to its
    /// own models. Called during receive(); it must not call back into Cbba.
    virtual void taskLearned(const Task& /*task*/) {}
    /// `task` was achieved by another agent (first notice). Called during receive().
    virtual void taskAchievedElsewhere(const Task& /*task*/) {}
  };
  struct Dependencies {
    Listener& listener;
    const Clock& clock;
    const CostFunction& costs;
    std::function<void(CbbaMessage)> send;
  };

  Cbba(AgentId self, CapabilitySet capabilities, CbbaConfig config, Dependencies deps);

  const AgentId& id() const { return self_; }
  void setLocation(Vec2 location) { location_ = location; }

  /// A task this agent found or created. Known tasks and achieved ones are ignored.
  void addTask(const Task& task);
  /// A task no longer to be allocated without being achieved (e.g. obviated): forgotten.
  void removeTask(const TaskId& task);
  /// This agent achieved `task`.
  void achieved(const TaskId& task);
  /// `task` is unachievable for this agent: it leaves the bundle and is not bid on again
  /// (until retry).
  void refuse(const TaskId& task);
  /// This agent may bid on a task it refused again.
  void retry(const TaskId& task);
  /// This agent has started executing `task` (the bundle's head): its bid is raised to
  /// kCommittedFactor * reward.
  void commit(const TaskId& task);
  /// A message of another agent (the conflict-resolution phase).
  void receive(const CbbaMessage& message);
  /// Once per turn: presumed failures, bundle construction, and the broadcast when due.
  void tick();
  /// The agent failed: its bundle and beliefs about its own winnings are cleared and it stays
  /// silent (tick() does nothing) until recovered().
  void failed();
  void recovered();

  /// The task to execute now: the bundle's head, if any.
  std::optional<TaskId> head() const;
  const std::vector<TaskId>& bundle() const { return bundle_; }
  /// The believed winner of `task` (empty: none or unknown).
  AgentId winner(const TaskId& task) const;
  double bid(const TaskId& task) const;
  bool knows(const TaskId& task) const { return tasks_.count(task) != 0; }
  bool isAchieved(const TaskId& task) const { return achieved_.count(task) != 0; }
  /// Messages sent so far.
  int sent() const { return sent_; }

 private:
  struct Row {
    Task task;
    AgentId winner;
    double bid = 0.0;
  };
  double score(const Task& task, const Task* previous) const;
  void buildBundle();
  /// Releases the first bundle task not won any more and all after it.
  void releaseLost();
  void resetRow(Row& row);
  /// Releases `task` and every bundle task after it (resetting our winnings of them).
  void dropFrom(const TaskId& task);
  void resolve(Row& mine, const CbbaRow& theirs, const CbbaMessage& m);
  Turn heardOf(const AgentId& agent) const;
  Turn theirNewsOf(const CbbaMessage& m, const AgentId& agent) const;
  void broadcast();
  bool outbids(double bid, const AgentId& who, const Row& row) const;

  AgentId self_;
  CapabilitySet capabilities_;
  CbbaConfig config_;
  Dependencies deps_;
  Vec2 location_;
  std::map<TaskId, Row> tasks_;      // open tasks known
  std::map<TaskId, Task> achieved_;  // achieved tasks known
  std::set<TaskId> refused_;
  std::vector<TaskId> bundle_;  // in order of execution
  std::optional<TaskId> committed_;
  std::map<AgentId, Turn> heard_;  // s
  bool changed_ = true;            // broadcast on the next tick
  bool failed_ = false;
  Turn last_sent_ = -1;
  int sent_ = 0;
};

}  // namespace collbing::core
