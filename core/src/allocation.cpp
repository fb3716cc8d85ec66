#include "allocation.h"

#include <cassert>

namespace collbing::core::detail {

AuctionManager::AuctionManager(Context& ctx, EventManager& events, ModelManager& models,
                               std::function<bool()> can_accept_more)
    : ctx_(ctx), events_(events), models_(models), can_accept_more_(std::move(can_accept_more)) {}

void AuctionManager::start(const Task& task, std::optional<double> own_cost, bool selected) {
  assert(!isOpen(task.id));
  const bool changed = models_.apply(task.id, TaskEvent::kSelectedForAuction);
  assert(changed);
  (void)changed;
  Auction& a = auctions_[task.id];
  a.task = task;
  a.own_cost = own_cost;
  a.selected = selected;
  ++ctx_.counters.auctions_started;
  Message m = ctx_.makeMessage(MessageType::kAuction, &task);
  m.cost = own_cost.value_or(0.0);
  m.known_agents = models_.liveAgentCount();
  CB_DEBUG(ctx_.log.allocation, "auction '{}' opened (own cost {})", task.id.value,
           own_cost ? std::to_string(*own_cost) : "none");
  ctx_.send(std::move(m));
  const TaskId id = task.id;
  events_.schedule(ctx_.now() + ctx_.timing.bid_timeout, EventType::kAward, id.value,
                   [this, id] { award(id); });
}

void AuctionManager::onBid(const Message& bid) {
  auto it = auctions_.find(bid.task.id);
  if (it == auctions_.end() || it->second.phase != Auction::Phase::kBidding) {
    CB_DEBUG(ctx_.log.allocation, "bid from '{}' for '{}' ignored (no open bidding)",
             bid.sender.value, bid.task.id.value);
    return;
  }
  it->second.bids[bid.sender] = bid.cost;
}

void AuctionManager::award(const TaskId& id) {
  auto it = auctions_.find(id);
  if (it == auctions_.end()) {
    return;
  }
  Auction& a = it->second;
  std::optional<std::pair<AgentId, double>> best;
  // The own bid stands only if this agent may still take the task (it may have accepted an
  // award while bidding ran), at its cost given what it is committed to now.
  if (a.own_cost && can_accept_more_()) {
    best = std::pair{ctx_.self, models_.commitmentCost(a.task)};
  }
  for (const auto& [bidder, cost] : a.bids) {
    if (!models_.alive(bidder)) {
      continue;
    }
    if (!best || beats(cost, bidder, best->second, best->first)) {
      best = std::pair{bidder, cost};
    }
  }
  if (!best) {
    CB_DEBUG(ctx_.log.allocation, "auction '{}': no bids", id.value);
    ++ctx_.counters.auctions_canceled;
    abandon(id);
    return;
  }
  ++ctx_.counters.auctions_awarded;
  if (best->first == ctx_.self) {
    CB_DEBUG(ctx_.log.allocation, "auction '{}' won by this agent at {}", id.value, best->second);
    close(id);
    models_.apply(id, TaskEvent::kAwardedToSelf);
    return;
  }
  a.phase = Auction::Phase::kAwaitingConfirm;
  a.winner = best->first;
  a.winning_cost = best->second;
  Message m = ctx_.makeMessage(MessageType::kAwardCoalLeader, &a.task);
  m.recipient = a.winner;
  m.cost = a.winning_cost;
  CB_DEBUG(ctx_.log.allocation, "auction '{}' awarded to '{}' at {}", id.value, a.winner.value,
           a.winning_cost);
  ctx_.send(std::move(m));
  events_.schedule(ctx_.now() + ctx_.timing.confirm_timeout, EventType::kConfirmTimeout, id.value,
                   [this, id] { confirmTimeout(id); });
}

void AuctionManager::onConfirm(const Message& confirm) {
  auto it = auctions_.find(confirm.task.id);
  if (it == auctions_.end() || it->second.phase != Auction::Phase::kAwaitingConfirm ||
      it->second.winner != confirm.sender) {
    return;
  }
  const TaskId id = confirm.task.id;
  const AgentId winner = it->second.winner;
  const double cost = it->second.winning_cost;
  CB_DEBUG(ctx_.log.allocation, "auction '{}' confirmed by '{}'", id.value, winner.value);
  close(id);
  models_.apply(id, TaskEvent::kAwardedToOther, Claim{winner, cost, confirm.sent_at});
}

void AuctionManager::confirmTimeout(const TaskId& id) {
  CB_DEBUG(ctx_.log.allocation, "auction '{}': no confirm", id.value);
  ++ctx_.counters.auctions_canceled;
  abandon(id);
}

void AuctionManager::close(const TaskId& id) {
  events_.cancel(EventType::kAward, id.value);
  events_.cancel(EventType::kConfirmTimeout, id.value);
  auctions_.erase(id);
}

void AuctionManager::cancel(const TaskId& id) {
  if (!isOpen(id)) {
    return;
  }
  close(id);
  const TaskModel* t = models_.find(id);
  if (t != nullptr && t->state == TaskState::kSelfAuctioned) {
    models_.apply(id, TaskEvent::kAuctionCanceled);
  }
}

void AuctionManager::abandon(const TaskId& which, bool free_task) {
  // A copy: `which` may be the key of the auction that close() erases.
  const TaskId id = which;
  auto it = auctions_.find(id);
  if (it == auctions_.end()) {
    return;
  }
  const Task task = it->second.task;
  if (free_task) {
    cancel(id);
  } else {
    close(id);
  }
  ctx_.send(ctx_.makeMessage(MessageType::kCancelExec, &task));
}

void AuctionManager::abandonAll() {
  while (!auctions_.empty()) {
    abandon(auctions_.begin()->first);
  }
}

bool AuctionManager::hasSelectedAuction() const {
  for (const auto& [id, a] : auctions_) {
    if (a.selected) {
      return true;
    }
  }
  return false;
}

const Auction* AuctionManager::find(const TaskId& id) const {
  auto it = auctions_.find(id);
  return it == auctions_.end() ? nullptr : &it->second;
}

}  // namespace collbing::core::detail
