#include "event_manager.h"

#include <cassert>
#include <memory>

namespace collbing::core::detail {

std::string_view nameOf(EventType t) {
  switch (t) {
    case EventType::kAward:
      return "Award";
    case EventType::kConfirmTimeout:
      return "ConfirmTimeout";
    case EventType::kAuctionTimeout:
      return "AuctionTimeout";
    case EventType::kCommsTimeout:
      return "CommsTimeout";
    case EventType::kStatusCycle:
      return "StatusCycle";
    case EventType::kAchievedTaskCycle:
      return "AchievedTaskCycle";
    case EventType::kListenEnd:
      return "ListenEnd";
    case EventType::kReannounce:
      return "Reannounce";
    case EventType::kExecutionTimeout:
      return "ExecutionTimeout";
    case EventType::kRelayHoldEnd:
      return "RelayHoldEnd";
  }
  return "?";
}

template <class View>
void EventManager::scheduleNamed(Turn at, const View& view, const std::string& key, Callback fn) {
  const EventType type = view.first;
  const Slot slot{at, next_seq_++};
  auto it = by_id_.find(view);
  if (it != by_id_.end()) {
    // Rescheduling (e.g. a comms timeout moved on every message heard): the same as cancel
    // and schedule, reusing the queue's node instead of freeing and allocating one.
    auto node = queue_.extract(it->second.queued);
    node.key() = slot;
    node.mapped().fn = std::move(fn);
    queue_.insert(std::move(node));
    it->second = Pending{slot, slot};
    return;
  }
  Name name{type, key};
  queue_.emplace(slot, Entry{name, std::move(fn)});
  by_id_.emplace(std::move(name), Pending{slot, slot});
}

void EventManager::schedule(Turn at, EventType type, const std::string& key, Callback fn) {
  scheduleNamed(at, NameView{type, key}, key, std::move(fn));
}

void EventManager::schedule(Turn at, EventType type, const std::string& key, std::uint64_t key_hash,
                            Callback fn) {
  assert(key_hash == idHash(key));
  scheduleNamed(at, HashedView{type, key, key_hash}, key, std::move(fn));
}

bool EventManager::postpone(Turn at, EventType type, std::string_view key) {
  return postpone(at, type, key, idHash(key));
}

bool EventManager::postpone(Turn at, EventType type, std::string_view key, std::uint64_t key_hash) {
  assert(key_hash == idHash(key));
  auto it = by_id_.find(HashedView{type, key, key_hash});
  if (it == by_id_.end()) {
    return false;
  }
  const Slot slot{at, next_seq_++};
  Pending& p = it->second;
  if (slot < p.queued) {
    // Earlier than the queue entry: move it now, or it would run late.
    auto node = queue_.extract(p.queued);
    node.key() = slot;
    queue_.insert(std::move(node));
    p.queued = slot;
  }
  p.due = slot;
  return true;
}

void EventManager::scheduleCyclic(Turn first, Turn period, EventType type, const std::string& key,
                                  Callback fn) {
  assert(period > 0);
  // The callback reschedules itself before running, so it may cancel itself from inside.
  auto shared = std::make_shared<Callback>(std::move(fn));
  auto self = std::make_shared<std::function<void(Turn)>>();
  *self = [this, period, type, key, shared, weak = std::weak_ptr(self)](Turn at) {
    auto again = weak.lock();
    schedule(at + period, type, key, [again, at, period] { (*again)(at + period); });
    (*shared)();
  };
  schedule(first, type, key, [self, first] { (*self)(first); });
}

bool EventManager::cancel(EventType type, const std::string& key) {
  return cancel(type, key, idHash(key));
}

bool EventManager::cancel(EventType type, std::string_view key, std::uint64_t key_hash) {
  assert(key_hash == idHash(key));
  auto it = by_id_.find(HashedView{type, key, key_hash});
  if (it == by_id_.end()) {
    return false;
  }
  queue_.erase(it->second.queued);
  by_id_.erase(it);
  return true;
}

void EventManager::cancelAll() {
  queue_.clear();
  by_id_.clear();
}

bool EventManager::isScheduled(EventType type, const std::string& key) const {
  return by_id_.count(NameView{type, key}) != 0;
}

std::optional<Turn> EventManager::dueAt(EventType type, const std::string& key) const {
  auto it = by_id_.find(NameView{type, key});
  if (it == by_id_.end()) {
    return std::nullopt;
  }
  return it->second.due.first;
}

int EventManager::runDue(Turn now) {
  int ran = 0;
  while (!queue_.empty() && queue_.begin()->first.first <= now) {
    auto node = queue_.extract(queue_.begin());
    const auto it = by_id_.find(node.mapped().name);
    assert(it != by_id_.end());
    if (it->second.due != node.key()) {
      // Postponed: the entry moves to where it runs, among the events scheduled since.
      node.key() = it->second.due;
      it->second.queued = it->second.due;
      queue_.insert(std::move(node));
      continue;
    }
    by_id_.erase(it);
    node.mapped().fn();
    ++ran;
  }
  return ran;
}

}  // namespace collbing::core::detail
