#include "collbing/organization/goal_tree.h"

#include <algorithm>
#include <cassert>
#include <stdexcept>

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

// --- Storage ---------------------------------------------------------------------------------

std::size_t GoalTree::baseSize() const {
  return base_ ? base_->instances.size() : 0;
}

const InstanceGoal& GoalTree::shared(InstanceId i) const {
  if (!overlay_.empty()) {
    if (auto it = overlay_.find(i); it != overlay_.end()) {
      return it->second;
    }
  }
  return base_->instances[i];
}

InstanceGoal& GoalTree::mut(InstanceId i) {
  const std::size_t nb = baseSize();
  if (i >= nb) {
    return own_[i - nb];
  }
  auto [it, inserted] = overlay_.try_emplace(i);
  if (inserted) {
    it->second = base_->instances[i];  // first change here: copy it out of the snapshot
  }
  return it->second;
}

const InstanceGoal& GoalTree::instance(InstanceId id) const {
  if (id >= size()) {
    throw std::out_of_range("no instance goal #" + std::to_string(id));
  }
  return get(id);
}

std::vector<InstanceGoal> GoalTree::instances() const {
  std::vector<InstanceGoal> out;
  out.reserve(size());
  for (InstanceId i = 0; i < size(); ++i) {
    out.push_back(get(i));
  }
  return out;
}

template <class F>
void GoalTree::forSpec(SpecId spec, InstanceId after, F&& f) const {
  const bool all = after == static_cast<InstanceId>(-1);
  const auto visit = [&](const std::vector<InstanceId>& ids) {
    auto it = all ? ids.begin() : std::upper_bound(ids.begin(), ids.end(), after);
    for (; it != ids.end(); ++it) {
      if (!f(*it)) {
        return false;
      }
    }
    return true;
  };
  if (base_ && spec < base_->by_spec.size() && !visit(base_->by_spec[spec])) {
    return;
  }
  if (spec < by_spec_.size()) {
    visit(by_spec_[spec]);
  }
}

const std::vector<InstanceId>* GoalTree::baseOfSpec(SpecId spec) const {
  return base_ && spec < base_->by_spec.size() ? &base_->by_spec[spec] : nullptr;
}

std::size_t GoalTree::count(SpecId spec) const {
  std::size_t n = spec < by_spec_.size() ? by_spec_[spec].size() : 0;
  if (base_ && spec < base_->by_spec.size()) {
    n += base_->by_spec[spec].size();
  }
  return n;
}

GoalTree::Snapshot GoalTree::freeze() const {
  auto f = std::make_shared<Frozen>();
  f->instances = instances();
  f->by_spec.resize(std::max(by_spec_.size(), base_ ? base_->by_spec.size() : 0));
  for (SpecId spec = 0; spec < f->by_spec.size(); ++spec) {
    forSpec(spec, static_cast<InstanceId>(-1), [&](InstanceId i) {
      f->by_spec[spec].push_back(i);
      return true;
    });
  }
  f->counters = counters_;
  f->active_parents = active_parents_;
  f->changes = changes_;
  return f;
}

void GoalTree::adopt(Snapshot snapshot) {
  assert(snapshot && !applying_);
  base_ = std::move(snapshot);
  overlay_.clear();
  own_.clear();
  by_spec_.clear();
  counters_ = base_->counters;
  active_parents_ = base_->active_parents;
  changes_ = base_->changes;
}

bool GoalTree::holds(const Snapshot& snapshot) const {
  return snapshot && base_ == snapshot && overlay_.empty() && own_.empty() &&
         changes_ == snapshot->changes;
}

void GoalTree::materialize() {
  if (!base_) {
    return;
  }
  const Snapshot keep = freeze();
  base_.reset();
  own_ = keep->instances;
  overlay_.clear();
  by_spec_ = keep->by_spec;
}

bool GoalTree::sameState(const GoalTree& a, const GoalTree& b) {
  if (a.size() != b.size() || a.counters_ != b.counters_ ||
      a.active_parents_ != b.active_parents_) {
    return false;
  }
  for (InstanceId i = 0; i < a.size(); ++i) {
    const InstanceGoal& x = a.get(i);
    const InstanceGoal& y = b.get(i);
    if (x.id != y.id || x.spec != y.spec || x.number != y.number || x.params != y.params ||
        x.inherited != y.inherited || x.parent != y.parent || x.children != y.children ||
        x.state != y.state || x.params_hash != y.params_hash) {
      return false;
    }
  }
  for (SpecId spec = 0; spec < a.model_.size(); ++spec) {
    std::vector<InstanceId> ia;
    std::vector<InstanceId> ib;
    a.forSpec(spec, static_cast<InstanceId>(-1), [&](InstanceId i) {
      ia.push_back(i);
      return true;
    });
    b.forSpec(spec, static_cast<InstanceId>(-1), [&](InstanceId i) {
      ib.push_back(i);
      return true;
    });
    if (ia != ib) {
      return false;
    }
  }
  return true;
}

// --- Bookkeeping -----------------------------------------------------------------------------

bool GoalTree::isActiveLeaf(InstanceId i) const {
  return get(i).state == GoalState::kActive && isLeaf(i);
}

// Every state change goes through here, so that apply() knows which leaves it touched without
// comparing every instance before and after.
void GoalTree::setState(InstanceId i, GoalState s) {
  if (applying_) {
    if (touched_set_.insert(i).second) {
      touched_.push_back({i, i < first_new_ && isActiveLeaf(i)});
    }
  }
  mut(i).state = s;
  ++changes_;
  track(i);
}

void GoalTree::track(InstanceId i) {
  if (get(i).state == GoalState::kActive && !isLeaf(i)) {
    active_parents_.insert(i);
  } else {
    active_parents_.erase(i);
  }
}

template <class Op>
TreeChanges GoalTree::apply(Op&& op) {
  applying_ = true;
  if (touched_set_.size() > 64) {
    touched_set_ = {};  // do not keep the buckets of a large change
  } else {
    touched_set_.clear();
  }
  touched_.clear();
  first_new_ = size();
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
  for (InstanceId i = first_new_; i < size(); ++i) {
    changes.created.push_back(i);
  }
  applying_ = false;
  return changes;
}

InstanceId GoalTree::newInstance(SpecId spec, std::optional<InstanceId> parent,
                                 const Params& trigger) {
  InstanceGoal g;
  g.id = size();
  g.spec = spec;
  g.number = ++counters_[spec];
  g.parent = parent;
  if (parent) {
    const InstanceGoal& q = get(*parent);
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
  const InstanceId id = g.id;
  own_.push_back(std::move(g));
  ++changes_;
  track(id);
  if (parent) {
    mut(*parent).children.push_back(id);
  }
  return id;
}

// formTree: builds every untriggered child of x. Children of an obviated instance are
// obviated; children with a precedes edge, or of a Triggered instance, start Triggered.
void GoalTree::formTree(InstanceId x) {
  const SpecId spec = get(x).spec;
  for (SpecId c : model_.goal(spec).children) {
    if (model_.isTriggered(c)) {
      continue;
    }
    const InstanceId i = newInstance(c, x, {});
    const GoalState ps = get(x).state;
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
  const GoalState qs = get(q).state;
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
  for (std::optional<InstanceId> a = g; a; a = get(*a).parent) {
    if (get(*a).spec == parent_spec) {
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
      if (auto it = get(q).params.find(name); it != get(q).params.end()) {
        full[name] = it->second;
      }
    }
    for (const auto& [k, v] : p) {
      full[k] = v;
    }
    const std::uint64_t full_hash = paramsHash(full);
    for (InstanceId c : get(q).children) {
      const auto& ci = get(c);
      if (ci.spec == s && ci.params_hash == full_hash && ci.params == full &&
          ci.state != GoalState::kRemoved) {
        return;
      }
    }
  }
  place(s, q, p);
}

void GoalTree::obviateBelow(InstanceId p) {
  // By index: setState may copy p out of the snapshot, which moves its children list.
  for (std::size_t k = 0; k < get(p).children.size(); ++k) {
    const InstanceId c = get(p).children[k];
    const GoalState cs = get(c).state;
    if (cs == GoalState::kActive || cs == GoalState::kTriggered) {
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
  const GoalState s = get(i).state;
  if (s == GoalState::kActive || s == GoalState::kTriggered) {
    setState(i, GoalState::kRemoved);
  }
  for (std::size_t k = 0; k < get(i).children.size(); ++k) {
    removeTree(get(i).children[k]);
  }
}

// --- Scope, precedence and completion --------------------------------------------------------

bool GoalTree::isAncestorOrSelf(InstanceId a, InstanceId x) const {
  for (std::optional<InstanceId> cur = x; cur; cur = get(*cur).parent) {
    if (*cur == a) {
      return true;
    }
  }
  return false;
}

// In id order. The instances of `spec` are few next to the whole tree (a replica holds an
// instance goal per object and event), so they are tested instead of walking x's subtree.
void GoalTree::descendantsOfSpec(InstanceId x, SpecId spec, std::vector<InstanceId>& out) const {
  // Descendants are created after their ancestors: their ids are larger.
  forSpec(spec, x, [&](InstanceId i) {
    if (isAncestorOrSelf(x, i)) {
      out.push_back(i);
    }
    return true;
  });
}

std::vector<InstanceId> GoalTree::related(InstanceId g, SpecId spec) const {
  std::vector<InstanceId> out;
  const SpecId gs = get(g).spec;
  if (model_.isAncestorOrSelf(gs, spec) && gs != spec) {
    descendantsOfSpec(g, spec, out);
    return out;  // in id order
  }
  const SpecId c = model_.commonAncestor(gs, spec);
  InstanceId a = g;
  while (get(a).spec != c && get(a).parent) {
    a = *get(a).parent;
  }
  if (get(a).spec == spec) {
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
  if (isFinal(get(j).state)) {
    return true;
  }
  if (!isAncestorOrSelf(j, x)) {
    return false;
  }
  std::vector<InstanceId> stack(get(j).children.begin(), get(j).children.end());
  while (!stack.empty()) {
    const InstanceId d = stack.back();
    stack.pop_back();
    if (isAncestorOrSelf(x, d)) {
      continue;  // x or below
    }
    if (!isAncestorOrSelf(d, x) && !isFinal(get(d).state)) {
      return false;
    }
    stack.insert(stack.end(), get(d).children.begin(), get(d).children.end());
  }
  return true;
}

bool GoalTree::preceded(InstanceId g) const {
  for (SpecId q : model_.predecessors(get(g).spec)) {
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
  for (SpecId c : model_.goal(get(p).spec).children) {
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
  const auto& g = get(p);
  const bool is_and = model_.goal(g.spec).decomposition == Decomposition::kAnd;
  auto all = [&](auto pred) {
    return std::all_of(g.children.begin(), g.children.end(),
                       [&](InstanceId c) { return pred(get(c).state); });
  };
  auto any = [&](GoalState s) {
    return std::any_of(g.children.begin(), g.children.end(),
                       [&](InstanceId c) { return get(c).state == s; });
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
  bool changed = false;
  if (get(x).state == GoalState::kTriggered && !preceded(x)) {
    setState(x, GoalState::kActive);
    changed = true;
  }
  if (get(x).state == GoalState::kActive) {
    // promote() adds no children (and the tree does not grow), so indices stay valid; x is
    // looked up each time, since a change may copy it out of the snapshot.
    for (std::size_t k = 0; k < get(x).children.size(); ++k) {
      changed = promote(get(x).children[k]) || changed;
    }
  }
  return changed;
}

// Runs promotion and completion to a fixpoint: held-back goals whose predecessors are final
// become active, and active non-leaf goals whose AND/OR condition holds are achieved or failed
// (children before parents, since children have higher ids).
void GoalTree::settle() {
  if (size() == 0) {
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
      if (get(i).state != GoalState::kActive) {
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
    if (size() != 0) {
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
    if (goal >= size()) {
      return "no instance goal #" + std::to_string(goal);
    }
    if (get(goal).state != GoalState::kActive) {
      return label(goal) + " is " + std::string(toString(get(goal).state)) + ", not Active";
    }
    finish(goal, GoalState::kAchieved);
    return {};
  });
}

TreeChanges GoalTree::fail(InstanceId goal) {
  return apply([&]() -> std::string {
    if (goal >= size()) {
      return "no instance goal #" + std::to_string(goal);
    }
    if (get(goal).state != GoalState::kActive) {
      return label(goal) + " is " + std::string(toString(get(goal).state)) + ", not Active";
    }
    finish(goal, GoalState::kFailed);
    return {};
  });
}

TreeChanges GoalTree::markAchieved(InstanceId goal) {
  return apply([&]() -> std::string {
    if (goal >= size()) {
      return "no instance goal #" + std::to_string(goal);
    }
    if (!isFinal(get(goal).state)) {
      finish(goal, GoalState::kAchieved);
    }
    return {};
  });
}

TreeChanges GoalTree::raise(InstanceId goal, const std::string& event, const Params& params) {
  return apply([&]() -> std::string {
    if (goal >= size()) {
      return "no instance goal #" + std::to_string(goal);
    }
    const SpecId spec = get(goal).spec;
    if (get(goal).state != GoalState::kActive) {
      return label(goal) + " is " + std::string(toString(get(goal).state)) +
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
        const auto& ig = get(i);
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
    if (size() == 0) {
      return "the goal tree is not initialized";
    }
    if (spec >= model_.size() || spec == model_.root()) {
      return "cannot create an instance of that goal";
    }
    if (options_.merge_duplicates) {
      if (auto existing = find(spec, params);
          existing && get(*existing).state != GoalState::kRemoved) {
        return {};
      }
    }
    const SpecId parent_spec = *model_.goal(spec).parent;
    std::vector<InstanceId> candidates;
    forSpec(parent_spec, static_cast<InstanceId>(-1), [&](InstanceId i) {  // in id order
      const InstanceGoal& q = get(i);
      if (q.state == GoalState::kRemoved) {
        return true;
      }
      const bool agrees = std::all_of(q.params.begin(), q.params.end(), [&](const auto& kv) {
        auto it = params.find(kv.first);
        return it == params.end() || it->second == kv.second;
      });
      if (agrees) {
        candidates.push_back(q.id);
      }
      return true;
    });
    if (candidates.size() > 1) {
      std::vector<InstanceId> live;
      for (InstanceId c : candidates) {
        if (!isFinal(get(c).state)) {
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
  const auto& g = instance(id);
  return model_.goal(g.spec).name + "[" + std::to_string(g.number) + "]";
}

std::optional<InstanceId> GoalTree::findLabel(std::string_view text) const {
  for (InstanceId i = 0; i < size(); ++i) {
    if (label(i) == text) {
      return i;
    }
  }
  return std::nullopt;
}

std::optional<InstanceId> GoalTree::find(SpecId spec, const Params& params) const {
  std::optional<InstanceId> removed;
  const std::uint64_t hash = paramsHash(params);
  std::optional<InstanceId> live;
  forSpec(spec, static_cast<InstanceId>(-1), [&](InstanceId i) {  // in id order
    const InstanceGoal& g = get(i);
    if (g.params_hash == hash && g.params == params) {
      if (g.state != GoalState::kRemoved) {
        live = g.id;
        return false;
      }
      if (!removed) {
        removed = g.id;
      }
    }
    return true;
  });
  return live ? live : removed;
}

std::vector<InstanceId> GoalTree::inState(GoalState state) const {
  std::vector<InstanceId> out;
  for (InstanceId i = 0; i < size(); ++i) {
    if (get(i).state == state) {
      out.push_back(i);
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
  for (InstanceId i = 0; i < size(); ++i) {
    if (get(i).state == GoalState::kActive && isLeaf(i)) {
      out.push_back(i);
    }
  }
  return out;
}

bool GoalTree::finished() const {
  return size() != 0 && isFinal(get(0).state);
}

}  // namespace collbing::org
