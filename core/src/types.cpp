#include <algorithm>
#include <cmath>
#include <string>

#include "collbing/base/hash.h"
#include "collbing/core/config.h"
#include "collbing/core/message.h"
#include "collbing/core/states.h"
#include "collbing/core/types.h"

namespace collbing::core {

Capability makeCapability(std::string_view name) {
  Capability c;
  c.key_ = base::fnv1a(name);
  c.name_ = std::string(name);
  return c;
}

CapabilitySet::CapabilitySet(std::initializer_list<Capability> caps) {
  for (const auto& c : caps) {
    insert(c);
  }
}

const std::vector<Capability>& CapabilitySet::emptyItems() {
  static const std::vector<Capability> kEmpty;
  return kEmpty;
}

void CapabilitySet::insert(const Capability& c) {
  const auto& items = this->items();
  auto it = std::lower_bound(items.begin(), items.end(), c);
  if (it != items.end() && *it == c) {
    return;
  }
  auto changed = std::make_shared<std::vector<Capability>>();
  changed->reserve(items.size() + 1);
  changed->insert(changed->end(), items.begin(), it);
  changed->push_back(c);
  changed->insert(changed->end(), it, items.end());
  items_ = std::move(changed);
}

bool CapabilitySet::contains(const Capability& c) const {
  return std::binary_search(items().begin(), items().end(), c);
}

bool CapabilitySet::containsAll(const CapabilitySet& required) const {
  if (items_ == required.items_) {
    return true;
  }
  return std::includes(items().begin(), items().end(), required.items().begin(),
                       required.items().end());
}

std::vector<std::string> validate(const TimingConfig& c) {
  std::vector<std::string> errors;
  const auto positive = [&](Turn v, const char* name) {
    if (v <= 0) {
      errors.push_back(std::string(name) + " (" + std::to_string(v) +
                       ") must be a positive number of turns");
    }
  };
  positive(c.auction_timeout, "auctionTimeout");
  positive(c.bid_timeout, "bidTimeout");
  positive(c.confirm_timeout, "confirmTimeout");
  positive(c.achieved_task_cycle, "achievedTaskCycle");
  positive(c.exec_msg_cycle, "execMsgCycle");
  positive(c.comms_timeout, "commsTimeout");
  const Turn needed = c.bid_timeout + c.confirm_timeout + c.exec_msg_cycle;
  if (c.auction_timeout < needed) {
    errors.push_back("auctionTimeout (" + std::to_string(c.auction_timeout) +
                     ") must be at least bidTimeout + confirmTimeout + execMsgCycle (" +
                     std::to_string(needed) + ")");
  }
  if (c.comms_timeout <= c.exec_msg_cycle) {
    errors.push_back("commsTimeout (" + std::to_string(c.comms_timeout) +
                     ") must be greater than execMsgCycle (" + std::to_string(c.exec_msg_cycle) +
                     ")");
  }
  return errors;
}

std::string_view nameOf(MessageType type) {
  switch (type) {
    case MessageType::kAuction:
      return "Auction";
    case MessageType::kBid:
      return "Bid";
    case MessageType::kAwardCoalLeader:
      return "AwardCoalLeader";
    case MessageType::kConfirm:
      return "Confirm";
    case MessageType::kExecution:
      return "Execution";
    case MessageType::kAchievedTask:
      return "AchievedTask";
    case MessageType::kCancelExec:
      return "CancelExec";
    case MessageType::kWarning:
      return "Warning";
    case MessageType::kMyLocation:
      return "MyLocation";
  }
  return "?";
}

std::string_view nameOf(WarningKind kind) {
  switch (kind) {
    case WarningKind::kNone:
      return "None";
    case WarningKind::kAchieved:
      return "Achieved";
    case WarningKind::kExecutedBy:
      return "ExecutedBy";
    case WarningKind::kAuctionedBy:
      return "AuctionedBy";
  }
  return "?";
}

std::string_view nameOf(AchievedRelay relay) {
  switch (relay) {
    case AchievedRelay::kEach:
      return "each";
    case AchievedRelay::kBatched:
      return "batched";
  }
  return "?";
}

std::string_view nameOf(TaskState s) {
  switch (s) {
    case TaskState::kAvailable:
      return "Available";
    case TaskState::kSelfAuctioned:
      return "SelfAuctioned";
    case TaskState::kOthersAuctioned:
      return "OthersAuctioned";
    case TaskState::kAwarded:
      return "Awarded";
    case TaskState::kSelfInexec:
      return "SelfInexec";
    case TaskState::kOthersInexec:
      return "OthersInexec";
    case TaskState::kUncertain:
      return "Uncertain";
    case TaskState::kAchieved:
      return "Achieved";
  }
  return "?";
}

std::string_view nameOf(AgentState s) {
  switch (s) {
    case AgentState::kIdle:
      return "Idle";
    case AgentState::kExecuting:
      return "Executing";
    case AgentState::kFailed:
      return "Failed";
  }
  return "?";
}

std::string_view nameOf(SelfState s) {
  switch (s) {
    case SelfState::kIdle:
      return "Idle";
    case SelfState::kAuctioning:
      return "Auctioning";
    case SelfState::kExecuting:
      return "Executing";
    case SelfState::kListening:
      return "Listening";
    case SelfState::kFailed:
      return "Failed";
  }
  return "?";
}

}  // namespace collbing::core
