// Allocation module (seed 2.3.3.4): this agent's own auctions. Single-item reverse auctions:
// bids are collected for bidTimeout turns, the lowest cost wins (the auctioneer's own bid
// included; ties go to the lower agent id), and the winner must confirm within confirmTimeout.
#pragma once

#include <functional>
#include <map>
#include <optional>

#include "context.h"
#include "event_manager.h"
#include "model.h"

namespace collbing::core::detail {

struct Auction {
  enum class Phase { kBidding, kAwaitingConfirm };
  Task task;
  Phase phase = Phase::kBidding;
  std::optional<double> own_cost;  ///< Absent when this agent cannot (or will not) execute it.
  std::map<AgentId, double> bids;
  AgentId winner;
  double winning_cost = 0.0;
  bool selected = false;  ///< Opened by DPTSS for this agent (vs. to announce a task).
};

class AuctionManager {
 public:
  /// `can_accept_more()`: whether this agent may take on another task (the one-queued-award
  /// limit); its own bid counts only when it may.
  AuctionManager(Context& ctx, EventManager& events, ModelManager& models,
                 std::function<bool()> can_accept_more);

  /// Opens an auction for `task` (REQUIRES: its model is free) and broadcasts Auction.
  /// `selected`: DPTSS chose the task for this agent; otherwise the auction announces a task
  /// this agent introduced but will not execute soon.
  void start(const Task& task, std::optional<double> own_cost, bool selected);
  /// A Bid addressed to this agent. Late bids and bids for unknown auctions are ignored.
  void onBid(const Message& bid);
  /// A Confirm addressed to this agent from the winner completes the auction.
  void onConfirm(const Message& confirm);
  /// Closes the auction for `id` without a winner and says nothing (the caller's message,
  /// e.g. AchievedTask, tells the others); the task goes back to Available when this agent's
  /// model still shows it as SelfAuctioned.
  void cancel(const TaskId& id);
  /// Closes the auction for `id` without a winner and broadcasts CancelExec, so that the
  /// agents holding it as OthersAuctioned (by this agent) free it at once. `free_task`: the
  /// task goes back to Available; false when the caller applies the claim that beat this
  /// auction next (rules C3, C4), so the model moves straight to the claimed state.
  void abandon(const TaskId& id, bool free_task = true);
  /// abandon() for every open auction.
  void abandonAll();

  bool isOpen(const TaskId& id) const { return auctions_.count(id) != 0; }
  /// True while an auction that DPTSS opened for this agent is open.
  bool hasSelectedAuction() const;
  const Auction* find(const TaskId& id) const;
  std::size_t openCount() const { return auctions_.size(); }

  /// Bidding ends: award to the best bid (the bidTimeout event).
  void award(const TaskId& id);
  /// The winner did not confirm in time (the confirmTimeout event).
  void confirmTimeout(const TaskId& id);

 private:
  void close(const TaskId& id);
  Context& ctx_;
  EventManager& events_;
  ModelManager& models_;
  std::function<bool()> can_accept_more_;
  std::map<TaskId, Auction> auctions_;
};

}  // namespace collbing::core::detail
