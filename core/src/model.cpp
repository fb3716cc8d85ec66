#include "model.h"

#include <algorithm>
#include <cassert>
#include <utility>

namespace collbing::core::detail {

std::string_view nameOf(TaskEvent e) {
  switch (e) {
    case TaskEvent::kSelectedForAuction:
      return "SelectedForAuction";
    case TaskEvent::kAuctionReceived:
      return "AuctionReceived";
    case TaskEvent::kAwardedToSelf:
      return "AwardedToSelf";
    case TaskEvent::kAwardedToOther:
      return "AwardedToOther";
    case TaskEvent::kAuctionCanceled:
      return "AuctionCanceled";
    case TaskEvent::kReadyForExec:
      return "ReadyForExec";
    case TaskEvent::kAddedLocal:
      return "AddedLocal";
    case TaskEvent::kExecutionReceived:
      return "ExecutionReceived";
    case TaskEvent::kAchieved:
      return "Achieved";
    case TaskEvent::kCancelExecReceived:
      return "CancelExecReceived";
    case TaskEvent::kSelfCanceled:
      return "SelfCanceled";
    case TaskEvent::kAuctionTimeout:
      return "AuctionTimeout";
    case TaskEvent::kExecutorFailed:
      return "ExecutorFailed";
    case TaskEvent::kExecutionSilent:
      return "ExecutionSilent";
    case TaskEvent::kExecutorIdle:
      return "ExecutorIdle";
  }
  return "?";
}

std::optional<TaskState> transition(TaskState from, TaskEvent event) {
  using S = TaskState;
  using E = TaskEvent;
  switch (from) {
    case S::kAvailable:
    case S::kUncertain:
      switch (event) {
        case E::kSelectedForAuction:
          return S::kSelfAuctioned;
        case E::kAuctionReceived:
          return S::kOthersAuctioned;
        case E::kAwardedToSelf:
          return S::kAwarded;
        case E::kExecutionReceived:
          return S::kOthersInexec;
        case E::kAddedLocal:
          return S::kSelfInexec;
        case E::kAchieved:
          return S::kAchieved;
        case E::kCancelExecReceived:
          return S::kAvailable;  // seed 2.2.4
        default:
          return std::nullopt;
      }
    case S::kSelfAuctioned:
      switch (event) {
        case E::kAwardedToSelf:
          return S::kAwarded;
        case E::kAwardedToOther:
          return S::kOthersInexec;
        case E::kAuctionCanceled:
          return S::kAvailable;
        case E::kSelfCanceled:
          return S::kAvailable;
        case E::kAuctionReceived:
          return S::kOthersAuctioned;
        case E::kExecutionReceived:
          return S::kOthersInexec;
        case E::kAchieved:
          return S::kAchieved;
        default:
          return std::nullopt;
      }
    case S::kOthersAuctioned:
      switch (event) {
        case E::kAuctionReceived:
          return S::kOthersAuctioned;
        case E::kAwardedToSelf:
          return S::kAwarded;
        case E::kExecutionReceived:
          return S::kOthersInexec;
        case E::kAuctionTimeout:
          return S::kUncertain;
        case E::kExecutorFailed:
          return S::kUncertain;
        case E::kCancelExecReceived:
          return S::kAvailable;
        case E::kAchieved:
          return S::kAchieved;
        default:
          return std::nullopt;
      }
    case S::kAwarded:
      switch (event) {
        case E::kReadyForExec:
          return S::kSelfInexec;
        case E::kAwardedToSelf:
          return S::kAwarded;
        case E::kExecutionReceived:
          return S::kOthersInexec;
        case E::kSelfCanceled:
          return S::kAvailable;
        case E::kAchieved:
          return S::kAchieved;
        default:
          return std::nullopt;
      }
    case S::kSelfInexec:
      switch (event) {
        case E::kAchieved:
          return S::kAchieved;
        case E::kExecutionReceived:
          return S::kOthersInexec;
        case E::kSelfCanceled:
          return S::kAvailable;
        default:
          return std::nullopt;
      }
    case S::kOthersInexec:
      switch (event) {
        case E::kExecutionReceived:
          return S::kOthersInexec;
        case E::kAuctionReceived:
          return S::kOthersAuctioned;
        case E::kAwardedToSelf:
          return S::kAwarded;
        case E::kExecutorFailed:
        case E::kExecutionSilent:
          return S::kUncertain;
        case E::kCancelExecReceived:
        case E::kExecutorIdle:
          return S::kAvailable;
        case E::kAchieved:
          return S::kAchieved;
        default:
          return std::nullopt;
      }
    case S::kAchieved:
      return std::nullopt;
  }
  return std::nullopt;
}

ModelManager::ModelManager(Context& ctx, EventManager& events) : ctx_(ctx), events_(events) {}

TaskModel* ModelManager::findHashed(std::string_view id, std::uint64_t h) {
  if (TaskModel* own = by_id_.find(id, h)) {  // one hash for both indexes
    return own;
  }
  if (common_) {
    if (const TaskModel* shared = common_->base().find(id, h)) {
      return &materialize(*shared);  // a caller that may change it: copy it out first
    }
  }
  return nullptr;
}

TaskModel* ModelManager::find(const TaskId& id) {
  return findHashed(id.value, idHash(id.value));
}

TaskModel* ModelManager::find(const TaskId& id, std::uint64_t hash_hint) {
  if (hash_hint == 0) {
    return find(id);
  }
  if (TaskModel* t = findHashed(id.value, hash_hint)) {
    return t;  // the ids compared equal: the hint was right
  }
  // Unknown, or the hint does not fit the id: only a miss pays for the hash.
  const std::uint64_t h = idHash(id.value);
  return h == hash_hint ? nullptr : findHashed(id.value, h);
}

const TaskModel* ModelManager::find(const TaskId& id) const {
  const std::uint64_t h = idHash(id.value);
  if (const TaskModel* own = by_id_.find(id.value, h)) {
    return own;
  }
  return common_ ? common_->base().find(id.value, h) : nullptr;
}

TaskModel& ModelManager::materialize(const TaskModel& shared) {
  auto [it, inserted] = tasks_.try_emplace(shared.task.id, shared);
  assert(inserted);
  TaskModel& t = it->second;  // its id_hash is the shared model's
  by_id_.insert(&t, t.id_hash);
  by_state_[static_cast<std::size_t>(t.state)].insert(&t);
  return t;
}

std::size_t ModelManager::taskCount() const {
  std::size_t n = tasks_.size();
  if (common_) {
    for (const TaskModel& t : common_->base().models) {
      n += by_id_.find(t.task.id.value, t.id_hash) == nullptr ? 1 : 0;
    }
  }
  return n;
}

bool ModelManager::shareCommon(std::shared_ptr<const CommonTasks> common) {
  if (common_ || !common) {
    return false;
  }
  for (const auto& [id, t] : tasks_) {
    if (common->base().find(id.value) != nullptr) {
      return false;
    }
  }
  common_ = std::move(common);
  for (const TaskModel& t : common_->base().models) {
    CB_DEBUG(ctx_.log.model, "learned task '{}' (from the client, shared)", t.task.id.value);
  }
  if (on_change_) {
    // learn() tells the hook of every task, in the order the tasks are given.
    for (std::size_t k : common_->base().given) {  // tasks() order, without a look-up each
      on_change_(common_->base().models[k], TaskState::kAvailable);
    }
  }
  return true;
}

TaskModel& ModelManager::learn(const Task& task, bool discovered, std::uint64_t hash_hint) {
  assert(!task.id.empty());
  if (TaskModel* known = find(task.id, hash_hint)) {
    return *known;  // most messages are about known tasks: one hash look-up
  }
  auto [it, inserted] = tasks_.try_emplace(task.id);
  assert(inserted);
  TaskModel& t = it->second;
  t.task = task;
  t.id_hash = idHash(t.task.id.value);
  by_id_.insert(&t, t.id_hash);
  t.last_update = ctx_.now();
  by_state_[static_cast<std::size_t>(t.state)].insert(&t);
  CB_DEBUG(ctx_.log.model, "learned task '{}' ({})", task.id.value,
           discovered ? "from a message" : "from the client");
  if (discovered) {
    ctx_.agent.taskDiscovered(task);
  }
  if (on_change_) {
    on_change_(t, TaskState::kAvailable);
  }
  return t;
}

void ModelManager::introduce(TaskModel& t) {
  t.introduced = true;
  introduced_.insert(&t);
}

bool ModelManager::apply(const TaskId& id, TaskEvent event, const AgentId& who, double cost) {
  return apply(id, event, Claim{who, cost});
}

bool ModelManager::apply(const TaskId& id, TaskEvent event, const Claim& claim) {
  TaskModel* t = find(id);
  assert(t != nullptr);
  return apply(*t, event, claim);
}

bool ModelManager::apply(TaskModel& model, TaskEvent event, const Claim& claim) {
  TaskModel* t = &model;
  assert(std::as_const(*this).find(model.task.id) == t && "apply: not this agent's own model");
  const TaskId& id = t->task.id;  // never changes: task models are never erased nor renamed
  const AgentId& who = claim.who;
  const double cost = claim.cost;
  const TaskState from = t->state;
  const auto to = transition(from, event);
  if (!to) {
    CB_DEBUG(ctx_.log.model, "task '{}': {} ignored in {}", id.value, nameOf(event), nameOf(from));
    return false;
  }
  if (from != *to) {
    by_state_[static_cast<std::size_t>(from)].erase(t);
    by_state_[static_cast<std::size_t>(*to)].insert(t);
  }
  t->state = *to;
  t->last_update = ctx_.now();
  switch (*to) {
    case TaskState::kOthersAuctioned:
    case TaskState::kOthersInexec:
      if (t->executor != who || from != *to) {
        t->estimated_achievement = 0;
      }
      if (claim.estimate > 0) {
        t->estimated_achievement = claim.estimate;
      }
      if (!claim.relayed) {
        t->claim_direct = true;
        if (*to == TaskState::kOthersInexec) {
          t->relay_hold_until = 0;  // an executor heard directly: its own claim rules now
        }
      } else if (t->executor != who || from != *to || !t->claim_direct) {
        // Known only by relay: this agent cannot hear the executor, so the claim's silence
        // here proves nothing. The claim still ends on time (commsTimeout after it was made),
        // but the task is held back from this agent's own auctions for longer; a witness (an
        // agent that hears the executor) re-auctions it if the executor is dead.
        t->claim_direct = false;
        holdForRelay(*t, claim.sent_at < 0 ? ctx_.now() : claim.sent_at);
      }
      t->executor = who;
      t->executor_cost = cost;
      t->claim_at = claim.sent_at < 0 ? ctx_.now() : claim.sent_at;
      break;
    case TaskState::kAwarded:
    case TaskState::kSelfInexec:
    case TaskState::kSelfAuctioned:
      t->executor = ctx_.self;
      break;
    default:
      t->executor = {};
      t->executor_cost = 0.0;
      break;
  }
  if (*to == TaskState::kOthersAuctioned) {
    events_.schedule(ctx_.now() + ctx_.timing.auction_timeout, EventType::kAuctionTimeout, id.value,
                     t->id_hash, [this, id] { apply(id, TaskEvent::kAuctionTimeout); });
  } else if (from == TaskState::kOthersAuctioned) {
    events_.cancel(EventType::kAuctionTimeout, id.value, t->id_hash);
  }
  if (*to == TaskState::kUncertain && !t->local && !t->introduced && !t->known_to_all) {
    // Its claimant went silent: this agent adopts the task and announces it like one it
    // found (while it stays free and this agent will not take it), so that the knowledge of
    // it does not die with the claimant.
    introduce(*t);
  }
  if (*to == TaskState::kOthersInexec) {
    scheduleExecutionTimeout(*t);
  } else if (from == TaskState::kOthersInexec) {
    events_.cancel(EventType::kExecutionTimeout, id.value, t->id_hash);
  }
  if (from != *to) {
    CB_DEBUG(ctx_.log.model, "task '{}': {} -> {} on {}{}", id.value, nameOf(from), nameOf(*to),
             nameOf(event), who.empty() ? "" : " (" + who.value + ")");
    if (ctx_.observer != nullptr) {
      ctx_.observer->taskStateChanged(ctx_.self, t->task, from, *to, ctx_.now());
    }
  }
  if (on_change_) {
    on_change_(*t, from);
  }
  return true;
}

Turn ModelManager::relayHold() const {
  return ctx_.timing.auction_timeout + ctx_.timing.comms_timeout;
}

void ModelManager::holdForRelay(TaskModel& t, Turn claim_at) {
  const Turn until = claim_at + relayHold();
  if (until <= t.relay_hold_until || until <= ctx_.now()) {
    return;
  }
  t.relay_hold_until = until;
  // When the hold ends the task may be selected again: DPTSS must look.
  TaskModel* model = &t;
  events_.schedule(until, EventType::kRelayHoldEnd, t.task.id.value, t.id_hash, [this, model] {
    if (on_change_) {
      on_change_(*model, model->state);
    }
  });
}

void ModelManager::clearRelayHolds() {
  for (auto& [id, t] : tasks_) {  // shared models hold none
    t.relay_hold_until = 0;
  }
}

void ModelManager::scheduleExecutionTimeout(const TaskModel& t) {
  // An executor sends Execution every execMsgCycle; commsTimeout (> execMsgCycle) is the
  // silence the seed tolerates from an agent, and the same is tolerated from a task: the
  // claim ends commsTimeout turns after it was made (a relayed claim is as old as the
  // original). An estimate more than auctionTimeout in the past also ends it.
  Turn at = t.claim_at + ctx_.timing.comms_timeout;
  if (t.estimated_achievement > 0) {
    at = std::min(at, t.estimated_achievement + ctx_.timing.auction_timeout);
  }
  // The callback names the task by its model's id, which stays put (task models are never
  // erased): small enough for std::function to hold without an allocation.
  const TaskId* id = &t.task.id;
  auto fire = [this, id] {
    CB_INFO(ctx_.log.model, "task '{}': its executor's claim timed out", id->value);
    apply(TaskId(*id), TaskEvent::kExecutionSilent);
  };
  events_.schedule(at, EventType::kExecutionTimeout, id->value, t.id_hash, fire);
}

void ModelManager::scheduleCommsTimeout(AgentModel& a) {
  // The callback names the agent by its name record, which stays put: small enough for
  // std::function to hold without an allocation per message heard.
  const AgentName* rec = findName(a.id);
  assert(rec != nullptr);
  const std::string* name = &rec->name;
  events_.schedule(a.last_heard + ctx_.timing.comms_timeout, EventType::kCommsTimeout, *name,
                   rec->hash, [this, name] { agentSilent(AgentId{*name}); });
}

const ModelManager::AgentName* ModelManager::findName(const AgentId& id) const {
  // A sender's messages arrive one after another: the agent found last is checked first, a
  // compare of two short names instead of hashing one.
  if (last_agent_ != nullptr && sameId(last_agent_->name, id.value)) {
    return last_agent_;
  }
  const AgentName* rec = index_.find(id.value);
  if (rec != nullptr) {
    last_agent_ = rec;
  }
  return rec;
}

AgentModel* ModelManager::findAgent(const AgentId& id) {
  const AgentName* rec = findName(id);
  return rec == nullptr ? nullptr : &agents_[rec->pos];
}

AgentModel& ModelManager::addAgent(const AgentId& id, const CapabilitySet& caps, Vec2 location) {
  const AgentName* rec = findName(id);
  const bool inserted = rec == nullptr;
  if (inserted) {
    auto pos = std::lower_bound(agents_.begin(), agents_.end(), id,
                                [](const AgentModel& a, const AgentId& key) { return a.id < key; });
    const auto at = static_cast<std::size_t>(pos - agents_.begin());
    pos = agents_.insert(pos, AgentModel{});
    pos->id = id;
    for (auto& other : agent_names_) {  // the models after it moved one place
      other->pos += other->pos >= at ? 1 : 0;
    }
    auto fresh = std::make_unique<AgentName>();
    fresh->name = id.value;
    fresh->hash = idHash(fresh->name);
    fresh->pos = at;
    index_.insert(fresh.get(), fresh->hash);  // records stay put (each its own allocation)
    rec = fresh.get();
    last_agent_ = rec;
    agent_names_.push_back(std::move(fresh));
    CB_DEBUG(ctx_.log.model, "discovered agent '{}'", id.value);
  }
  AgentModel& a = agents_[rec->pos];
  if (!(a.capabilities == caps)) {
    a.capabilities = caps;  // compared first: most messages repeat what is known
  }
  a.location = location;
  // A sender heard several times in one turn needs its timeout moved only once.
  // Moving it is a postpone(): the same order as scheduling it again, without moving the
  // queue entry on every message heard.
  const Turn now = ctx_.now();
  if (inserted || a.last_heard != now) {
    a.last_heard = now;
    if (inserted || !events_.postpone(now + ctx_.timing.comms_timeout, EventType::kCommsTimeout,
                                      rec->name, rec->hash)) {
      scheduleCommsTimeout(a);
    }
  } else if (ctx_.timing.comms_timeout <= 0 &&
             !events_.isScheduled(EventType::kCommsTimeout, id.value)) {
    // Heard again in the turn that last_heard names: its timeout was scheduled or postponed
    // to now + commsTimeout then (or by restartCommsTimeouts, which schedules every agent
    // that is not failed, and an agent heard this turn is not), and only runs when due, after
    // this turn, and nothing cancels it but cancelAll, which restartCommsTimeouts follows. So
    // it is pending whenever commsTimeout is positive (the configuration requires it to exceed
    // execMsgCycle): the look-up is needed only for a timeout of zero or less.
    scheduleCommsTimeout(a);
  }
  assert(events_.isScheduled(EventType::kCommsTimeout, id.value));
  return a;
}

AgentModel& ModelManager::heard(const Message& m) {
  AgentModel& a = addAgent(m.sender, m.sender_capabilities, m.sender_location);
  const AgentState before = a.state;
  switch (m.type) {
    case MessageType::kExecution:
      a.state = AgentState::kExecuting;
      if (!sameId(a.task.value, m.task.id.value)) {
        a.task = m.task.id;  // most Executions repeat the task: no copy then
      }
      break;
    case MessageType::kMyLocation:
      a.state = AgentState::kIdle;
      a.task = {};
      releaseClaimsOf(m.sender, m.sent_at);
      break;
    case MessageType::kAchievedTask:
    case MessageType::kCancelExec:
      if (sameId(a.task.value, m.task.id.value)) {
        a.state = AgentState::kIdle;
        a.task = {};
      } else if (a.state == AgentState::kFailed) {
        a.state = AgentState::kIdle;
      }
      break;
    default:
      if (a.state == AgentState::kFailed) {
        a.state = a.task.empty() ? AgentState::kIdle : AgentState::kExecuting;
      }
      break;
  }
  if (before == AgentState::kFailed && a.state != AgentState::kFailed) {
    CB_INFO(ctx_.log.model, "agent '{}' is heard again", a.id.value);
  }
  return a;
}

void ModelManager::releaseClaimsOf(const AgentId& id, Turn idle_since) {
  std::vector<TaskId> released;
  for (const TaskModel* t : inState(TaskState::kOthersInexec)) {
    if (t->claim_at < idle_since && sameId(t->executor.value, id.value)) {
      released.push_back(t->task.id);
    }
  }
  for (const auto& tid : released) {
    CB_DEBUG(ctx_.log.model, "task '{}': its executor '{}' reports no commitment", tid.value,
             id.value);
    apply(tid, TaskEvent::kExecutorIdle);
  }
}

void ModelManager::agentSilent(const AgentId& id) {
  AgentModel* a = findAgent(id);
  if (a == nullptr || a->state == AgentState::kFailed) {
    return;
  }
  CB_INFO(ctx_.log.model, "agent '{}' silent for {} turns: taken as failed", id.value,
          ctx_.timing.comms_timeout);
  a->state = AgentState::kFailed;
  a->task = {};
  std::vector<const TaskModel*> held;
  for (TaskState s : {TaskState::kOthersAuctioned, TaskState::kOthersInexec}) {
    for (const TaskModel* t : inState(s)) {
      if (t->executor == id) {
        held.push_back(t);
      }
    }
  }
  std::sort(held.begin(), held.end(), ById{});
  std::vector<TaskId> affected;
  for (const TaskModel* t : held) {
    affected.push_back(t->task.id);
  }
  for (const auto& tid : affected) {
    apply(tid, TaskEvent::kExecutorFailed);
  }
}

const AgentModel* ModelManager::agent(const AgentId& id) const {
  const AgentName* rec = findName(id);
  return rec == nullptr ? nullptr : &agents_[rec->pos];
}

bool ModelManager::alive(const AgentId& id) const {
  const AgentModel* a = agent(id);
  return a != nullptr && a->state != AgentState::kFailed;
}

int ModelManager::liveAgentCount() const {
  int n = 0;
  for (const auto& a : agents_) {
    n += a.state != AgentState::kFailed ? 1 : 0;
  }
  return n;
}

void ModelManager::restartCommsTimeouts() {
  for (auto& a : agents_) {
    if (a.state != AgentState::kFailed) {
      a.last_heard = ctx_.now();
      scheduleCommsTimeout(a);
    }
  }
}

std::vector<const TaskModel*> ModelManager::commitments() const {
  std::vector<const TaskModel*> out;
  for (TaskState s : {TaskState::kAwarded, TaskState::kSelfInexec}) {
    for (const TaskModel* t : inState(s)) {
      if (!t->local) {
        out.push_back(t);
      }
    }
  }
  std::sort(out.begin(), out.end(), ById{});
  return out;
}

const Task* ModelManager::currentTask() const {
  if (!current) {
    return nullptr;
  }
  const TaskModel* t = find(*current);
  return t == nullptr ? nullptr : &t->task;
}

void ModelManager::broadcastStatus() {
  const auto committed = commitments();
  if (committed.empty()) {
    ctx_.send(ctx_.makeMessage(MessageType::kMyLocation));
    return;
  }
  for (const TaskModel* t : committed) {
    sendExecution(*t);
  }
}

void ModelManager::sendExecution(const TaskModel& t) {
  Message m = ctx_.makeMessage(MessageType::kExecution, &t.task);
  m.cost = commitmentCost(t.task);
  m.estimated_achievement = ctx_.agent.estimateAchievementTime(t.task);
  ctx_.send(std::move(m));
}

}  // namespace collbing::core::detail

namespace collbing::core {

CommonTasks::CommonTasks(std::vector<Task> tasks) : tasks_(std::move(tasks)) {
  auto base = std::make_unique<detail::TaskBase>();
  base->models.reserve(tasks_.size());
  for (const Task& task : tasks_) {
    detail::TaskModel t;
    t.task = task;
    t.known_to_all = true;  // what newTask(task, kKnownToAll) makes of an unknown task
    base->models.push_back(std::move(t));
  }
  std::sort(
      base->models.begin(), base->models.end(),
      [](const detail::TaskModel& a, const detail::TaskModel& b) { return a.task.id < b.task.id; });
  for (detail::TaskModel& t : base->models) {
    t.id_hash = detail::idHash(t.task.id.value);
    assert(base->index.find(t.task.id.value, t.id_hash) == nullptr &&
           "CommonTasks: duplicate task id");
    base->index.insert(&t, t.id_hash);  // models never move from here on
  }
  base->given.reserve(tasks_.size());
  for (const Task& task : tasks_) {
    const detail::TaskModel* t = base->find(task.id.value);
    assert(t != nullptr);
    base->given.push_back(static_cast<std::size_t>(t - base->models.data()));
  }
  base_ = std::move(base);
}

CommonTasks::~CommonTasks() = default;

}  // namespace collbing::core

namespace collbing::core::detail {

double ModelManager::commitmentCost(const Task& task) const {
  return ctx_.ownCost(task, currentTask(), &agentViews());
}

}  // namespace collbing::core::detail
