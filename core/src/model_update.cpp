#include "model_update.h"

namespace collbing::core::detail {

namespace {
/// The same task ids in the same order.
bool sameTasks(const std::vector<Task>& a, const std::vector<Task>& b) {
  if (a.size() != b.size()) {
    return false;
  }
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (!sameId(a[k].id.value, b[k].id.value)) {
      return false;
    }
  }
  return true;
}
}  // namespace

ModelUpdateMgr::ModelUpdateMgr(Context& ctx, ModelManager& models, AuctionManager& auctions,
                               SystemConsistencyMgr& consistency, Hooks hooks)
    : ctx_(ctx),
      models_(models),
      auctions_(auctions),
      consistency_(consistency),
      hooks_(std::move(hooks)) {}

void ModelUpdateMgr::receive(const Message& m) {
  if (ctx_.silenced || sameId(m.sender.value, ctx_.self.value)) {
    return;
  }
  ++ctx_.counters.received;
  if (m.type == MessageType::kAchievedTask && !m.achieved.empty()) {
    receiveBatch(m);
    return;
  }
  models_.heard(m);
  if (m.type == MessageType::kMyLocation || m.task.id.empty()) {
    return;
  }
  receiveAbout(m, m.task, m.task_id_hash, m.created);
}

void ModelUpdateMgr::receiveBatch(const Message& m) {
  // The single AchievedTask about each entry, but for the task itself, which receiveAbout
  // reads from the entry: heard() and the consistency check read only the id of the message's
  // task, so the entry's task, parameters and created tasks are not copied.
  Message one;
  one.type = MessageType::kAchievedTask;
  one.sender = m.sender;
  one.sender_capabilities = m.sender_capabilities;
  one.sender_location = m.sender_location;
  one.sent_at = m.sent_at;
  one.recipient = m.recipient;
  for (const AchievedEntry& e : m.achieved) {
    if (ctx_.silenced) {
      return;  // as receive() checks for each single message
    }
    one.task.id = e.task.id;
    one.task_id_hash = e.task_id_hash;
    models_.heard(one);
    if (!e.task.id.empty()) {
      receiveAbout(one, e.task, e.task_id_hash, e.created);
    }
  }
}

void ModelUpdateMgr::receiveAbout(const Message& m, const Task& task, std::uint64_t task_id_hash,
                                  const std::vector<Task>& created) {
  // What an achievement created is learned first, then the task itself: any message that
  // carries a task teaches it.
  const bool achieved_news =
      m.type == MessageType::kAchievedTask ||
      (m.type == MessageType::kWarning && m.warning == WarningKind::kAchieved);
  // A task this agent knows whose created tasks it learned from the same list before needs no
  // look-up of them: learn() of a known task changes nothing (and finding the task first
  // changes no order: models are indexed, never iterated in the order they were copied out).
  TaskModel* known = nullptr;
  if (achieved_news && !created.empty()) {
    known = models_.find(task.id, task_id_hash);
  }
  if (achieved_news &&
      (known == nullptr || !known->created_known || !sameTasks(known->created, created))) {
    for (const Task& c : created) {
      models_.learn(c, /*discovered=*/true);
    }
  }
  TaskModel& learned =
      known != nullptr ? *known : models_.learn(task, /*discovered=*/true, task_id_hash);
  if (achieved_news && !created.empty() && !learned.created_known) {
    if (learned.created.empty()) {
      learned.created = created;  // so this agent's bucket brigade relays them too
    }
    // Every task of created was learned just above.
    learned.created_known = sameTasks(learned.created, created);
  }
  if (consistency_.check(m, learned) == Verdict::kInconsistent) {
    CB_DEBUG(ctx_.log.modelupdate, "{} from '{}' about '{}' inconsistent: not applied",
             nameOf(m.type), m.sender.value, task.id.value);
    return;
  }
  TaskModel& t = learned;  // find(m.task.id): task models stay where they are
  switch (m.type) {
    case MessageType::kAuction:
      onAuction(m, t);
      break;
    case MessageType::kBid:
      if (m.recipient == ctx_.self) {
        auctions_.onBid(m);
      }
      break;
    case MessageType::kAwardCoalLeader:
      onAward(m, t);
      break;
    case MessageType::kConfirm:
      if (m.recipient == ctx_.self) {
        auctions_.onConfirm(m);
      }
      break;
    case MessageType::kExecution:
      onExecution(m, t, m.sender);
      break;
    case MessageType::kAchievedTask:
      onAchieved(t);
      break;
    case MessageType::kCancelExec:
      models_.apply(t, TaskEvent::kCancelExecReceived);
      break;
    case MessageType::kWarning:
      switch (m.warning) {
        case WarningKind::kAchieved:
          onAchieved(t);
          break;
        case WarningKind::kExecutedBy:
          onExecution(m, t, m.subject);
          break;
        case WarningKind::kAuctionedBy:
          if (models_.apply(t, TaskEvent::kAuctionReceived, Claim{m.subject, 0.0, m.claim_at})) {
            bidIfCapable(t);
          }
          break;
        case WarningKind::kNone:
          break;
      }
      break;
    case MessageType::kMyLocation:
      break;
  }
}

void ModelUpdateMgr::bidIfCapable(const TaskModel& t) {
  if (t.state != TaskState::kOthersAuctioned || t.excluded || !ctx_.canExecute(t.task) ||
      !hooks_.can_accept_more()) {
    return;
  }
  Message bid = ctx_.makeMessage(MessageType::kBid, &t.task);
  bid.recipient = t.executor;
  bid.cost = models_.commitmentCost(t.task);
  bid_basis_[t.task.id] = models_.current;
  ctx_.send(std::move(bid));
}

void ModelUpdateMgr::onAuction(const Message& m, TaskModel& t) {
  if (models_.apply(t, TaskEvent::kAuctionReceived, Claim{m.sender, m.cost, m.sent_at})) {
    bidIfCapable(t);
  }
}

void ModelUpdateMgr::onAward(const Message& m, TaskModel& t) {
  if (m.recipient != ctx_.self) {
    // Someone else won: the auction is still settling; keep the task off the free list.
    if (isFree(t.state)) {
      models_.apply(t, TaskEvent::kAuctionReceived, Claim{m.sender, m.cost, m.sent_at});
    }
    return;
  }
  const bool already = t.state == TaskState::kAwarded || t.state == TaskState::kSelfInexec;
  if (!already) {
    // A bid holds only for the commitment it was costed with: an agent that bid while idle and
    // has started another task since would queue the award behind it, at a cost it never bid.
    // It declines; the auctioneer's confirm timeout frees the task for an agent that is free.
    const auto basis = bid_basis_.find(t.task.id);
    const bool stale = basis != bid_basis_.end() && basis->second != models_.current;
    if (basis != bid_basis_.end()) {
      bid_basis_.erase(basis);
    }
    if (stale || t.excluded || !ctx_.canExecute(t.task) || !hooks_.can_accept_more() ||
        !transition(t.state, TaskEvent::kAwardedToSelf)) {
      CB_DEBUG(ctx_.log.modelupdate, "award of '{}' declined", t.task.id.value);
      return;
    }
    // Won in another agent's auction while this agent's own auction for it is open: the own
    // auction ends (its bystanders free the task; this agent's Execution follows).
    auctions_.abandon(t.task.id, /*free_task=*/false);
    models_.apply(t, TaskEvent::kAwardedToSelf);
  }
  Message confirm = ctx_.makeMessage(MessageType::kConfirm, &t.task);
  confirm.recipient = m.sender;
  confirm.cost = m.cost;
  ctx_.send(std::move(confirm));
}

void ModelUpdateMgr::onExecution(const Message& m, TaskModel& t, const AgentId& executor) {
  // A bystander that hears two executors keeps the cheaper one (the two settle it themselves),
  // but only while that one's claim is fresh: it was made at most execMsgCycle turns before
  // this one, so it is still sending Execution messages.
  if (t.state == TaskState::kOthersInexec && !sameId(t.executor.value, executor.value) &&
      models_.alive(t.executor) &&
      (m.type == MessageType::kWarning ? m.claim_at : m.sent_at) - t.claim_at <=
          ctx_.timing.exec_msg_cycle &&
      beats(t.executor_cost, t.executor, m.cost, executor)) {
    return;
  }
  const Turn claim_at = m.type == MessageType::kWarning ? m.claim_at : m.sent_at;
  models_.apply(t, TaskEvent::kExecutionReceived,
                Claim{executor, m.cost, claim_at, m.estimated_achievement,
                      /*relayed=*/!sameId(executor.value, m.sender.value)});
}

void ModelUpdateMgr::onAchieved(TaskModel& t) {
  if (t.state == TaskState::kAchieved) {
    return;
  }
  const TaskId id = t.task.id;
  if (t.state == TaskState::kSelfInexec || t.state == TaskState::kAwarded) {
    hooks_.stop_execution(id);
    ctx_.send(ctx_.makeMessage(MessageType::kCancelExec, &t.task));
  }
  if (auctions_.isOpen(id)) {
    auctions_.cancel(id);
  }
  models_.apply(id, TaskEvent::kAchieved);
  ctx_.agent.taskAchievedByOther(t.task);
}

void ModelUpdateMgr::broadcastAchievedTasks() {
  if (ctx_.timing.achieved_relay == AchievedRelay::kBatched) {
    Message batch = ctx_.makeMessage(MessageType::kAchievedTask);
    for (const TaskModel* t : models_.inState(TaskState::kAchieved)) {
      if (!t->local) {
        batch.achieved.push_back({t->task, idHash(t->task.id.value), t->created});
      }
    }
    if (!batch.achieved.empty()) {
      ctx_.send(std::move(batch));
    }
    return;
  }
  for (const TaskModel* t : models_.inState(TaskState::kAchieved)) {
    if (!t->local) {
      Message m = ctx_.makeMessage(MessageType::kAchievedTask, &t->task);
      m.created = t->created;
      ctx_.send(std::move(m));
    }
  }
}

}  // namespace collbing::core::detail
