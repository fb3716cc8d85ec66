#include "collbing/core/demircf.h"

#include <cassert>
#include <deque>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

#include <spdlog/sinks/sink.h>

#include "allocation.h"
#include "consistency.h"
#include "context.h"
#include "dptss.h"
#include "event_manager.h"
#include "model.h"
#include "model_update.h"

namespace collbing::core {
namespace detail {

Loggers Loggers::create(const AgentId& self, const LogConfig& config) {
  Loggers l;
  if (!config.sink) {
    return l;
  }
  const auto make = [&](const char* module) {
    auto logger =
        std::make_shared<spdlog::logger>(std::string(module) + "[" + self.value + "]", config.sink);
    logger->set_level(config.level);
    return logger;
  };
  l.root = make("demircf");
  l.allocation = make("demircf.allocation");
  l.consistency = make("demircf.consistency");
  l.dptss = make("demircf.dptss");
  l.model = make("demircf.model");
  l.modelupdate = make("demircf.modelupdate");
  l.event = make("demircf.event");
  return l;
}

}  // namespace detail

using namespace detail;

struct DEMiRCF::Impl {
  Impl(AgentId self, CapabilitySet caps, TimingConfig timing, Dependencies deps,
       const LogConfig& log, DptssConfig dptss_config)
      : ctx(std::move(self), std::move(caps), timing, deps, log),
        models(ctx, events),
        auctions(ctx, events, models, [this] { return canAcceptMore(); }),
        consistency(ctx, models, auctions, [this](const TaskId& id) { yieldTask(id); }),
        update(
            ctx, models, auctions, consistency,
            {[this](const TaskId& id) { stopExecution(id); }, [this] { return canAcceptMore(); }}),
        dptss(ctx, models, auctions, dptss_config),
        queue_awards(dptss_config.queue_awards) {
    models.setChangeHook([this](const TaskModel&, TaskState) { selection_needed = true; });
    startCycles();
  }

  Context ctx;
  EventManager events;
  ModelManager models;
  AuctionManager auctions;
  SystemConsistencyMgr consistency;
  ModelUpdateMgr update;
  Dptss dptss;
  bool queue_awards;
  bool selection_needed = true;
  bool listening = false;
  std::deque<TaskId> local_queue;  ///< addTask tasks waiting for this agent to be free
  /// Tasks this agent gave up (CancelExec sent), with the last turn at which the CancelExec is
  /// repeated: one lost copy must not leave another agent holding this agent as executor.
  std::map<TaskId, Turn> releases;

  void startCycles() {
    const Turn now = ctx.now();
    events.scheduleCyclic(now, ctx.timing.exec_msg_cycle, EventType::kStatusCycle, "", [this] {
      repeatReleases();
      models.broadcastStatus();
    });
    events.scheduleCyclic(now + ctx.timing.achieved_task_cycle, ctx.timing.achieved_task_cycle,
                          EventType::kAchievedTaskCycle, "",
                          [this] { update.broadcastAchievedTasks(); });
  }

  SelfState selfState() const {
    if (ctx.silenced) {
      return SelfState::kFailed;
    }
    if (listening) {
      return SelfState::kListening;
    }
    if (models.current) {
      return SelfState::kExecuting;
    }
    return auctions.hasSelectedAuction() ? SelfState::kAuctioning : SelfState::kIdle;
  }

  /// At most one task waits in Awarded: an agent that has one bids on nothing more. Without
  /// queue_awards, a committed agent takes on nothing more at all.
  bool canAcceptMore() const {
    if (!queue_awards && models.current) {
      return false;
    }
    for (const TaskModel* t : models.inState(TaskState::kAwarded)) {
      if (models.current != t->task.id) {
        return false;
      }
    }
    return true;
  }

  void stopExecution(const TaskId& id) {
    if (models.current == id) {
      models.current.reset();
      const TaskModel* t = std::as_const(models).find(id);
      assert(t != nullptr);
      CB_INFO(ctx.log.root, "stopping execution of '{}'", id.value);
      ctx.agent.cancelTaskExecution(t->task);
    }
    selection_needed = true;
  }

  /// Broadcasts CancelExec for `t`, which this agent gave up, and repeats it with every status
  /// broadcast for the next commsTimeout turns (by then the others' execution timeouts have
  /// freed it anyway).
  void release(const TaskModel& t) {
    if (t.local) {
      return;
    }
    ctx.send(ctx.makeMessage(MessageType::kCancelExec, &t.task));
    releases[t.task.id] = ctx.now() + ctx.timing.comms_timeout;
  }

  void repeatReleases() {
    for (auto it = releases.begin(); it != releases.end();) {
      // Read-only: the non-const look-up would copy a shared model out of the snapshot.
      const TaskModel* t = std::as_const(models).find(it->first);
      const bool retaken = t == nullptr || t->state == TaskState::kAchieved ||
                           t->state == TaskState::kSelfAuctioned ||
                           t->state == TaskState::kAwarded || t->state == TaskState::kSelfInexec;
      if (retaken || it->second < ctx.now()) {
        it = releases.erase(it);
        continue;
      }
      ctx.send(ctx.makeMessage(MessageType::kCancelExec, &t->task));
      ++it;
    }
  }

  /// Rule C2 lost: another agent executes `id` at a lower cost.
  void yieldTask(const TaskId& id) {
    stopExecution(id);
    if (const TaskModel* t = std::as_const(models).find(id)) {
      release(*t);
    }
  }

  void startExecution(const TaskModel& t) {
    models.current = t.task.id;
    CB_INFO(ctx.log.dptss, "executing '{}'", t.task.id.value);
    ctx.agent.changeTask(t.task);
  }

  /// Picks and starts this agent's next task when it is free to (DPTSS).
  void select() {
    if (ctx.silenced || listening || models.current) {
      return;
    }
    while (!local_queue.empty()) {
      const TaskId id = local_queue.front();
      local_queue.pop_front();
      TaskModel* t = models.find(id);
      if (t != nullptr && models.apply(id, TaskEvent::kAddedLocal)) {
        startExecution(*t);
        return;
      }
    }
    if (!selection_needed) {
      return;
    }
    selection_needed = false;
    const Selection s = dptss.selectTask();
    switch (s.kind) {
      case Selection::Kind::kNone:
      case Selection::Kind::kKeep:
        break;
      case Selection::Kind::kExecuteAwarded:
        startExecution(*s.task);
        break;
      case Selection::Kind::kAuction:
        if (!auctions.hasSelectedAuction()) {
          CB_DEBUG(ctx.log.dptss, "selected '{}' at cost {}: auctioning", s.task->task.id.value,
                   s.cost);
          auctions.start(s.task->task, s.cost, /*selected=*/true);
        }
        break;
    }
  }

  /// Auctions tasks this agent introduced but will not take soon, so that others learn them.
  void announce() {
    if (listening) {
      return;
    }
    std::vector<const TaskModel*> pending;
    const bool free_agent = !models.current;
    for (const TaskModel* t : models.introduced()) {
      const TaskId& id = t->task.id;
      if (t->local || !isFree(t->state) || auctions.isOpen(id) ||
          events.isScheduled(EventType::kReannounce, id.value) || models.heldByRelay(*t)) {
        continue;
      }
      const bool would_take = free_agent && !t->excluded && ctx.canExecute(t->task);
      if (!would_take) {
        pending.push_back(t);
      }
    }
    for (const TaskModel* t : pending) {
      std::optional<double> own;
      if (!t->excluded && ctx.canExecute(t->task) && canAcceptMore()) {
        own = ctx.ownCost(t->task, models.currentTask(), &models.agentViews());
      }
      const TaskId id = t->task.id;
      auctions.start(t->task, own, /*selected=*/false);
      // Whatever happens to this auction, do not announce the task again for a while.
      events.schedule(ctx.now() + ctx.timing.auction_timeout, EventType::kReannounce, id.value,
                      [] {});
    }
  }

  void restartAfterRecovery(const std::optional<TaskId>& resume) {
    events.cancelAll();
    auctions.abandonAll();
    const std::optional<TaskId> was_current = models.current;
    models.current.reset();
    std::vector<TaskId> dropped;
    models.forEachTask([&](const TaskModel& t) {
      if ((t.state == TaskState::kSelfInexec || t.state == TaskState::kAwarded) &&
          t.task.id != resume) {
        dropped.push_back(t.task.id);
      }
    });
    for (const auto& id : dropped) {
      TaskModel* t = models.find(id);
      models.apply(id, TaskEvent::kSelfCanceled);
      if (t->local) {
        local_queue.push_back(id);
      } else {
        release(*t);
      }
    }
    if (resume) {
      // The client goes on with this task: it stays this agent's; its Execution message goes
      // out at once, and rule C2 settles it with any agent that took it over meanwhile.
      const TaskModel* t = models.find(*resume);
      if (was_current == resume) {
        models.current = resume;
      }
      if (!t->local) {
        models.sendExecution(*t);
      }
    }
    models.forEachTask([&](const TaskModel& t) {
      if (t.state == TaskState::kOthersAuctioned) {
        const TaskId tid = t.task.id;
        events.schedule(ctx.now() + ctx.timing.auction_timeout, EventType::kAuctionTimeout,
                        tid.value, [this, tid] { models.apply(tid, TaskEvent::kAuctionTimeout); });
      } else if (t.state == TaskState::kOthersInexec) {
        models.scheduleExecutionTimeout(t);
      }
    });
    models.restartCommsTimeouts();
    models.clearRelayHolds();  // their end events were cancelled; what it knew is stale anyway
    startCycles();
    listening = true;
    events.schedule(ctx.now() + ctx.timing.comms_timeout, EventType::kListenEnd, "", [this] {
      listening = false;
      selection_needed = true;
    });
  }

  TaskModel& expectTask(const TaskId& id) {
    TaskModel* t = models.find(id);
    assert(t != nullptr && "task update for a task DEMiR-CF does not know");
    return *t;
  }

  /// The execution side gave up `id` (cancelled or unachievable).
  void dropOwn(const TaskId& id) {
    TaskModel& t = expectTask(id);
    if (models.current == id) {
      models.current.reset();
    }
    auctions.abandon(id);  // an own auction for it ends with a CancelExec
    if ((t.state == TaskState::kAwarded || t.state == TaskState::kSelfInexec) &&
        models.apply(id, TaskEvent::kSelfCanceled)) {
      release(t);
    }
    selection_needed = true;
  }
};

DEMiRCF::DEMiRCF(AgentId self, CapabilitySet capabilities, TimingConfig timing, Dependencies deps,
                 LogConfig log, DptssConfig dptss) {
  const auto problems = validate(timing);
  if (!problems.empty()) {
    std::string what = "invalid DEMiR-CF timing configuration";
    for (const auto& p : problems) {
      what.append(what.back() == 'n' ? ": " : "; ").append(p);
    }
    throw std::invalid_argument(what);
  }
  impl_ =
      std::make_unique<Impl>(std::move(self), std::move(capabilities), timing, deps, log, dptss);
}

DEMiRCF::~DEMiRCF() = default;

void DEMiRCF::addTask(const Task& task) {
  TaskModel& t = impl_->models.learn(task, false);
  if (t.local || t.state != TaskState::kAvailable) {
    return;
  }
  t.local = true;
  impl_->local_queue.push_back(task.id);
  impl_->select();
}

void DEMiRCF::addAgent(const AgentId& id, const CapabilitySet& capabilities, Vec2 location) {
  if (id != impl_->ctx.self) {
    impl_->models.addAgent(id, capabilities, location);
  }
}

void DEMiRCF::agentFailed() {
  CB_INFO(impl_->ctx.log.root, "agent failed: silenced");
  impl_->ctx.silenced = true;
}

void DEMiRCF::agentRecovered() {
  recover(std::nullopt);
}

void DEMiRCF::agentRecovered(const TaskId& resume) {
  recover(resume);
}

void DEMiRCF::recover(const std::optional<TaskId>& resume) {
  if (!impl_->ctx.silenced) {
    return;
  }
  CB_INFO(impl_->ctx.log.root, "agent recovered: listening for {} turns",
          impl_->ctx.timing.comms_timeout);
  impl_->ctx.silenced = false;
  std::optional<TaskId> keep;
  if (resume) {
    const TaskModel* t = impl_->models.find(*resume);
    if (t != nullptr && (t->state == TaskState::kSelfInexec || t->state == TaskState::kAwarded)) {
      keep = resume;
    }
  }
  impl_->restartAfterRecovery(keep);
}

void DEMiRCF::newTask(const Task& task, TaskOrigin origin) {
  TaskModel* known = impl_->models.find(task.id);
  TaskModel& t = known != nullptr ? *known : impl_->models.learn(task, false);
  if (origin == TaskOrigin::kKnownToAll) {
    t.known_to_all = true;  // also when a message taught it first: never adopted
  } else if (known == nullptr) {
    impl_->models.introduce(t);
  }
}

void DEMiRCF::newCommonTasks(std::shared_ptr<const CommonTasks> tasks) {
  if (!tasks || tasks->tasks().empty()) {
    return;
  }
  if (impl_->models.shareCommon(tasks)) {
    return;
  }
  for (const Task& task : tasks->tasks()) {
    newTask(task, TaskOrigin::kKnownToAll);
  }
}

void DEMiRCF::taskAchieved(const TaskId& id, std::vector<Task> created) {
  TaskModel& t = impl_->expectTask(id);
  if (t.state == TaskState::kAchieved) {
    return;
  }
  t.created = std::move(created);
  if (impl_->models.current == id) {
    impl_->models.current.reset();
  }
  impl_->auctions.cancel(id);
  impl_->models.apply(id, TaskEvent::kAchieved);
  if (!t.local) {
    Message m = impl_->ctx.makeMessage(MessageType::kAchievedTask, &t.task);
    m.created = t.created;
    impl_->ctx.send(std::move(m));
  }
  impl_->selection_needed = true;
}

void DEMiRCF::taskReadyForExec(const TaskId& id) {
  TaskModel& t = impl_->expectTask(id);
  if (t.state == TaskState::kAwarded && impl_->models.apply(id, TaskEvent::kReadyForExec)) {
    impl_->models.sendExecution(t);
  }
}

void DEMiRCF::taskUnachievable(const TaskId& id) {
  impl_->expectTask(id).excluded = true;
  impl_->dropOwn(id);
}

void DEMiRCF::taskRetryable(const TaskId& id) {
  if (TaskModel* t = impl_->models.find(id); t != nullptr && t->excluded) {
    t->excluded = false;
    impl_->selection_needed = true;
  }
}

void DEMiRCF::taskExecutionCanceled(const TaskId& id) {
  impl_->dropOwn(id);
}

void DEMiRCF::receive(const Message& message) {
  impl_->update.receive(message);
}

void DEMiRCF::setLocation(Vec2 location) {
  impl_->ctx.location = location;
}

void DEMiRCF::setResourceCapacity(double capacity) {
  impl_->ctx.resource_capacity = capacity;
}

void DEMiRCF::tick() {
  if (impl_->ctx.silenced) {
    return;
  }
  impl_->events.runDue(impl_->ctx.now());
  impl_->select();
  impl_->announce();
}

const AgentId& DEMiRCF::id() const {
  return impl_->ctx.self;
}
const CapabilitySet& DEMiRCF::capabilities() const {
  return impl_->ctx.capabilities;
}
SelfState DEMiRCF::selfState() const {
  return impl_->selfState();
}
std::optional<TaskId> DEMiRCF::currentTask() const {
  return impl_->models.current;
}

// Queries read the models through the const look-up: the other one copies a task model out of
// the shared initial snapshot, for a caller that may change it.
std::optional<TaskState> DEMiRCF::taskState(const TaskId& id) const {
  const TaskModel* t = std::as_const(impl_->models).find(id);
  return t == nullptr ? std::nullopt : std::optional(t->state);
}

static TaskView viewOf(const TaskModel& t) {
  return TaskView{t.task, t.state, t.executor, t.executor_cost, t.local};
}

std::optional<TaskView> DEMiRCF::task(const TaskId& id) const {
  const TaskModel* t = std::as_const(impl_->models).find(id);
  return t == nullptr ? std::nullopt : std::optional(viewOf(*t));
}

AgentId DEMiRCF::executorOf(const TaskId& id) const {
  const TaskModel* t = std::as_const(impl_->models).find(id);
  return t == nullptr ? AgentId{} : t->executor;
}

std::vector<TaskView> DEMiRCF::tasks() const {
  std::vector<TaskView> out;
  impl_->models.forEachTask([&](const TaskModel& t) { out.push_back(viewOf(t)); });
  return out;
}

std::vector<AgentView> DEMiRCF::agents() const {
  return impl_->models.agentViews();
}
const Counters& DEMiRCF::counters() const {
  return impl_->ctx.counters;
}
const TimingConfig& DEMiRCF::timing() const {
  return impl_->ctx.timing;
}

}  // namespace collbing::core
