// The nine DEMiR-CF messages for single-robot tasks (seed 2.3.3.2). A message is a value: the
// radio copies or shares it, and every receiver sees the same fields.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "collbing/core/task.h"
#include "collbing/core/types.h"

namespace collbing::core {

enum class MessageType {
  kAuction,          ///< An auctioneer offers `task`; `cost` is its own bid.
  kBid,              ///< A bidder's `cost` for `task`, addressed to `recipient` (the auctioneer).
  kAwardCoalLeader,  ///< The auctioneer awards `task` to `recipient` at `cost`.
  kConfirm,          ///< The winner accepts `task`; addressed to `recipient` (the auctioneer).
  kExecution,        ///< The sender executes (or is committed to) `task` at `cost`.
  kAchievedTask,     ///< `task` is achieved (sent by its executor and re-broadcast by others);
                     ///< a batched relay lists several in `achieved` instead.
  kCancelExec,       ///< The sender stops executing, or cancels its auction of, `task`.
  kWarning,          ///< The sender's model contradicts a message it received; see `warning`.
  kMyLocation,       ///< Heartbeat of an agent that is not executing; carries no task.
};

/// What a Warning says about its task.
enum class WarningKind {
  kNone,
  kAchieved,     ///< The task is already achieved.
  kExecutedBy,   ///< The task is executed by `subject` at `cost`.
  kAuctionedBy,  ///< The task is under auction by `subject`, who knows `known_agents` agents.
};

/// One achieved task of a batched AchievedTask message: what a single AchievedTask about it
/// would carry in `task`, `task_id_hash` and `created`.
struct AchievedEntry {
  Task task;
  std::uint64_t task_id_hash = 0;
  std::vector<Task> created;
};

struct Message {
  MessageType type = MessageType::kMyLocation;
  /// Every message names its sender and the sender's capabilities and position, so that any
  /// message lets the receiver discover the sender.
  AgentId sender;
  CapabilitySet sender_capabilities;
  Vec2 sender_location;
  Turn sent_at = 0;
  /// The task the message is about; empty id for MyLocation.
  Task task;
  /// A hash of task.id that the sending DEMiR-CF fills in, so that the many receivers of one
  /// broadcast look the task up without hashing its id each. 0: not given (a receiver hashes
  /// the id). A receiver still compares the id itself, so a value that does not fit task.id
  /// costs a second look-up, never a wrong one. Clients leave it alone.
  std::uint64_t task_id_hash = 0;
  /// Auction: the auctioneer's own cost. Bid: the bid. Award: the winning cost.
  /// Execution: the executor's current cost. Warning kExecutedBy/kAuctionedBy: the subject's.
  double cost = 0.0;
  /// Bid, Confirm: the auctioneer. AwardCoalLeader: the winner. Empty for broadcasts.
  AgentId recipient;
  /// Execution and Warning kExecutedBy: the turn at which the executor expects to achieve the
  /// task (0: unknown).
  Turn estimated_achievement = 0;
  /// Auction and Warning kAuctionedBy: how many agent models the auctioneer holds.
  int known_agents = 0;
  WarningKind warning = WarningKind::kNone;
  /// Warning: the agent the warning is about (the executor or auctioneer).
  AgentId subject;
  /// Warning kExecutedBy/kAuctionedBy: when `subject` made the claim the warning relays (its
  /// own message's sent_at), so that a relayed claim expires when the original would.
  Turn claim_at = 0;
  /// AchievedTask and Warning(achieved): the tasks that achieving `task` created (for goal
  /// models: the goals its events triggered). A receiver learns them before it applies the
  /// achievement, so no agent can hear that a task is achieved without hearing what it created.
  std::vector<Task> created;
  /// AchievedTask of the batched bucket brigade (TimingConfig::achieved_relay kBatched): every
  /// achieved task the sender relays this cycle, in the order the seed's brigade would send
  /// them one message each; `task` and `created` are then empty. A receiver applies each entry
  /// as it would apply a single AchievedTask about that task from the same sender.
  std::vector<AchievedEntry> achieved;
};

std::string_view nameOf(MessageType type);
std::string_view nameOf(WarningKind kind);

}  // namespace collbing::core
