// Event module (seed 2.3.3.1): timed and cyclic events off the turn clock. Every event has a
// type and a key (a task or agent id, or empty), and (type, key) names at most one pending
// event, so every event can be cancelled.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>

#include "collbing/core/types.h"
#include "id_index.h"

namespace collbing::core::detail {

enum class EventType {
  kAward,              ///< Bidding in an own auction ends (bidTimeout).
  kConfirmTimeout,     ///< The winner of an own auction did not confirm (confirmTimeout).
  kAuctionTimeout,     ///< Another agent's auction produced no Execution (auctionTimeout).
  kCommsTimeout,       ///< Another agent has been silent (commsTimeout).
  kStatusCycle,        ///< Execution / MyLocation broadcast (execMsgCycle).
  kAchievedTaskCycle,  ///< Bucket-brigade broadcast of achieved tasks (achievedTaskCycle).
  kListenEnd,          ///< End of the listening period after recovery.
  kReannounce,         ///< After announcing a task: no new announcement for auctionTimeout.
  kExecutionTimeout,   ///< Another agent's claim to execute a task expired (commsTimeout).
  kRelayHoldEnd,       ///< A task held back after a relayed claim may be selected again.
};

std::string_view nameOf(EventType t);

class EventManager {
 public:
  using Callback = std::function<void()>;

  /// Schedules `fn` at turn `at`, replacing a pending event of the same (type, key).
  void schedule(Turn at, EventType type, const std::string& key, Callback fn);
  /// The same, for a caller that has the key's idHash already (a task model keeps its id's, an
  /// agent model its name's): the name index is searched without hashing the key again.
  /// REQUIRES: key_hash == idHash(key).
  void schedule(Turn at, EventType type, const std::string& key, std::uint64_t key_hash,
                Callback fn);
  /// Schedules `fn` at `first`, then every `period` turns until cancelled. REQUIRES: period > 0.
  void scheduleCyclic(Turn first, Turn period, EventType type, const std::string& key, Callback fn);
  /// Cancels the pending event (type, key). Returns whether there was one.
  bool cancel(EventType type, const std::string& key);
  /// The same, given idHash(key).
  bool cancel(EventType type, std::string_view key, std::uint64_t key_hash);
  void cancelAll();
  /// Moves the pending event (type, key) to turn `at`, keeping its callback: the same as
  /// scheduling that callback again (it takes the next sequence number, so it runs where a
  /// schedule() would have put it), but a move to a later slot leaves the queue entry where
  /// it is until it comes due and moves it only then. For a timeout that most calls push back
  /// (the comms timeout, moved for every sender heard). Returns false, and takes no sequence
  /// number, if no such event is pending.
  bool postpone(Turn at, EventType type, std::string_view key);
  /// The same, given idHash(key).
  bool postpone(Turn at, EventType type, std::string_view key, std::uint64_t key_hash);
  bool isScheduled(EventType type, const std::string& key) const;
  std::optional<Turn> dueAt(EventType type, const std::string& key) const;
  std::size_t size() const { return by_id_.size(); }

  /// Runs every event due at or before `now` in (turn, scheduling order). Events that the
  /// callbacks schedule for `now` or earlier run in the same call. Returns how many ran.
  int runDue(Turn now);

 private:
  using Name = std::pair<EventType, std::string>;
  /// Hashes and compares names as (type, string_view), so that a look-up does not copy its key
  /// (task ids are longer than the short-string buffer). The name index is never iterated:
  /// events run in queue_'s (turn, sequence) order, so a hash table changes no order.
  /// A name whose key's hash the caller computed (see schedule()).
  struct HashedView {
    EventType first;
    std::string_view second;
    std::uint64_t key_hash;
  };
  static std::size_t mix(EventType type, std::uint64_t key_hash) {
    return static_cast<std::size_t>(key_hash ^
                                    (static_cast<std::uint64_t>(type) * 0x9e3779b97f4a7c15ull));
  }
  struct NameHash {
    using is_transparent = void;
    template <class A>
    std::size_t operator()(const A& a) const {
      return mix(a.first, idHash(std::string_view(a.second)));
    }
    std::size_t operator()(const HashedView& a) const { return mix(a.first, a.key_hash); }
  };
  struct NameEqual {
    using is_transparent = void;
    template <class A, class B>
    bool operator()(const A& a, const B& b) const {
      return a.first == b.first && sameId(std::string_view(a.second), std::string_view(b.second));
    }
  };
  using NameView = std::pair<EventType, std::string_view>;
  using Slot = std::pair<Turn, std::uint64_t>;  // (due turn, sequence number)
  struct Entry {
    Name name;
    Callback fn;
  };
  /// Where a pending event's queue entry is, and where it runs: later than `queued` after a
  /// postpone(), until runDue() reaches `queued` and moves the entry.
  struct Pending {
    Slot queued;
    Slot due;
  };
  template <class View>
  void scheduleNamed(Turn at, const View& view, const std::string& key, Callback fn);
  std::map<Slot, Entry> queue_;
  std::unordered_map<Name, Pending, NameHash, NameEqual> by_id_;
  std::uint64_t next_seq_ = 0;
};

}  // namespace collbing::core::detail
