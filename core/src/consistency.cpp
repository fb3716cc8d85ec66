#include "consistency.h"

namespace collbing::core::detail {

SystemConsistencyMgr::SystemConsistencyMgr(Context& ctx, ModelManager& models,
                                           AuctionManager& auctions,
                                           std::function<void(const TaskId&)> stop_execution)
    : ctx_(ctx), models_(models), auctions_(auctions), stop_execution_(std::move(stop_execution)) {}

double SystemConsistencyMgr::ownCost(const Task& task) const {
  return models_.commitmentCost(task);
}

bool SystemConsistencyMgr::takenAsFailed(const AgentId& id) const {
  const AgentModel* a = models_.agent(id);
  return a != nullptr && a->state == AgentState::kFailed;
}

bool SystemConsistencyMgr::ownExecutionWins(double own_cost, const AgentId& other,
                                            double cost) const {
  return beats(own_cost, ctx_.self, cost, other);
}

bool SystemConsistencyMgr::ownAuctionWins(const AgentId& other, int other_known) const {
  const int own_known = models_.liveAgentCount();
  if (own_known != other_known) {
    return own_known > other_known;
  }
  return ctx_.self < other;
}

void SystemConsistencyMgr::warn(const Message& about, WarningKind kind, const AgentId& subject,
                                double cost) {
  Message w = ctx_.makeMessage(MessageType::kWarning, &about.task);
  w.warning = kind;
  if (kind == WarningKind::kAchieved) {
    if (const TaskModel* t = models_.find(about.task.id)) {
      w.created = t->created;
    }
  }
  w.subject = subject;
  w.cost = cost;
  w.claim_at = ctx_.now();
  if (subject != ctx_.self && kind != WarningKind::kAchieved) {
    if (const TaskModel* t = models_.find(about.task.id)) {
      w.claim_at = t->claim_at;  // relayed: as old as the claim it repeats
    }
  }
  if (kind == WarningKind::kExecutedBy) {
    if (subject == ctx_.self) {
      w.estimated_achievement = ctx_.agent.estimateAchievementTime(about.task);
    } else if (const TaskModel* t = models_.find(about.task.id)) {
      w.estimated_achievement = t->estimated_achievement;
    }
  }
  w.recipient = about.sender;
  w.known_agents = models_.liveAgentCount();
  CB_INFO(ctx_.log.consistency, "warning '{}' about '{}': {} {}", about.sender.value,
          about.task.id.value, nameOf(kind), subject.value);
  ctx_.send(std::move(w));
}

Verdict SystemConsistencyMgr::check(const Message& m) {
  if (m.type == MessageType::kMyLocation) {
    return Verdict::kConsistent;
  }
  TaskModel* t = models_.find(m.task.id);
  if (t == nullptr) {
    return Verdict::kConsistent;
  }
  return check(m, *t);
}

Verdict SystemConsistencyMgr::check(const Message& m, TaskModel& model) {
  if (m.type == MessageType::kMyLocation) {
    return Verdict::kConsistent;
  }
  TaskModel* t = &model;
  // References, not copies: task models are never erased, and `m` outlives the check.
  const TaskId& id = t->task.id;
  const bool for_me = m.recipient.empty() || sameId(m.recipient.value, ctx_.self.value);

  // C1: a message that treats an achieved task as open gets a Warning(achieved).
  if (t->state == TaskState::kAchieved) {
    switch (m.type) {
      case MessageType::kAuction:
      case MessageType::kAwardCoalLeader:
      case MessageType::kExecution:
      case MessageType::kBid:
      case MessageType::kConfirm:
        if (for_me || m.type == MessageType::kExecution || m.type == MessageType::kAuction) {
          warn(m, WarningKind::kAchieved, {}, 0.0);
        }
        return Verdict::kInconsistent;
      case MessageType::kWarning:
        if (m.warning != WarningKind::kAchieved) {
          warn(m, WarningKind::kAchieved, {}, 0.0);
        }
        return Verdict::kInconsistent;
      default:
        return Verdict::kInconsistent;
    }
  }

  const bool executing_or_awarded =
      !t->local && (t->state == TaskState::kSelfInexec || t->state == TaskState::kAwarded);
  const bool own_auction = t->state == TaskState::kSelfAuctioned && auctions_.isOpen(id);

  // The claim a message makes: "X executes the task at cost c" or "X auctions it".
  const bool claims_execution =
      m.type == MessageType::kExecution ||
      (m.type == MessageType::kWarning && m.warning == WarningKind::kExecutedBy);
  const bool claims_auction =
      m.type == MessageType::kAuction ||
      (m.type == MessageType::kWarning && m.warning == WarningKind::kAuctionedBy);
  const AgentId& claimant = m.type == MessageType::kWarning ? m.subject : m.sender;

  if (claims_execution) {
    if (claimant == ctx_.self) {
      return Verdict::kInconsistent;  // someone relays our own claim back to us
    }
    if (m.type == MessageType::kWarning && takenAsFailed(claimant)) {
      return Verdict::kInconsistent;  // we know that executor failed
    }
    // C2: two agents execute the same single-robot task: the lower cost continues.
    if (executing_or_awarded) {
      const double own = ownCost(t->task);
      if (ownExecutionWins(own, claimant, m.cost)) {
        if (m.type == MessageType::kExecution) {
          warn(m, WarningKind::kExecutedBy, ctx_.self, own);
        }
        return Verdict::kInconsistent;
      }
      CB_INFO(ctx_.log.consistency, "'{}' executes '{}' at {} < {}: this agent yields",
              claimant.value, id.value, m.cost, own);
      stop_execution_(id);
      return Verdict::kConsistent;
    }
    // C3: our auction for a task somebody executes is pointless: cancel it.
    if (own_auction) {
      auctions_.abandon(id, /*free_task=*/false);  // applied next: SelfAuctioned -> OthersInexec
      return Verdict::kConsistent;
    }
    return Verdict::kConsistent;
  }

  if (claims_auction) {
    if (claimant == ctx_.self) {
      return Verdict::kInconsistent;
    }
    if (m.type == MessageType::kWarning && takenAsFailed(claimant)) {
      return Verdict::kInconsistent;  // we know that auctioneer failed
    }
    // C5: an auction for a task this agent executes or was awarded.
    if (executing_or_awarded) {
      if (m.type == MessageType::kAuction) {
        warn(m, WarningKind::kExecutedBy, ctx_.self, ownCost(t->task));
      }
      return Verdict::kInconsistent;
    }
    // C4: two auctioneers: the one with more agent models continues, then the lower id.
    if (own_auction) {
      if (ownAuctionWins(claimant, m.known_agents)) {
        if (m.type == MessageType::kAuction) {
          warn(m, WarningKind::kAuctionedBy, ctx_.self, 0.0);
        }
        return Verdict::kInconsistent;
      }
      CB_INFO(ctx_.log.consistency, "'{}' also auctions '{}' and wins: this agent yields",
              claimant.value, id.value);
      auctions_.abandon(id, /*free_task=*/false);  // applied next: -> OthersAuctioned
      return Verdict::kConsistent;
    }
    // C6: an auction for a task a live agent is known to execute.
    if (m.type == MessageType::kAuction && t->state == TaskState::kOthersInexec &&
        t->executor != claimant && models_.alive(t->executor)) {
      warn(m, WarningKind::kExecutedBy, t->executor, t->executor_cost);
      return Verdict::kInconsistent;
    }
    return Verdict::kConsistent;
  }

  // C7: a cancellation counts only from the agent our model names (and not when it is older
  // than that agent's latest claim), or for an Uncertain task.
  if (m.type == MessageType::kCancelExec) {
    const bool from_holder =
        t->executor == m.sender && m.sent_at >= t->claim_at &&
        (t->state == TaskState::kOthersInexec || t->state == TaskState::kOthersAuctioned);
    return from_holder || t->state == TaskState::kUncertain ? Verdict::kConsistent
                                                            : Verdict::kInconsistent;
  }
  return Verdict::kConsistent;
}

}  // namespace collbing::core::detail
