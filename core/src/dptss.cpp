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

/// Whether a list of required capabilities passes a test, asked once per list: the tasks of one
/// kind share one list (CapabilitySet is copy on write), and within one walk no list is freed,
/// so the address of its items names one list. The last few lists are kept (the walks meet
/// tasks in id order, so one kind's tasks mostly come together).
template <class Test>
class PerRequiredList {
 public:
  explicit PerRequiredList(Test test) : test_(std::move(test)) {}
  bool operator()(const CapabilitySet& required) {
    const void* key = &required.items();
    for (const Entry& e : entries_) {
      if (e.key == key) {
        return e.result;
      }
    }
    const bool result = test_(required);
    entries_.push_back({key, result});
    return result;
  }

 private:
  struct Entry {
    const void* key;
    bool result;
  };
  Test test_;
  std::vector<Entry> entries_;
};

std::vector<EligibleTask> Dptss::getEligibleTasks() const {
  std::vector<EligibleTask> out;
  std::vector<const Task*> tasks;
  const auto& views = models_.agentViews();
  PerRequiredList capable(
      [&](const CapabilitySet& required) { return ctx_.capabilities.containsAll(required); });
  models_.forEachTask([&](const TaskModel& t) {
    // ctx_.canExecute(t.task), its capability part once per required list.
    if (t.local || t.excluded || !capable(t.task.required) || !ctx_.hasCapacityFor(t.task)) {
      return;
    }
    const bool own_auction = t.state == TaskState::kSelfAuctioned && auctions_.isOpen(t.task.id);
    if (!isFree(t.state) && t.state != TaskState::kAwarded && !own_auction) {
      return;
    }
    if (isFree(t.state) && models_.heldByRelay(t)) {
      return;  // a relayed claim on it may still stand (docs/demircf.md, relayed claims)
    }
    out.push_back({&t, 0.0});
    tasks.push_back(&t.task);
  });
  // This agent's cost of each (ctx_.ownCost with no commitment), in one call.
  std::vector<double> costs(tasks.size());
  ctx_.ownCosts(tasks, nullptr, &views, costs);
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].cost = orderKey(costs[i]);
  }
  return out;
}

std::vector<CriticalTask> Dptss::generateCriticalTaskList(
    const std::vector<EligibleTask>& eligible) const {
  std::vector<CriticalTask> out;
  // Whether another live agent can do it: the same answer for every task of one required list.
  PerRequiredList someone_else([&](const CapabilitySet& required) {
    for (const auto& a : models_.agents()) {
      if (a.state != AgentState::kFailed && a.capabilities.containsAll(required)) {
        return true;
      }
    }
    return false;
  });
  for (const auto& e : eligible) {
    if (!isFree(e.model->state)) {
      continue;
    }
    if (!someone_else(e.model->task.required)) {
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
  // Which idle agents can do a task, per list of required capabilities: tasks of one kind
  // share one list (CapabilitySet is copy on write), so containsAll runs once per agent and
  // distinct list, not once per pair. Each list's tasks are priced for its capable agents in
  // one CostFunction::getCosts call (the same values as a getCost call per pair, in a context
  // per agent). The pairs' order in `pairs` does not matter: the heap's order is total.
  struct Group {
    const void* required;
    std::vector<const AgentView*> agents;
    std::vector<CostContext> contexts;
    std::vector<const Task*> tasks;
    std::vector<const TaskModel*> models;
  };
  std::vector<Group> groups;
  const auto groupOf = [&](const CapabilitySet& required) -> Group& {
    const void* key = &required.items();
    for (Group& g : groups) {
      if (g.required == key) {
        return g;
      }
    }
    Group g{key, {}, {}, {}, {}};
    for (const AgentView* v : idle) {
      if (!v->capabilities.containsAll(required)) {
        continue;
      }
      g.agents.push_back(v);
      CostContext c;
      c.agent = v->id;
      c.location = v->location;
      c.others = &views;
      c.now = now;
      g.contexts.push_back(std::move(c));
    }
    groups.push_back(std::move(g));
    return groups.back();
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
    Group& g = groupOf(f->model->task.required);
    g.tasks.push_back(&f->model->task);
    g.models.push_back(f->model);
  }
  std::vector<std::vector<double>> costs(groups.size());
  for (std::size_t k = 0; k < groups.size(); ++k) {
    const Group& g = groups[k];
    costs[k].resize(g.tasks.size() * g.agents.size());
    ctx_.costs.getCosts(g.tasks, g.contexts, costs[k]);
  }
  // The pairs, cheapest first: a heap gives them in order and lets the caller that only wants
  // this agent's share stop as soon as it has it. That caller's heap is filled in two stages:
  // first the pairs that cost at most `bound`, this agent's kStage-th cheapest own cost (it is
  // likely to have its task by then), then, if it has none yet, the rest. Every pair of the
  // first stage comes before every pair of the second in the heap's order (by cost first), so
  // the pops are those of one heap of all pairs.
  constexpr std::size_t kStage = 8;
  double bound = std::numeric_limits<double>::infinity();
  if (until_self && !self_busy && free.size() > kStage) {
    std::vector<double> own;
    own.reserve(free.size());
    for (const EligibleTask* f : free) {
      own.push_back(f->cost);
    }
    std::nth_element(own.begin(), own.begin() + (kStage - 1), own.end());
    bound = own[kStage - 1];
  }
  const auto fill = [&](bool first) {
    pairs.clear();
    const auto in = [&](double cost) { return first ? cost <= bound : !(cost <= bound); };
    if (!self_busy) {
      for (const EligibleTask* f : free) {
        if (in(f->cost)) {
          pairs.push_back({f->cost, &f->model->task.id, &ctx_.self, f->model});
        }
      }
    }
    for (std::size_t k = 0; k < groups.size(); ++k) {
      const Group& g = groups[k];
      const std::size_t n = g.agents.size();
      for (std::size_t i = 0; i < g.tasks.size(); ++i) {
        for (std::size_t a = 0; a < n; ++a) {
          const double cost = orderKey(costs[k][i * n + a]);
          if (in(cost)) {
            pairs.push_back({cost, &g.tasks[i]->id, &g.agents[a]->id, g.models[i]});
          }
        }
      }
    }
  };
  const auto later = [](const Pair& a, const Pair& b) { return b < a; };
  std::set<const AgentId*> busy;
  if (self_busy) {
    busy.insert(&ctx_.self);
  }
  // Pops `pairs` in order into the schedule; true once this agent has its task (until_self).
  const auto run = [&] {
    std::make_heap(pairs.begin(), pairs.end(), later);
    for (auto end = pairs.end(); end != pairs.begin(); --end) {
      std::pop_heap(pairs.begin(), end, later);
      const Pair& p = *(end - 1);
      if (taken.count(p.task) != 0 || busy.count(p.agent) != 0) {
        continue;
      }
      schedule.push_back({p.model, *p.agent, p.cost, false});
      if (until_self && p.agent == &ctx_.self) {
        return true;
      }
      taken.insert(p.task);
      busy.insert(p.agent);
    }
    return false;
  };
  fill(/*first=*/true);
  if (!run() && bound != std::numeric_limits<double>::infinity()) {
    fill(/*first=*/false);
    run();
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
  rank(eligible, schedule, [&](int group, const EligibleTask& e) {
    ranked.push_back(Ranked{group, {e.model, ctx_.self, e.cost, false}});
  });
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
    f(group, e);
  }
}

ScheduledTask Dptss::bestPriority(const std::vector<EligibleTask>& eligible,
                                  const std::vector<ScheduledTask>& schedule) const {
  // The head of generatePriorityList without sorting the rest: the order is total (task ids
  // are distinct), so the least entry is the sorted list's first.
  // Ranked's order, compared on the eligible entries (no entry, with its agent id, is made per
  // task).
  int best_group = 0;
  const EligibleTask* best = nullptr;
  rank(eligible, schedule, [&](int group, const EligibleTask& e) {
    if (best == nullptr || std::tie(group, e.cost, e.model->task.id) <
                               std::tie(best_group, best->cost, best->model->task.id)) {
      best_group = group;
      best = &e;
    }
  });
  return {best->model, ctx_.self, best->cost, false};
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
