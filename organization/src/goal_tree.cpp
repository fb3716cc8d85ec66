#include "collbing/organization/goal_tree.h"

#include <algorithm>

#include "collbing/base/hash.h"

namespace collbing::org {

std::string_view toString(GoalState state) {
  switch (state) {
    case GoalState::kTriggered:
      return "Triggered";
    case GoalState::kActive:
      return "Active";
    case GoalState::kAchieved:
      return "Achieved";
    case GoalState::kFailed:
      return "Failed";
    case GoalState::kObviated:
      return "Obviated";
    case GoalState::kRemoved:
      return "Removed";
  }
  return "?";
}

std::uint64_t paramsHash(const Params& params) {
  base::Fnv1a h;
  const auto add = [&h](const std::string& s) {
    h.text(s).byte(0xffu);  // a byte no UTF-8 text holds: "ab","c" != "a","bc"
  };
  for (const auto& [k, v] : params) {
    add(k);
    add(v);
  }
  return h.value();
}

GoalTree::GoalTree(GoalModel model, Options options)
    : model_(std::move(model)), options_(options), counters_(model_.size(), 0) {}

// --- Bookkeeping -----------------------------------------------------------------------------

bool GoalTree::isActiveLeaf(InstanceId i) const {
  return instances_[i].state == GoalState::kActive && isLeaf(i);
}

// Every state change goes through here, so that apply() knows which leaves it touched without
// comparing every instance before and after.
void GoalTree::setState(InstanceId i, GoalState s) {
  if (applying_) {
    if (touched_mark_.size() < instances_.size()) {
      touched_mark_.resize(instances_.size(), 0);
    }
    if (touched_mark_[i] != epoch_) {
      touched_mark_[i] = epoch_;
      touched_.push_back({i, i < first_new_ && isActiveLeaf(i)});
    }
  }
  instances_[i].state = s;
  ++changes_;
  track(i);
}

void GoalTree::track(InstanceId i) {
  if (instances_[i].state == GoalState::kActive && !isLeaf(i)) {
    active_parents_.insert(i);
  } else {
    active_parents_.erase(i);
  }
}

template <class Op>
TreeChanges GoalTree::apply(Op&& op) {
  applying_ = true;
  ++epoch_;
  touched_.clear();
  first_new_ = instances_.size();
  TreeChanges changes;
  changes.error = op();
  if (changes.ok()) {
    settle();
  }
  for (const auto& [i, was] : touched_) {
    const bool now = isActiveLeaf(i);
    if (now && !was) {
      changes.added.push_back(i);
    } else if (was && !now) {
      changes.removed.push_back(i);
    }
  }
  std::sort(changes.added.begin(), changes.added.end());
  std::sort(changes.removed.begin(), changes.removed.end());
  for (InstanceId i = first_new_; i < instances_.size(); ++i) {
    changes.created.push_back(i);
  }
  applying_ = false;
  return changes;
}

InstanceId GoalTree::newInstance(SpecId spec, std::optional<InstanceId> parent,
                                 const Params& trigger) {
  InstanceGoal g;
  g.id = instances_.size();
  g.spec = spec;
  g.number = ++counters_[spec];
  g.parent = parent;
  if (parent) {
    const InstanceGoal& q = instances_[*parent];
    for (const auto& name : model_.goal(spec).params) {
      if (auto it = q.params.find(name); it != q.params.end()) {
        g.params[name] = it->second;
        g.inherited.insert(name);
      }
    }
  }
  for (const auto& [k, v] : trigger) {
    g.params[k] = v;
    g.inherited.erase(k);
  }
  g.params_hash = paramsHash(g.params);
  if (by_spec_.size() <= spec) {
    by_spec_.resize(spec + 1);
  }
  by_spec_[spec].push_back(g.id);
  instances_.push_back(std::move(g));
  ++changes_;
  track(instances_.size() - 1);
  if (parent) {
    instances_[*parent].children.push_back(instances_.size() - 1);
  }
  return instances_.size() - 1;
}

// formTree: builds every untriggered child of x. Children of an obviated instance are
// obviated; children with a precedes edge, or of a Triggered instance, start Triggered.
void GoalTree::formTree(InstanceId x) {
  const SpecId spec = instances_[x].spec;
  for (SpecId c : model_.goal(spec).children) {
    if (model_.isTriggered(c)) {
      continue;
    }
    const InstanceId i = newInstance(c, x, {});
    const GoalState ps = instances_[x].state;
    GoalState s = GoalState::kActive;
    if (ps == GoalState::kObviated || isFinal(ps)) {
      s = GoalState::kObviated;
    } else if (ps == GoalState::kTriggered || !model_.predecessors(c).empty()) {
      s = GoalState::kTriggered;
    }
    setState(i, s);
    formTree(i);
  }
}

InstanceId GoalTree::place(SpecId s, InstanceId q, const Params& p) {
  const InstanceId i = newInstance(s, q, p);
  const GoalState qs = instances_[q].state;
  if (isFinal(qs)) {
    setState(i, GoalState::kObviated);
  } else if (qs == GoalState::kTriggered) {
    setState(i, GoalState::kTriggered);
  } else {
    setState(i, GoalState::kActive);  // provisional: preceded() needs it linked
    if (preceded(i)) {
      setState(i, GoalState::kTriggered);
    }
  }
  formTree(i);
  return i;
}

std::string GoalTree::resolveParent(InstanceId g, SpecId s, InstanceId& parent) const {
  const SpecId parent_spec = *model_.goal(s).parent;
  for (std::optional<InstanceId> a = g; a; a = instances_[*a].parent) {
    if (instances_[*a].spec == parent_spec) {
      parent = *a;
      return {};
    }
  }
  const auto scope = related(g, parent_spec);
  if (scope.size() != 1) {
    return "cannot place a new " + model_.goal(s).name + ": " + std::to_string(scope.size()) +
           " instances of " + model_.goal(parent_spec).name + " are in scope of " + label(g);
  }
  parent = scope.front();
  return {};
}

void GoalTree::triggerNew(SpecId s, InstanceId q, const Params& p) {
  if (options_.merge_duplicates) {
    Params full;
    for (const auto& name : model_.goal(s).params) {
      if (auto it = instances_[q].params.find(name); it != instances_[q].params.end()) {
        full[name] = it->second;
      }
    }
    for (const auto& [k, v] : p) {
      full[k] = v;
    }
    const std::uint64_t full_hash = paramsHash(full);
    for (InstanceId c : instances_[q].children) {
      const auto& ci = instances_[c];
      if (ci.spec == s && ci.params_hash == full_hash && ci.params == full &&
          ci.state != GoalState::kRemoved) {
        return;
      }
    }
  }
  place(s, q, p);
}

void GoalTree::obviateBelow(InstanceId p) {
  for (InstanceId c : instances_[p].children) {
    auto& ci = instances_[c];
    if (ci.state == GoalState::kActive || ci.state == GoalState::kTriggered) {
      setState(c, GoalState::kObviated);
    }
    obviateBelow(c);
  }
}

void GoalTree::finish(InstanceId p, GoalState state) {
  setState(p, state);
  obviateBelow(p);
}

void GoalTree::removeTree(InstanceId i) {
  auto& g = instances_[i];
  if (g.state == GoalState::kActive || g.state == GoalState::kTriggered) {
    setState(i, GoalState::kRemoved);
  }
  for (InstanceId c : g.children) {
    removeTree(c);
  }
}

// --- Scope, precedence and completion --------------------------------------------------------

bool GoalTree::isAncestorOrSelf(InstanceId a, InstanceId x) const {
  for (std::optional<InstanceId> cur = x; cur; cur = instances_[*cur].parent) {
    if (*cur == a) {
      return true;
    }
  }
  return false;
}

// In id order. The instances of `spec` are few next to the whole tree (a replica holds an
// instance goal per object and event), so they are tested instead of walking x's subtree.
void GoalTree::descendantsOfSpec(InstanceId x, SpecId spec, std::vector<InstanceId>& out) const {
  if (spec >= by_spec_.size()) {
    return;
  }
  const auto& of_spec = by_spec_[spec];
  // Descendants are created after their ancestors: their ids are larger.
  for (auto it = std::upper_bound(of_spec.begin(), of_spec.end(), x); it != of_spec.end(); ++it) {
    if (isAncestorOrSelf(x, *it)) {
      out.push_back(*it);
    }
  }
}

std::vector<InstanceId> GoalTree::related(InstanceId g, SpecId spec) const {
  std::vector<InstanceId> out;
  const SpecId gs = instances_[g].spec;
  if (model_.isAncestorOrSelf(gs, spec) && gs != spec) {
    descendantsOfSpec(g, spec, out);
    return out;  // in id order
  }
  const SpecId c = model_.commonAncestor(gs, spec);
  InstanceId a = g;
  while (instances_[a].spec != c && instances_[a].parent) {
    a = *instances_[a].parent;
  }
  if (instances_[a].spec == spec) {
    out.push_back(a);
  } else {
    descendantsOfSpec(a, spec, out);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// An instance j that must be final before x may proceed. When j is an ancestor of x (a goal
// that triggers into its own subtree), j itself cannot finish first; it counts as settled once
// everything below it outside x's path and x's subtree is final.
bool GoalTree::settledFor(InstanceId j, InstanceId x) const {
  if (isFinal(instances_[j].state)) {
    return true;
  }
  if (!isAncestorOrSelf(j, x)) {
    return false;
  }
  std::vector<InstanceId> stack(instances_[j].children.begin(), instances_[j].children.end());
  while (!stack.empty()) {
    const InstanceId d = stack.back();
    stack.pop_back();
    if (isAncestorOrSelf(x, d)) {
      continue;  // x or below
    }
    if (!isAncestorOrSelf(d, x) && !isFinal(instances_[d].state)) {
      return false;
    }
    stack.insert(stack.end(), instances_[d].children.begin(), instances_[d].children.end());
  }
  return true;
}

bool GoalTree::preceded(InstanceId g) const {
  for (SpecId q : model_.predecessors(instances_[g].spec)) {
    std::vector<SpecId> specs{q};
    const auto& deps = model_.trigDeps(q);
    specs.insert(specs.end(), deps.begin(), deps.end());
    for (SpecId s : specs) {
      for (InstanceId j : related(g, s)) {
        if (!settledFor(j, g)) {
          return true;
        }
      }
    }
  }
  return false;
}

bool GoalTree::closed(InstanceId p) const {
  for (SpecId c : model_.goal(instances_[p].spec).children) {
    if (!model_.isTriggered(c)) {
      continue;
    }
    for (SpecId d : model_.trigDeps(c)) {
      for (InstanceId j : related(p, d)) {
        if (!settledFor(j, p)) {
          return false;
        }
      }
    }
  }
  return true;
}

bool GoalTree::done(bool achieved, InstanceId p) const {
  const auto& g = instances_[p];
  const bool is_and = model_.goal(g.spec).decomposition == Decomposition::kAnd;
  auto all = [&](auto pred) {
    return std::all_of(g.children.begin(), g.children.end(),
                       [&](InstanceId c) { return pred(instances_[c].state); });
  };
  auto any = [&](GoalState s) {
    return std::any_of(g.children.begin(), g.children.end(),
                       [&](InstanceId c) { return instances_[c].state == s; });
  };
  if (is_and) {
    if (achieved) {
      return closed(p) &&
             all([](GoalState s) { return s == GoalState::kAchieved || s == GoalState::kRemoved; });
    }
    return any(GoalState::kFailed);
  }
  if (achieved) {
    return any(GoalState::kAchieved);
  }
  return closed(p) &&
         all([](GoalState s) { return s == GoalState::kFailed || s == GoalState::kRemoved; });
}

bool GoalTree::promote(InstanceId x) {
  auto& g = instances_[x];
  bool changed = false;
  if (g.state == GoalState::kTriggered && !preceded(x)) {
    setState(x, GoalState::kActive);
    changed = true;
  }
  if (instances_[x].state == GoalState::kActive) {
    // promote() adds no children (and instances_ does not grow), so indices stay valid.
    for (std::size_t k = 0; k < instances_[x].children.size(); ++k) {
      changed = promote(instances_[x].children[k]) || changed;
    }
  }
  return changed;
}

// Runs promotion and completion to a fixpoint: held-back goals whose predecessors are final
// become active, and active non-leaf goals whose AND/OR condition holds are achieved or failed
// (children before parents, since children have higher ids).
void GoalTree::settle() {
  if (instances_.empty()) {
    return;
  }
  bool changed = true;
  std::vector<InstanceId> parents;
  while (changed) {
    changed = promote(0);
    // The active non-leaf goals, last first. Finishing one only ever deactivates goals, so
    // this list holds every goal the pass must look at.
    parents.assign(active_parents_.rbegin(), active_parents_.rend());
    for (InstanceId i : parents) {
      if (instances_[i].state != GoalState::kActive) {
        continue;
      }
      if (done(true, i)) {
        finish(i, GoalState::kAchieved);
        changed = true;
      } else if (done(false, i)) {
        finish(i, GoalState::kFailed);
        changed = true;
      }
    }
  }
}

// --- Events ----------------------------------------------------------------------------------

TreeChanges GoalTree::initialize(const Params& root_params) {
  return apply([&]() -> std::string {
    if (!instances_.empty()) {
      return "the goal tree is already initialized";
    }
    const InstanceId r = newInstance(model_.root(), std::nullopt, root_params);
    setState(r, GoalState::kActive);
    formTree(r);
    return {};
  });
}

TreeChanges GoalTree::achieve(InstanceId goal) {
  return apply([&]() -> std::string {
    if (goal >= instances_.size()) {
      return "no instance goal #" + std::to_string(goal);
    }
    if (instances_[goal].state != GoalState::kActive) {
      return label(goal) + " is " + std::string(toString(instances_[goal].state)) + ", not Active";
    }
    finish(goal, GoalState::kAchieved);
    return {};
  });
}

TreeChanges GoalTree::fail(InstanceId goal) {
  return apply([&]() -> std::string {
    if (goal >= instances_.size()) {
      return "no instance goal #" + std::to_string(goal);
    }
    if (instances_[goal].state != GoalState::kActive) {
      return label(goal) + " is " + std::string(toString(instances_[goal].state)) + ", not Active";
    }
    finish(goal, GoalState::kFailed);
    return {};
  });
}

TreeChanges GoalTree::markAchieved(InstanceId goal) {
  return apply([&]() -> std::string {
    if (goal >= instances_.size()) {
      return "no instance goal #" + std::to_string(goal);
    }
    if (!isFinal(instances_[goal].state)) {
      finish(goal, GoalState::kAchieved);
    }
    return {};
  });
}

TreeChanges GoalTree::raise(InstanceId goal, const std::string& event, const Params& params) {
  return apply([&]() -> std::string {
    if (goal >= instances_.size()) {
      return "no instance goal #" + std::to_string(goal);
    }
    const SpecId spec = instances_[goal].spec;
    if (instances_[goal].state != GoalState::kActive) {
      return label(goal) + " is " + std::string(toString(instances_[goal].state)) +
             ", not Active, so it cannot raise " + event;
    }
    if (!model_.declaresEvent(spec, event)) {
      return "event " + event + " is not declared on " + model_.goal(spec).name +
             " or its ancestors";
    }
    const auto positive = model_.triggersFor(spec, event, true);
    const auto negative = model_.triggersFor(spec, event, false);
    // The parameters must be the ones every trigger of the event declares, no more, no fewer.
    for (const auto* list : {&positive, &negative}) {
      for (const TriggerSpec* t : *list) {
        const std::set<std::string> declared(t->params.begin(), t->params.end());
        std::set<std::string> given;
        for (const auto& [name, value] : params) {
          given.insert(name);
        }
        if (given != declared) {
          const auto names = [](const std::set<std::string>& set) {
            std::string out;
            for (const std::string& n : set) {
              out += (out.empty() ? "" : ", ") + n;
            }
            return "(" + out + ")";
          };
          return "event " + event + " takes the parameters " + names(declared) + " (its " +
                 (t->positive ? "trigger" : "negative trigger") + " of " + model_.goal(t->to).name +
                 "), not " + names(given);
        }
      }
    }
    // Every new instance's parent is found before anything changes, against the tree as it is
    // when the event is raised: a refused event changes nothing.
    std::vector<InstanceId> parents(positive.size());
    for (std::size_t k = 0; k < positive.size(); ++k) {
      if (std::string e = resolveParent(goal, positive[k]->to, parents[k]); !e.empty()) {
        return e;
      }
    }
    for (std::size_t k = 0; k < positive.size(); ++k) {
      triggerNew(positive[k]->to, parents[k], params);
    }
    std::vector<InstanceId> victims;
    for (const TriggerSpec* t : negative) {
      for (InstanceId i : related(goal, t->to)) {
        const auto& ig = instances_[i];
        if (ig.params == params &&
            (ig.state == GoalState::kActive || ig.state == GoalState::kTriggered) &&
            std::find(victims.begin(), victims.end(), i) == victims.end()) {
          victims.push_back(i);
        }
      }
    }
    for (InstanceId i : victims) {
      removeTree(i);
    }
    return {};
  });
}

TreeChanges GoalTree::create(SpecId spec, const Params& params) {
  return apply([&]() -> std::string {
    if (instances_.empty()) {
      return "the goal tree is not initialized";
    }
    if (spec >= model_.size() || spec == model_.root()) {
      return "cannot create an instance of that goal";
    }
    if (options_.merge_duplicates) {
      if (auto existing = find(spec, params);
          existing && instances_[*existing].state != GoalState::kRemoved) {
        return {};
      }
    }
    const SpecId parent_spec = *model_.goal(spec).parent;
    std::vector<InstanceId> candidates;
    for (const auto& q : instances_) {
      if (q.spec != parent_spec || q.state == GoalState::kRemoved) {
        continue;
      }
      const bool agrees = std::all_of(q.params.begin(), q.params.end(), [&](const auto& kv) {
        auto it = params.find(kv.first);
        return it == params.end() || it->second == kv.second;
      });
      if (agrees) {
        candidates.push_back(q.id);
      }
    }
    if (candidates.size() > 1) {
      std::vector<InstanceId> live;
      for (InstanceId c : candidates) {
        if (!isFinal(instances_[c].state)) {
          live.push_back(c);
        }
      }
      if (!live.empty()) {
        candidates = live;
      }
    }
    if (candidates.size() != 1) {
      return "cannot place " + model_.goal(spec).name + ": " + std::to_string(candidates.size()) +
             " matching instances of " + model_.goal(parent_spec).name;
    }
    place(spec, candidates.front(), params);
    return {};
  });
}

// --- Queries ---------------------------------------------------------------------------------

std::string GoalTree::label(InstanceId id) const {
  const auto& g = instances_.at(id);
  return model_.goal(g.spec).name + "[" + std::to_string(g.number) + "]";
}

std::optional<InstanceId> GoalTree::findLabel(std::string_view text) const {
  for (InstanceId i = 0; i < instances_.size(); ++i) {
    if (label(i) == text) {
      return i;
    }
  }
  return std::nullopt;
}

std::optional<InstanceId> GoalTree::find(SpecId spec, const Params& params) const {
  std::optional<InstanceId> removed;
  const std::uint64_t hash = paramsHash(params);
  static const std::vector<InstanceId> kNone;
  const auto& of_spec = spec < by_spec_.size() ? by_spec_[spec] : kNone;
  for (InstanceId i : of_spec) {  // in id order, as instances_
    const InstanceGoal& g = instances_[i];
    if (g.params_hash == hash && g.params == params) {
      if (g.state != GoalState::kRemoved) {
        return g.id;
      }
      if (!removed) {
        removed = g.id;
      }
    }
  }
  return removed;
}

std::vector<InstanceId> GoalTree::inState(GoalState state) const {
  std::vector<InstanceId> out;
  for (const auto& g : instances_) {
    if (g.state == state) {
      out.push_back(g.id);
    }
  }
  return out;
}

std::vector<std::string> GoalTree::labels(GoalState state) const {
  std::vector<std::string> out;
  for (InstanceId i : inState(state)) {
    out.push_back(label(i));
  }
  return out;
}

std::vector<InstanceId> GoalTree::activeLeaves() const {
  std::vector<InstanceId> out;
  for (const auto& g : instances_) {
    if (g.state == GoalState::kActive && isLeaf(g.id)) {
      out.push_back(g.id);
    }
  }
  return out;
}

bool GoalTree::finished() const {
  return !instances_.empty() && isFinal(instances_[0].state);
}

}  // namespace collbing::org
