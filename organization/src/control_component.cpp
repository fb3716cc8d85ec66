#include "collbing/organization/control_component.h"

#include <algorithm>
#include <cassert>

namespace collbing::org {

namespace {
/// Marks a DEMiR-CF callback in progress: DEMiR-CF calls are deferred until it returns.
class CallbackScope {
 public:
  explicit CallbackScope(int& depth) : depth_(depth) { ++depth_; }
  ~CallbackScope() { --depth_; }
  CallbackScope(const CallbackScope&) = delete;
  CallbackScope& operator=(const CallbackScope&) = delete;

 private:
  int& depth_;
};

core::Task withId(const core::TaskId& id) {
  core::Task t;
  t.id = id;
  return t;
}

bool isNotice(const core::TaskId& id) {
  return id.value.starts_with(kNoticePrefix);
}

core::Task noticeOf(const core::Task& real) {
  core::Task n = real;
  n.id = core::TaskId{std::string(kNoticePrefix) + real.id.value};
  n.role.clear();
  n.required = core::CapabilitySet{core::makeCapability(kNoticeCapability)};
  return n;
}

core::Task realOf(const core::Task& notice) {
  core::Task r = notice;
  r.id = core::TaskId{notice.id.value.substr(kNoticePrefix.size())};
  return r;
}
}  // namespace

ControlComponent::ControlComponent(core::AgentId self, GoalModel goals, RoleModel roles,
                                   Possesses scores, ExecutionComponent& execution,
                                   ControlConfig config)
    : self_(std::move(self)),
      tree_(std::move(goals), GoalTree::Options{.merge_duplicates = true}),
      org_(std::move(roles), config.rcf),
      execution_(execution),
      loads_(std::move(config.loads)),
      hold_limit_(config.hold_limit) {
  org_.setAgent(self_.value, std::move(scores));
}

void ControlComponent::attach(core::DEMiRCF& demircf) {
  demircf_ = &demircf;
}

core::CapabilitySet ControlComponent::capabilities() const {
  return capabilitySet(*org_.agent(self_.value));
}

std::optional<InstanceId> ControlComponent::instanceOf(const core::TaskId& id) const {
  if (auto it = by_task_.find(id); it != by_task_.end()) {
    return it->second;
  }
  if (load_) {
    if (auto it = load_->by_task.find(id); it != load_->by_task.end()) {
      return it->second;
    }
  }
  return std::nullopt;
}

bool ControlComponent::knownToCore(const core::TaskId& id) const {
  return known_to_core_.count(id) != 0 || (load_achieved_ && load_->known.count(id) != 0);
}

bool ControlComponent::markKnown(const core::TaskId& id) {
  if (load_achieved_ && load_->known.count(id) != 0) {
    return false;
  }
  return known_to_core_.insert(id).second;
}

bool ControlComponent::isCommon(InstanceId i) const {
  return common_.count(i) != 0 || (load_ && load_->created.count(i) != 0);
}

core::Task ControlComponent::taskOf(InstanceId goal) const {
  return makeTask(tree_, goal, org_.roleModel());
}

bool ControlComponent::isWithdrawn(const core::TaskId& id) const {
  return std::find(withdrawn_.begin(), withdrawn_.end(), id) != withdrawn_.end();
}

// --- Tree changes ----------------------------------------------------------------------------

void ControlComponent::index(const TreeChanges& changes) {
  for (InstanceId i : changes.created) {
    if (!tree_.isLeaf(i)) {
      continue;
    }
    const auto& inst = tree_.instance(i);
    const core::TaskId id = makeTaskId(tree_.model().goal(inst.spec).name, inst.params);
    const auto known = instanceOf(id);
    if (!known || tree_.instance(*known).state == GoalState::kRemoved) {
      by_task_[id] = i;
    }
  }
}

std::vector<core::TaskId> ControlComponent::handle(const TreeChanges& changes, bool announce_held,
                                                   bool common) {
  std::vector<core::TaskId> created;
  {
    CallbackScope scope(in_callback_);
    created = handleChanges(changes, announce_held, common);
  }
  maybeFlush();
  return created;
}

std::vector<core::TaskId> ControlComponent::handleChanges(const TreeChanges& changes,
                                                          bool announce_held, bool common) {
  std::vector<core::TaskId> created;
  index(changes);
  if (common) {
    common_.insert(changes.created.begin(), changes.created.end());
  }
  for (InstanceId i : changes.added) {
    core::Task task = taskOf(i);
    if (std::find(changes.created.begin(), changes.created.end(), i) != changes.created.end()) {
      created.push_back(task.id);
    }
    if (!markKnown(task.id)) {
      continue;  // DEMiR-CF already has it (we gave it, or it came in a message)
    }
    if (!tree_.model().goal(tree_.instance(i).spec).auctioned) {
      defer(Op::kAddTask, std::move(task));
    } else {
      // Created alike in every replica (maybe earlier, held back by precedes until now)?
      const bool everywhere = isCommon(i);  // common changes fill common_ above
      defer(everywhere ? Op::kNewCommonTask : Op::kNewTask, std::move(task));
    }
  }
  if (announce_held) {
    for (InstanceId i : changes.created) {
      if (!tree_.isLeaf(i) || tree_.instance(i).state != GoalState::kTriggered) {
        continue;
      }
      const core::Task notice = noticeOf(taskOf(i));
      if (notices_.emplace(notice.id, i).second) {
        created.push_back(notice.id);
        defer(Op::kNewTask, notice);
      }
    }
  }
  retireNotices();
  for (InstanceId i : changes.removed) {
    const GoalState s = tree_.instance(i).state;
    if (s != GoalState::kObviated && s != GoalState::kRemoved) {
      continue;
    }
    const core::Task task = taskOf(i);
    if (!knownToCore(task.id) || isWithdrawn(task.id)) {
      continue;
    }
    withdrawn_.push_back(task.id);
    // DEMiR-CF cannot withdraw a task: one we execute is stopped and reported achieved so the
    // team stops allocating it; one assigned to us later is reported achieved unexecuted.
    if (executing_ == task.id) {
      execution_.stop(task);
      executing_.reset();
      defer(Op::kAchieved, task);
    }
  }
  return created;
}

std::optional<InstanceId> ControlComponent::learn(const core::Task& task, bool from_notice) {
  if (auto i = instanceOf(task.id)) {
    return i;
  }
  const auto spec = tree_.model().find(task.kind);
  if (!spec) {
    problems_.push_back("task " + task.id.value + " is of unknown goal " + task.kind);
    return std::nullopt;
  }
  if (!from_notice) {
    markKnown(task.id);  // it came from DEMiR-CF: never hand it back
  }
  const TreeChanges changes = tree_.create(*spec, task.params);
  if (!changes.ok()) {
    problems_.push_back("cannot create " + task.id.value + ": " + changes.error);
    return std::nullopt;
  }
  handle(changes);
  if (auto i = instanceOf(task.id)) {
    return i;
  }
  // The local instance got other parameters (e.g. the parent's differ): map it anyway.
  if (auto i = tree_.find(*spec, task.params)) {
    by_task_[task.id] = *i;
    return i;
  }
  for (InstanceId c : changes.created) {
    if (tree_.instance(c).spec == *spec) {
      problems_.push_back("task " + task.id.value + " became " + taskOf(c).id.value +
                          " in the local tree");
      by_task_[task.id] = c;
      return c;
    }
  }
  problems_.push_back("task " + task.id.value + " has no instance in the local tree");
  return std::nullopt;
}

// A notice is retired (reported achieved, which stops its re-auctions) once its goal is no
// longer held back here: it is active (and handed to DEMiR-CF as itself) or final.
void ControlComponent::retireNotices() {
  for (auto it = notices_.begin(); it != notices_.end();) {
    if (tree_.instance(it->second).state != GoalState::kTriggered) {
      core::Task t = withId(it->first);
      it = notices_.erase(it);
      defer(Op::kAchieved, t);
    } else {
      ++it;
    }
  }
}

// An achievement is reported once every task the achieved goal's events created has left
// Available in DEMiR-CF (it was auctioned, so the team heard of it before hearing that its
// creator is achieved), or after hold_limit turns.
void ControlComponent::releaseHolds(bool count_turn) {
  if (demircf_ == nullptr) {
    return;
  }
  for (auto it = holds_.begin(); it != holds_.end();) {
    if (count_turn) {
      ++it->waited;
    }
    const bool heard = std::all_of(it->created.begin(), it->created.end(), [&](const auto& id) {
      const auto st = demircf_->taskState(id);
      return !st || *st != core::TaskState::kAvailable;
    });
    if (heard || it->waited >= hold_limit_) {
      pending_.push_back({Op::kAchieved, it->task, tasksOf(it->created)});
      it = holds_.erase(it);
    } else {
      ++it;
    }
  }
}

// The tasks DEMiR-CF knows under these ids: an achievement carries them in every AchievedTask
// message, so no robot hears of it before it hears of what it created.
std::vector<core::Task> ControlComponent::tasksOf(const std::vector<core::TaskId>& ids) const {
  std::vector<core::Task> out;
  for (const auto& id : ids) {
    if (auto v = demircf_->task(id)) {
      out.push_back(v->task);
    }
  }
  return out;
}

// --- Deferred DEMiR-CF calls -----------------------------------------------------------------

void ControlComponent::defer(Op op, core::Task task) {
  pending_.push_back({op, std::move(task), {}});
  maybeFlush();
}

void ControlComponent::maybeFlush() {
  if (in_callback_ == 0) {
    flush();
  }
}

void ControlComponent::flush() {
  if (flushing_ || demircf_ == nullptr) {
    return;
  }
  flushing_ = true;
  releaseHolds(false);
  while (!pending_.empty()) {
    const Pending p = std::move(pending_.front());
    pending_.pop_front();
    const bool known = demircf_->taskState(p.task.id).has_value();
    switch (p.op) {
      case Op::kNewTask:
        demircf_->newTask(p.task);
        break;
      case Op::kNewCommonTask:
        demircf_->newTask(p.task, core::TaskOrigin::kKnownToAll);
        break;
      case Op::kAddTask:
        demircf_->addTask(p.task);
        break;
      case Op::kReady:
        if (known) {
          demircf_->taskReadyForExec(p.task.id);
        }
        break;
      case Op::kAchieved:
        if (known) {
          demircf_->taskAchieved(p.task.id, p.created);
        }
        break;
      case Op::kUnachievable:
        if (known) {
          demircf_->taskUnachievable(p.task.id);
        }
        break;
      case Op::kCanceled:
        if (known) {
          demircf_->taskExecutionCanceled(p.task.id);
        }
        break;
    }
  }
  flushing_ = false;
}

// --- Shared loads ----------------------------------------------------------------------------

EventList expand(const EventRuns& runs) {
  EventList out;
  std::size_t n = 0;
  for (const EventRun& r : runs) {
    n += r.last >= r.first ? static_cast<std::size_t>(r.last - r.first) + 1 : 0;
  }
  out.reserve(n);
  for (const EventRun& r : runs) {
    for (int v = r.first; v <= r.last; ++v) {
      out.push_back({r.event, {{r.param, std::to_string(v)}}});
    }
  }
  return out;
}

std::shared_ptr<const SharedLoads::Load> SharedLoads::get(const GoalTree& origin, InstanceId from,
                                                          const EventList& events,
                                                          const RoleModel& roles) {
  return find(
      origin, from, [&](const Load& l) { return l.events == events; },
      [&]() -> const EventList& { return events; }, std::nullopt, roles);
}

std::shared_ptr<const SharedLoads::Load> SharedLoads::get(const GoalTree& origin, InstanceId from,
                                                          const EventRuns& runs,
                                                          const RoleModel& roles) {
  return find(
      origin, from, [&](const Load& l) { return l.runs && *l.runs == runs; },
      [&]() { return expand(runs); }, runs, roles);
}

template <class Matches, class Events>
std::shared_ptr<const SharedLoads::Load> SharedLoads::find(const GoalTree& origin, InstanceId from,
                                                           Matches&& matches, Events&& events,
                                                           std::optional<EventRuns> runs,
                                                           const RoleModel& roles) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& l : loads_) {
    if (l->from == from && l->origin.changes() == origin.changes() &&
        l->origin.model().size() == origin.model().size() && matches(*l) &&
        GoalTree::sameState(l->origin, origin)) {
      return l->tasks ? l : nullptr;
    }
  }
  auto l =
      std::make_shared<Load>(Load{origin, from, events(), std::move(runs), {}, {}, {}, {}, {}, {}});
  loads_.push_back(l);  // also when it cannot be shared: not built again
  GoalTree t = origin;
  // The events, as ControlComponent::raiseEvent applies them (index() for the leaf index).
  for (const auto& [event, params] : l->events) {
    const TreeChanges ch = t.raise(from, event, params);
    if (!ch.ok() || !ch.added.empty() || !ch.removed.empty()) {
      return nullptr;
    }
    for (InstanceId i : ch.created) {
      l->created.insert(i);
      if (!t.isLeaf(i)) {
        continue;
      }
      const auto& inst = t.instance(i);
      const core::TaskId id = makeTaskId(t.model().goal(inst.spec).name, inst.params);
      auto it = l->by_task.find(id);
      if (it == l->by_task.end() || t.instance(it->second).state == GoalState::kRemoved) {
        l->by_task[id] = i;
      }
    }
  }
  l->raised = t.freeze();
  const TreeChanges ch = t.achieve(from);
  if (!ch.ok() || !ch.created.empty()) {
    return nullptr;
  }
  for (InstanceId i : ch.removed) {
    const GoalState s = t.instance(i).state;
    if (s == GoalState::kObviated || s == GoalState::kRemoved) {
      return nullptr;  // a withdrawal: left to the replica
    }
  }
  std::vector<core::Task> tasks;
  for (InstanceId i : ch.added) {
    if (!t.model().goal(t.instance(i).spec).auctioned || l->created.count(i) == 0) {
      return nullptr;
    }
    core::Task task = makeTask(t, i, roles);
    if (!l->known.insert(task.id).second) {
      return nullptr;
    }
    tasks.push_back(std::move(task));
  }
  l->achieved = t.freeze();
  l->tasks = std::make_shared<const core::CommonTasks>(std::move(tasks));
  return l;
}

std::size_t SharedLoads::built() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return loads_.size();
}

// --- Client calls ----------------------------------------------------------------------------

TreeChanges ControlComponent::initialize(const Params& root_params) {
  assert(demircf_ != nullptr && "attach() the DEMiRCF instance first");
  TreeChanges changes = tree_.initialize(root_params);
  if (!changes.ok()) {
    problems_.push_back(changes.error);
    return changes;
  }
  handle(changes, /*announce_held=*/false, /*common=*/true);
  return changes;
}

bool ControlComponent::raiseEvent(const core::TaskId& from, const std::string& event,
                                  const Params& params) {
  const auto i = instanceOf(from);
  if (!i) {
    problems_.push_back("event " + event + " from unknown task " + from.value);
    return false;
  }
  const TreeChanges changes = tree_.raise(*i, event, params);
  if (!changes.ok()) {
    problems_.push_back("event " + event + " from " + from.value + " refused: " + changes.error);
    return false;
  }
  const bool auctioned = tree_.model().goal(tree_.instance(*i).spec).auctioned;
  // An event of a goal every robot executes is raised in every replica alike.
  const auto created = handle(changes, auctioned, /*common=*/!auctioned);
  if (auctioned) {
    auto& list = created_by_[from];
    list.insert(list.end(), created.begin(), created.end());
  }
  return true;
}

std::optional<InstanceId> ControlComponent::mayShare(const core::TaskId& from,
                                                     bool nonempty) const {
  if (!loads_ || load_ || !nonempty || !pending_.empty() || !holds_.empty() || !notices_.empty() ||
      in_callback_ != 0 || flushing_) {
    return std::nullopt;
  }
  const auto i = instanceOf(from);
  if (!i || tree_.model().goal(tree_.instance(*i).spec).auctioned) {
    return std::nullopt;
  }
  return i;
}

bool ControlComponent::adoptLoad(std::shared_ptr<const SharedLoads::Load> load) {
  if (!load) {
    return false;
  }
  const bool clash = std::any_of(by_task_.begin(), by_task_.end(), [&](const auto& kv) {
    return load->by_task.count(kv.first) != 0;
  });
  if (clash) {
    return false;
  }
  // What raising them here would do: the same instances (all held back by precedes, so
  // nothing for DEMiR-CF yet), indexed and common alike.
  tree_.adopt(load->raised);
  load_ = std::move(load);
  return true;
}

bool ControlComponent::raiseEvents(const core::TaskId& from, const EventList& events,
                                   const std::function<void(std::size_t)>& before) {
  if (const auto i = mayShare(from, !events.empty());
      i && adoptLoad(loads_->get(tree_, *i, events, org_.roleModel()))) {
    if (before) {
      for (std::size_t k = 0; k < events.size(); ++k) {
        before(k);
      }
    }
    return true;
  }
  bool ok = true;
  for (std::size_t k = 0; k < events.size(); ++k) {
    if (before) {
      before(k);
    }
    ok = raiseEvent(from, events[k].first, events[k].second) && ok;
  }
  return ok;
}

bool ControlComponent::raiseEvents(const core::TaskId& from, const EventRuns& runs,
                                   const std::function<void(std::size_t)>& before) {
  const bool any =
      std::any_of(runs.begin(), runs.end(), [](const EventRun& r) { return r.last >= r.first; });
  if (const auto i = mayShare(from, any);
      i && adoptLoad(loads_->get(tree_, *i, runs, org_.roleModel()))) {
    if (before) {
      for (std::size_t k = 0; k < runs.size(); ++k) {
        before(k);
      }
    }
    return true;
  }
  bool ok = true;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    if (before) {
      before(k);
    }
    const EventRun& r = runs[k];
    for (int v = r.first; v <= r.last; ++v) {
      ok = raiseEvent(from, r.event, {{r.param, std::to_string(v)}}) && ok;
    }
  }
  return ok;
}

bool ControlComponent::achieveShared(const core::TaskId& id) {
  if (!load_ || load_achieved_ || !tree_.holds(load_->raised)) {
    return false;
  }
  const auto i = instanceOf(id);
  if (!i || *i != load_->from || !pending_.empty() || !holds_.empty() || !notices_.empty() ||
      in_callback_ != 0 || flushing_ || created_by_.count(id) != 0) {
    return false;
  }
  for (const auto& k : known_to_core_) {
    if (load_->known.count(k) != 0) {
      return false;
    }
  }
  const core::Task task = taskOf(*i);
  tree_.adopt(load_->achieved);
  load_achieved_ = true;
  // What handle(tree_.achieve(*i)) would do: the leaves it activated go to DEMiR-CF as tasks
  // every replica creates alike, in id order, before the achievement is reported.
  demircf_->newCommonTasks(load_->tasks);
  defer(Op::kAchieved, task);
  return true;
}

bool ControlComponent::achieved(const core::TaskId& id) {
  const auto i = instanceOf(id);
  if (executing_ == id) {
    executing_.reset();
  }
  if (achieveShared(id)) {
    return true;
  }
  if (!i) {
    problems_.push_back("achieved unknown task " + id.value);
    return false;
  }
  const core::Task task = taskOf(*i);
  const GoalState s = tree_.instance(*i).state;
  if (s == GoalState::kActive) {
    handle(tree_.achieve(*i));
  } else if (s == GoalState::kTriggered) {
    // Executed although the local replica still holds it back: the fact stands.
    handle(tree_.markAchieved(*i));
  }
  auto created = created_by_.find(id);
  if (created != created_by_.end()) {
    holds_.push_back({task, created->second, 0});
    created_by_.erase(created);
    maybeFlush();  // releases it at once when the team already heard of everything
  } else {
    defer(Op::kAchieved, task);
  }
  return true;
}

void ControlComponent::readyForExec(const core::TaskId& id) {
  defer(Op::kReady, withId(id));
}

void ControlComponent::unachievable(const core::TaskId& id) {
  if (executing_ == id) {
    executing_.reset();
  }
  defer(Op::kUnachievable, withId(id));
}

void ControlComponent::executionCanceled(const core::TaskId& id) {
  if (executing_ == id) {
    executing_.reset();
  }
  defer(Op::kCanceled, withId(id));
}

void ControlComponent::step(core::Vec2 location, const std::vector<core::Message>& inbox) {
  std::vector<const core::Message*> pointers;
  pointers.reserve(inbox.size());
  for (const auto& m : inbox) {
    pointers.push_back(&m);
  }
  step(location, pointers);
}

void ControlComponent::step(core::Vec2 location, std::span<const core::Message* const> inbox) {
  beginStep(location);
  for (const core::Message* m : inbox) {
    receive(*m);
  }
  endStep();
}

void ControlComponent::beginStep(core::Vec2 location) {
  assert(demircf_ != nullptr && "attach() the DEMiRCF instance first");
  demircf_->setLocation(location);
}

void ControlComponent::receive(const core::Message& m) {
  demircf_->receive(m);
}

void ControlComponent::endStep() {
  flush();
  demircf_->tick();
  releaseHolds(true);
  flush();
}

// --- core::Agent -----------------------------------------------------------------------------

void ControlComponent::changeTask(const core::Task& task) {
  CallbackScope scope(in_callback_);
  if (isNotice(task.id) || isWithdrawn(task.id)) {
    defer(Op::kAchieved, task);  // no longer a goal here: do not execute it
    return;
  }
  executing_ = task.id;
  Params params = task.params;
  if (auto i = instanceOf(task.id)) {
    params = tree_.instance(*i).params;
  }
  execution_.start(task, params);
  if (executing_ == task.id) {
    defer(Op::kReady, task);
  }
}

void ControlComponent::cancelTaskExecution(const core::Task& task) {
  CallbackScope scope(in_callback_);
  if (executing_ == task.id) {
    executing_.reset();
  }
  execution_.stop(task);
}

core::Turn ControlComponent::estimateAchievementTime(const core::Task& task) {
  CallbackScope scope(in_callback_);
  return execution_.estimate(task);
}

void ControlComponent::taskDiscovered(const core::Task& task) {
  CallbackScope scope(in_callback_);
  if (isNotice(task.id)) {
    learn(realOf(task), /*from_notice=*/true);
  } else {
    learn(task);
  }
}

void ControlComponent::taskAchievedByOther(const core::Task& task) {
  CallbackScope scope(in_callback_);
  if (isNotice(task.id)) {
    return;  // a notice retired by its creator: nothing happened to the goal
  }
  const auto i = learn(task);
  if (!i) {
    return;
  }
  if (!tree_.model().goal(tree_.instance(*i).spec).auctioned) {
    return;  // every robot executes its own copy of a non-auctioned goal
  }
  if (executing_ == task.id) {
    executing_.reset();
  }
  handle(tree_.markAchieved(*i));  // no change for an instance that is already final
}

}  // namespace collbing::org
