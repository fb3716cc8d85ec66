#include "dptss.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <tuple>

namespace collbing::core::detail {

namespace {

/// A cost as DPTSS keeps and compares it: NaN (a cost function's bug, or a distance from an
/// unknown location) becomes +infinity where costs enter (eligible tasks, schedule pairs, the
/// agent cut's distances), so that every ordering stays a strict weak ordering
/// (std::nth_element, std::sort and the heap are undefined on NaN) and a NaN task or pair comes
/// last, ties broken by id as for any equal cost. Any other value is itself: no order changes,
/// and the comparisons themselves stay plain (the pair heap compares millions of times).
double orderKey(double cost) {
  return std::isnan(cost) ? std::numeric_limits<double>::infinity() : cost;
}

}  // namespace

Dptss::Dptss(const Context& ctx, const ModelManager& models, const AuctionManager& auctions,
             DptssConfig config)
    : ctx_(ctx), models_(models), auctions_(auctions), config_(config) {}

std::vector<EligibleTask> Dptss::getEligibleTasks() const {
  std::vector<EligibleTask> out;
  const auto& views = models_.agentViews();
  models_.forEachTask([&](const TaskModel& t) {
    if (t.local || t.excluded || !ctx_.canExecute(t.task)) {
      return;
    }
    const bool own_auction = t.state == TaskState::kSelfAuctioned && auctions_.isOpen(t.task.id);
    if (!isFree(t.state) && t.state != TaskState::kAwarded && !own_auction) {
      return;
    }
    if (isFree(t.state) && models_.heldByRelay(t)) {
      return;  // a relayed claim on it may still stand (docs/demircf.md, relayed claims)
    }
    out.push_back({&t, orderKey(ctx_.ownCost(t.task, nullptr, &views))});
  });
  return out;
}

std::vector<CriticalTask> Dptss::generateCriticalTaskList(
    const std::vector<EligibleTask>& eligible) const {
  std::vector<CriticalTask> out;
  for (const auto& e : eligible) {
    if (!isFree(e.model->state)) {
      continue;
    }
    bool someone_else = false;
    for (const auto& a : models_.agents()) {
      if (a.state != AgentState::kFailed && a.capabilities.containsAll(e.model->task.required)) {
        someone_else = true;
        break;
      }
    }
    if (!someone_else) {
      out.push_back({e.model, e.cost});
    }
  }
  return out;
}

std::vector<ScheduledTask> Dptss::generateRoughSchedule(const std::vector<EligibleTask>& eligible,
                                                        const std::vector<CriticalTask>& critical,
                                                        bool until_self) const {
  std::vector<ScheduledTask> schedule;
  // Ids are compared by address: each task model and agent view owns its id, and ctx_.self is
  // this agent's, so an address names one task or agent (no string copies per pair).
  std::set<const TaskId*> taken;
  // Critical tasks: only this agent can do them; the cheapest goes to it first.
  bool self_busy = false;
  if (!critical.empty()) {
    const auto best = std::min_element(critical.begin(), critical.end(), [](auto& a, auto& b) {
      return std::tie(a.cost, a.model->task.id) < std::tie(b.cost, b.model->task.id);
    });
    schedule.push_back({best->model, ctx_.self, best->cost, true});
    if (until_self) {
      return schedule;
    }
    taken.insert(&best->model->task.id);
    self_busy = true;
  }
  // Every (task, agent) pair of free eligible tasks and idle capable agents, cheapest first.
  struct Pair {
    double cost;
    const TaskId* task;
    const AgentId* agent;
    const TaskModel* model;
    bool operator<(const Pair& o) const {
      return std::tie(cost, *task, *agent) < std::tie(o.cost, *o.task, *o.agent);
    }
  };
  std::vector<Pair> pairs;
  const auto& views = models_.agentViews();
  // The idle agents and their cost contexts, made once (not once per task): the pairs and
  // their costs are the same as building a context per pair.
  const Turn now = ctx_.now();
  std::vector<const AgentView*> idle;
  std::vector<CostContext> contexts;
  for (const auto& v : views) {
    if (v.state == AgentState::kIdle) {
      idle.push_back(&v);
    }
  }
  // The agent bound: the m idle agents nearest to this one (by their reported locations, ties
  // by id), kept in view order.
  if (config_.schedule_agents != 0 && idle.size() > config_.schedule_agents) {
    const auto d2 = [&](const AgentView* v) {
      const double dx = v->location.x - ctx_.location.x;
      const double dy = v->location.y - ctx_.location.y;
      return orderKey(dx * dx + dy * dy);
    };
    const auto nearer = [&](const AgentView* a, const AgentView* b) {
      const double da = d2(a);
      const double db = d2(b);
      return da != db ? da < db : a->id < b->id;
    };
    std::vector<const AgentView*> nearest = idle;
    const auto cut = nearest.begin() + static_cast<std::ptrdiff_t>(config_.schedule_agents);
    std::nth_element(nearest.begin(), cut - 1, nearest.end(), nearer);
    const AgentView* last = *(cut - 1);  // the m-th nearest: the order is total
    std::erase_if(idle, [&](const AgentView* v) { return nearer(last, v); });
  }
  for (const AgentView* v : idle) {
    CostContext c;
    c.agent = v->id;
    c.location = v->location;
    c.others = &views;
    c.now = now;
    contexts.push_back(std::move(c));
  }
  // Which idle agents can do a task, per list of required capabilities: tasks of one kind
  // share one list (CapabilitySet is copy on write), so containsAll runs once per agent and
  // distinct list, not once per pair.
  struct Capable {
    const void* required;
    std::vector<char> by_agent;
  };
  std::vector<Capable> capable;
  const auto capableOf = [&](const CapabilitySet& required) -> const std::vector<char>& {
    const void* key = &required.items();
    for (const Capable& c : capable) {
      if (c.required == key) {
        return c.by_agent;
      }
    }
    Capable c{key, std::vector<char>(idle.size())};
    for (std::size_t a = 0; a < idle.size(); ++a) {
      c.by_agent[a] = idle[a]->capabilities.containsAll(required) ? 1 : 0;
    }
    capable.push_back(std::move(c));
    return capable.back().by_agent;
  };
  // The free tasks the schedule pairs: with the task bound, this agent's k cheapest (by its
  // own cost, ties by id; the order is total, so the cut does not depend on eligible's order).
  std::vector<const EligibleTask*> free;
  for (const auto& e : eligible) {
    if (isFree(e.model->state) && taken.count(&e.model->task.id) == 0) {
      free.push_back(&e);
    }
  }
  if (config_.schedule_tasks != 0 && free.size() > config_.schedule_tasks) {
    const auto cheaper = [](const EligibleTask* a, const EligibleTask* b) {
      return std::tie(a->cost, a->model->task.id) < std::tie(b->cost, b->model->task.id);
    };
    const auto cut = free.begin() + static_cast<std::ptrdiff_t>(config_.schedule_tasks);
    std::nth_element(free.begin(), cut - 1, free.end(), cheaper);
    free.erase(cut, free.end());
  }
  for (const EligibleTask* f : free) {
    const EligibleTask& e = *f;
    if (!self_busy) {
      pairs.push_back({e.cost, &e.model->task.id, &ctx_.self, e.model});
    }
    const std::vector<char>& can = capableOf(e.model->task.required);
    for (std::size_t a = 0; a < idle.size(); ++a) {
      if (can[a] == 0) {
        continue;
      }
      pairs.push_back({orderKey(ctx_.costs.getCost(e.model->task, contexts[a])), &e.model->task.id,
                       &idle[a]->id, e.model});
    }
  }
  // Cheapest first, lazily: a heap gives the pairs in order and lets the caller that only
  // wants this agent's share stop as soon as it has it.
  const auto later = [](const Pair& a, const Pair& b) { return b < a; };
  std::make_heap(pairs.begin(), pairs.end(), later);
  std::set<const AgentId*> busy;
  if (self_busy) {
    busy.insert(&ctx_.self);
  }
  for (auto end = pairs.end(); end != pairs.begin(); --end) {
    std::pop_heap(pairs.begin(), end, later);
    const Pair& p = *(end - 1);
    if (taken.count(p.task) != 0 || busy.count(p.agent) != 0) {
      continue;
    }
    schedule.push_back({p.model, *p.agent, p.cost, false});
    if (until_self && p.agent == &ctx_.self) {
      break;
    }
    taken.insert(p.task);
    busy.insert(p.agent);
  }
  return schedule;
}

namespace {

struct Ranked {
  int group;  // 0 awarded, 1 under own auction, 2 scheduled for this agent, 3 other free
  ScheduledTask entry;
  bool operator<(const Ranked& b) const {
    return std::tie(group, entry.cost, entry.model->task.id) <
           std::tie(b.group, b.entry.cost, b.entry.model->task.id);
  }
};

}  // namespace

std::vector<ScheduledTask> Dptss::generatePriorityList(
    const std::vector<EligibleTask>& eligible, const std::vector<ScheduledTask>& schedule) const {
  std::vector<Ranked> ranked;
  ranked.reserve(eligible.size());
  rank(eligible, schedule, [&](const Ranked& r) { ranked.push_back(r); });
  std::sort(ranked.begin(), ranked.end());
  std::vector<ScheduledTask> out;
  out.reserve(ranked.size());
  for (auto& r : ranked) {
    out.push_back(r.entry);
  }
  return out;
}

std::vector<EligibleTask> Dptss::committedEligibleTasks() const {
  std::vector<EligibleTask> out;
  const auto& views = models_.agentViews();
  for (TaskState s : {TaskState::kAwarded, TaskState::kSelfAuctioned}) {
    for (const TaskModel* t : models_.inState(s)) {
      if (t->local || t->excluded || !ctx_.canExecute(t->task) ||
          (s == TaskState::kSelfAuctioned && !auctions_.isOpen(t->task.id))) {
        continue;
      }
      out.push_back({t, orderKey(ctx_.ownCost(t->task, nullptr, &views))});
    }
  }
  return out;
}

template <class F>
void Dptss::rank(const std::vector<EligibleTask>& eligible,
                 const std::vector<ScheduledTask>& schedule, F&& f) const {
  std::set<const TaskId*> mine;  // by address: each task model owns its id
  for (const auto& s : schedule) {
    if (s.agent == ctx_.self) {
      mine.insert(&s.model->task.id);
    }
  }
  for (const auto& e : eligible) {
    int group = 3;
    if (e.model->state == TaskState::kAwarded) {
      group = 0;
    } else if (e.model->state == TaskState::kSelfAuctioned) {
      group = 1;
    } else if (mine.count(&e.model->task.id) != 0) {
      group = 2;
    }
    f(Ranked{group, {e.model, ctx_.self, e.cost, false}});
  }
}

ScheduledTask Dptss::bestPriority(const std::vector<EligibleTask>& eligible,
                                  const std::vector<ScheduledTask>& schedule) const {
  // The head of generatePriorityList without sorting the rest: the order is total (task ids
  // are distinct), so the least entry is the sorted list's first.
  std::optional<Ranked> best;
  rank(eligible, schedule, [&](const Ranked& r) {
    if (!best || r < *best) {
      best = r;
    }
  });
  return best->entry;
}

Selection Dptss::selectTask() const {
  // An awarded task, or the one under this agent's own auction, heads the priority list
  // whatever the free tasks cost (groups 0 and 1 come before 2 and 3): when there is one,
  // neither the free tasks' costs nor the rough schedule (tasks x agents evaluations) are
  // needed. The head is the same as the full priority list's.
  auto eligible = committedEligibleTasks();
  const bool committed = !eligible.empty();
  if (!committed) {
    eligible = getEligibleTasks();
  }
  if (eligible.empty()) {
    return {};
  }
  std::vector<ScheduledTask> schedule;
  if (!committed) {
    schedule = generateRoughSchedule(eligible, generateCriticalTaskList(eligible),
                                     /*until_self=*/true);
  }
  const ScheduledTask best = bestPriority(eligible, schedule);
  Selection s;
  s.task = best.model;
  s.cost = best.cost;
  switch (best.model->state) {
    case TaskState::kAwarded:
      s.kind = Selection::Kind::kExecuteAwarded;
      break;
    case TaskState::kSelfAuctioned:
      s.kind = Selection::Kind::kKeep;
      break;
    default:
      s.kind = Selection::Kind::kAuction;
      break;
  }
  return s;
}

}  // namespace collbing::core::detail
