#include "collbing/organization/goal_model.h"

#include <algorithm>
#include <functional>
#include <map>
#include <set>

namespace collbing::org {

namespace {

void report(core::Diagnostics& diags, const SourceRef& where, std::string message) {
  diags.add(where.file, where.line, std::move(message));
}

std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

}  // namespace

// --- GoalModel -------------------------------------------------------------------------------

const ParamSpec* GoalSpec::param(const std::string& name) const {
  for (const auto& p : param_specs) {
    if (p.name == name) {
      return &p;
    }
  }
  return nullptr;
}

std::optional<SpecId> GoalModel::find(const std::string& name) const {
  for (SpecId i = 0; i < goals_.size(); ++i) {
    if (goals_[i].name == name) {
      return i;
    }
  }
  return std::nullopt;
}

bool GoalModel::isAncestorOrSelf(SpecId anc, SpecId id) const {
  std::optional<SpecId> cur = id;
  while (cur) {
    if (*cur == anc) {
      return true;
    }
    cur = goals_[*cur].parent;
  }
  return false;
}

SpecId GoalModel::commonAncestor(SpecId a, SpecId b) const {
  std::optional<SpecId> cur = a;
  while (cur) {
    if (isAncestorOrSelf(*cur, b)) {
      return *cur;
    }
    cur = goals_[*cur].parent;
  }
  return root();
}

std::vector<const TriggerSpec*> GoalModel::triggersFor(SpecId raiser, const std::string& event,
                                                       bool positive) const {
  std::vector<const TriggerSpec*> out;
  for (const auto& t : triggers_) {
    if (t.positive == positive && t.event == event && isAncestorOrSelf(t.from, raiser)) {
      out.push_back(&t);
    }
  }
  return out;
}

bool GoalModel::declaresEvent(SpecId raiser, const std::string& event) const {
  return std::any_of(triggers_.begin(), triggers_.end(), [&](const TriggerSpec& t) {
    return t.event == event && isAncestorOrSelf(t.from, raiser);
  });
}

std::vector<SpecId> GoalModel::leaves() const {
  std::vector<SpecId> out;
  for (SpecId i = 0; i < goals_.size(); ++i) {
    if (goals_[i].isLeaf()) {
      out.push_back(i);
    }
  }
  return out;
}

std::size_t GoalModel::positiveTriggerCount() const {
  return static_cast<std::size_t>(std::count_if(triggers_.begin(), triggers_.end(),
                                                [](const TriggerSpec& t) { return t.positive; }));
}

std::size_t GoalModel::negativeTriggerCount() const {
  return triggers_.size() - positiveTriggerCount();
}

void GoalModel::computeDerived() {
  const std::size_t n = goals_.size();
  triggered_.assign(n, false);
  preceded_by_.assign(n, {});
  for (const auto& t : triggers_) {
    if (t.positive) {
      triggered_[t.to] = true;
    }
  }
  for (const auto& p : precedes_) {
    auto& v = preceded_by_[p.to];
    if (std::find(v.begin(), v.end(), p.from) == v.end()) {
      v.push_back(p.from);
    }
  }
  for (auto& v : preceded_by_) {
    std::sort(v.begin(), v.end());
  }
  // trigDeps as a least fixpoint (trigger cycles are allowed):
  //   deps(s) = U over triggers t->s of {t} U deps(t) U deps(a) for every positively-triggered
  //             proper ancestor a of t strictly below the common ancestor of t and s.
  std::vector<std::set<SpecId>> deps(n);
  bool changed = true;
  while (changed) {
    changed = false;
    for (const auto& t : triggers_) {
      if (!t.positive) {
        continue;
      }
      std::set<SpecId> add{t.from};
      add.insert(deps[t.from].begin(), deps[t.from].end());
      const SpecId stop = commonAncestor(t.from, t.to);
      for (auto a = goals_[t.from].parent; a && *a != stop && !isAncestorOrSelf(*a, stop);
           a = goals_[*a].parent) {
        if (triggered_[*a]) {
          add.insert(deps[*a].begin(), deps[*a].end());
        }
      }
      for (SpecId d : add) {
        if (deps[t.to].insert(d).second) {
          changed = true;
        }
      }
    }
  }
  trig_deps_.assign(n, {});
  for (SpecId i = 0; i < n; ++i) {
    trig_deps_[i].assign(deps[i].begin(), deps[i].end());
  }
}

// --- GoalModelBuilder ------------------------------------------------------------------------

void GoalModelBuilder::addGoal(std::string name, std::string parent, Decomposition decomposition,
                               std::vector<std::string> params, SourceRef where, bool auctioned,
                               double preference) {
  if (!parent.empty()) {
    edges_.push_back({parent, name, where});
  }
  goals_.push_back(
      {std::move(name), decomposition, std::move(params), std::move(where), auctioned, preference});
}

void GoalModelBuilder::setParameterType(const std::string& goal, const std::string& param,
                                        std::string type, SourceRef where) {
  param_types_.push_back({goal, param, std::move(type), std::move(where)});
}

void GoalModelBuilder::addChild(std::string parent, std::string child, SourceRef where) {
  edges_.push_back({std::move(parent), std::move(child), std::move(where)});
}

void GoalModelBuilder::setDecomposition(const std::string& goal, Decomposition decomposition) {
  decompositions_.emplace_back(goal, decomposition);
}

void GoalModelBuilder::addTrigger(std::string from, std::string event, std::string to,
                                  std::vector<std::string> params, SourceRef where) {
  triggers_.push_back({std::move(from), std::move(event), std::move(to), std::move(params), true,
                       std::move(where)});
}

void GoalModelBuilder::addNegativeTrigger(std::string from, std::string event, std::string to,
                                          std::vector<std::string> params, SourceRef where) {
  triggers_.push_back({std::move(from), std::move(event), std::move(to), std::move(params), false,
                       std::move(where)});
}

void GoalModelBuilder::addPrecedes(std::string from, std::string to, SourceRef where) {
  precedes_.push_back({std::move(from), std::move(to), std::move(where)});
}

void GoalModelBuilder::setRoot(std::string name, SourceRef where) {
  root_ = std::move(name);
  root_where_ = std::move(where);
}

// --- GoalModelBuilder::build and its passes ------------------------------------------------
//
// build() runs the passes in order: names (indexGoals), parents (resolveParents), the root
// (findRoot), the tree in pre-order (orderFromRoot), the names relations refer to
// (resolveRelations), then, with a root, the model (assemble), its parameters' types
// (typeParameters) and its semantic checks
// (checkRootUnconstrained, checkCrossTreeTriggers, checkPrecedes, checkReachability). Each pass
// reports what it finds and the later ones go on with what resolves, so that one load reports
// every problem.

struct GoalModelBuilder::Resolution {
  SourceRef model_where;                     ///< The file, for problems of the whole model.
  std::map<std::string, std::size_t> index;  ///< Goal name -> position in goals_ (first one).
  std::map<std::string, std::string> parent_of;
  std::map<std::string, std::vector<std::string>> children_of;
  std::string root;                ///< Empty when there is no single root.
  std::vector<std::string> order;  ///< The goals under the root, in pre-order.

  const std::vector<std::string>& children(const std::string& name) const {
    static const std::vector<std::string> none;
    auto it = children_of.find(name);
    return it == children_of.end() ? none : it->second;
  }
};

/// Names: every goal has one, and no name is declared twice.
void GoalModelBuilder::indexGoals(Resolution& r, core::Diagnostics& diags) const {
  for (std::size_t i = 0; i < goals_.size(); ++i) {
    const auto& g = goals_[i];
    if (g.name.empty()) {
      report(diags, g.where, "goal without a name");
      continue;
    }
    auto [it, fresh] = r.index.emplace(g.name, i);
    if (!fresh) {
      report(diags, g.where,
             "goal " + quoted(g.name) + " is declared twice (first at line " +
                 std::to_string(goals_[it->second].where.line) + ")");
    }
  }
}

/// Parents: both ends of every parent-child edge are declared, and a goal has one parent.
void GoalModelBuilder::resolveParents(Resolution& r, core::Diagnostics& diags) const {
  for (const auto& e : edges_) {
    bool bad = false;
    if (!r.index.count(e.parent)) {
      report(diags, e.where,
             "unknown goal " + quoted(e.parent) + " (parent of " + quoted(e.child) + ")");
      bad = true;
    }
    if (!r.index.count(e.child)) {
      report(diags, e.where,
             "unknown goal " + quoted(e.child) + " (child of " + quoted(e.parent) + ")");
      bad = true;
    }
    if (bad) {
      continue;
    }
    auto [it, fresh] = r.parent_of.emplace(e.child, e.parent);
    if (!fresh && it->second != e.parent) {
      report(diags, e.where,
             "goal " + quoted(e.child) + " has two parents, " + quoted(it->second) + " and " +
                 quoted(e.parent));
      continue;
    }
    if (fresh) {
      r.children_of[e.parent].push_back(e.child);
    }
  }
}

/// The root: the one named (declared, without a parent), or else the only goal without a parent.
void GoalModelBuilder::findRoot(Resolution& r, core::Diagnostics& diags) const {
  if (!root_.empty()) {
    if (!r.index.count(root_)) {
      report(diags, root_where_, "the root goal " + quoted(root_) + " is not declared");
    } else if (auto it = r.parent_of.find(root_); it != r.parent_of.end()) {
      report(diags, root_where_,
             "the root goal " + quoted(root_) + " has a parent, " + quoted(it->second));
    } else {
      r.root = root_;
    }
    return;
  }
  std::vector<std::size_t> tops;
  for (std::size_t i = 0; i < goals_.size(); ++i) {
    if (!goals_[i].name.empty() && !r.parent_of.count(goals_[i].name) &&
        r.index.at(goals_[i].name) == i) {
      tops.push_back(i);
    }
  }
  if (tops.empty()) {
    report(diags, r.model_where, "no root goal: every goal has a parent");
  } else if (tops.size() > 1) {
    for (std::size_t k = 1; k < tops.size(); ++k) {
      report(diags, goals_[tops[k]].where,
             "goal " + quoted(goals_[tops[k]].name) + " has no parent, but " +
                 quoted(goals_[tops[0]].name) + " is already the root");
    }
  } else {
    r.root = goals_[tops[0]].name;
  }
}

/// The tree: the goals under the root in pre-order; every other goal is reported.
void GoalModelBuilder::orderFromRoot(Resolution& r, core::Diagnostics& diags) const {
  if (r.root.empty()) {
    return;
  }
  std::set<std::string> seen;
  std::function<void(const std::string&)> visit = [&](const std::string& name) {
    if (!seen.insert(name).second) {
      return;
    }
    r.order.push_back(name);
    for (const auto& c : r.children(name)) {
      visit(c);
    }
  };
  visit(r.root);
  for (std::size_t i = 0; i < goals_.size(); ++i) {
    const auto& g = goals_[i];
    if (g.name.empty() || r.index.at(g.name) != i || seen.count(g.name)) {
      continue;
    }
    if (r.parent_of.count(g.name)) {
      report(diags, g.where,
             "goal " + quoted(g.name) + " is not under the root goal " + quoted(r.root) +
                 " (cycle of parents?)");
    } else {
      report(diags, g.where,
             "goal " + quoted(g.name) + " has no parent, but " + quoted(r.root) + " is the root");
    }
  }
}

/// Relations: every trigger has an event, and triggers and precedes name declared goals.
void GoalModelBuilder::resolveRelations(const Resolution& r, core::Diagnostics& diags) const {
  auto resolve = [&](const std::string& name, const SourceRef& where, const std::string& what) {
    if (!r.index.count(name)) {
      report(diags, where, what + " refers to unknown goal " + quoted(name));
    }
  };
  for (const auto& t : triggers_) {
    const std::string what =
        std::string(t.positive ? "trigger" : "negative trigger") + " " + quoted(t.event);
    if (t.event.empty()) {
      report(diags, t.where,
             std::string(t.positive ? "trigger" : "negative trigger") + " without an event name");
    }
    resolve(t.from, t.where, what);
    resolve(t.to, t.where, what);
  }
  for (const auto& p : precedes_) {
    resolve(p.from, p.where, "precedes");
    resolve(p.to, p.where, "precedes");
  }
}

/// The model: the goals under the root in pre-order with their ids, the relations between
/// them, and what is derived from those (triggered, preceded_by, trigDeps).
GoalModel GoalModelBuilder::assemble(const Resolution& r) const {
  GoalModel model;
  model.name_ = name_;
  std::map<std::string, SpecId> id_of;
  for (SpecId i = 0; i < r.order.size(); ++i) {
    id_of[r.order[i]] = i;
  }
  for (const auto& name : r.order) {
    const auto& src = goals_[r.index.at(name)];
    GoalSpec g;
    g.name = src.name;
    g.decomposition = src.decomposition;
    for (const auto& [goal, d] : decompositions_) {
      if (goal == name) {
        g.decomposition = d;
      }
    }
    g.auctioned = src.auctioned;
    g.preference = src.preference;
    g.params = src.params;
    g.where = src.where;
    if (auto it = r.parent_of.find(name); it != r.parent_of.end()) {
      g.parent = id_of.at(it->second);
    }
    for (const auto& c : r.children(name)) {
      g.children.push_back(id_of.at(c));
    }
    model.goals_.push_back(std::move(g));
  }
  for (const auto& t : triggers_) {
    if (id_of.count(t.from) && id_of.count(t.to) && !t.event.empty()) {
      model.triggers_.push_back(
          {t.event, id_of.at(t.from), id_of.at(t.to), t.positive, t.params, t.where});
    }
  }
  for (const auto& p : precedes_) {
    if (id_of.count(p.from) && id_of.count(p.to)) {
      model.precedes_.push_back({id_of.at(p.from), id_of.at(p.to), p.where});
    }
  }
  model.computeDerived();
  return model;
}

/// Parameters: each goal's parameters with the types and lines given for them (the goal's line
/// when none is); a type given for a parameter the goal does not declare is reported.
void GoalModelBuilder::typeParameters(GoalModel& model, core::Diagnostics& diags) const {
  for (auto& g : model.goals_) {
    for (const auto& p : g.params) {
      g.param_specs.push_back({p, "", g.where});
    }
  }
  for (const auto& t : param_types_) {
    const auto id = model.find(t.goal);
    if (!id) {
      continue;  // a goal outside the tree, reported already
    }
    GoalSpec& g = model.goals_[*id];
    auto it = std::find_if(g.param_specs.begin(), g.param_specs.end(),
                           [&](const ParamSpec& p) { return p.name == t.param; });
    if (it == g.param_specs.end()) {
      report(diags, t.where,
             "type given for parameter " + quoted(t.param) + ", which goal " + quoted(t.goal) +
                 " does not declare");
      continue;
    }
    it->type = t.type;
    if (!t.where.file.empty() || t.where.line != 0) {
      it->where = t.where;
    }
  }
}

namespace {

std::string nameOf(const GoalModel& m, SpecId s) {
  return quoted(m.goal(s).name);
}

/// The root is neither triggered nor preceded.
void checkRootUnconstrained(const GoalModel& m, core::Diagnostics& diags) {
  for (const auto& t : m.triggers()) {
    if (t.to == m.root()) {
      report(diags, t.where,
             "the root goal " + nameOf(m, t.to) + " may not be " +
                 (t.positive ? "triggered" : "negatively triggered") + " (event " +
                 quoted(t.event) + " of " + nameOf(m, t.from) + ")");
    }
  }
  for (const auto& p : m.precedes()) {
    if (p.to == m.root()) {
      report(diags, p.where,
             "the root goal " + nameOf(m, p.to) + " may not be preceded (by " + nameOf(m, p.from) +
                 ")");
    }
  }
}

/// A trigger is raised inside the subtree of the nearest triggered ancestor of its target.
void checkCrossTreeTriggers(const GoalModel& m, core::Diagnostics& diags) {
  for (const auto& t : m.triggers()) {
    if (!t.positive || t.to == m.root()) {
      continue;
    }
    SpecId scope = m.root();
    for (auto a = m.goal(t.to).parent; a; a = m.goal(*a).parent) {
      if (m.isTriggered(*a)) {
        scope = *a;
        break;
      }
    }
    if (!m.isAncestorOrSelf(scope, t.from)) {
      report(diags, t.where,
             "cross-tree trigger: " + nameOf(m, t.from) + " raises " + quoted(t.event) +
                 " creating " + nameOf(m, t.to) + ", but lies outside the subtree of " +
                 nameOf(m, scope) + ", the nearest triggered ancestor of " + nameOf(m, t.to));
    }
  }
}

/// Precedes: never between a goal and its own ancestor, and no cycle.
void checkPrecedes(const GoalModel& m, core::Diagnostics& diags) {
  const auto& precedes = m.precedes();
  for (const auto& p : precedes) {
    if (p.from != p.to && (m.isAncestorOrSelf(p.from, p.to) || m.isAncestorOrSelf(p.to, p.from))) {
      report(diags, p.where,
             nameOf(m, p.from) + " precedes " + nameOf(m, p.to) +
                 ", but one is an ancestor of the other, so neither could ever finish");
    }
  }
  const std::size_t n = m.size();
  std::vector<std::vector<std::size_t>> out(n);  // precedes edge indices by source
  for (std::size_t e = 0; e < precedes.size(); ++e) {
    out[precedes[e].from].push_back(e);
  }
  std::vector<int> color(n, 0);  // 0 new, 1 on stack, 2 done
  std::vector<SpecId> stack;
  std::function<void(SpecId)> dfs = [&](SpecId u) {
    color[u] = 1;
    stack.push_back(u);
    for (std::size_t e : out[u]) {
      const SpecId v = precedes[e].to;
      if (color[v] == 1) {
        std::string cycle;
        auto it = std::find(stack.begin(), stack.end(), v);
        for (; it != stack.end(); ++it) {
          cycle += m.goal(*it).name + " -> ";
        }
        cycle += m.goal(v).name;
        report(diags, precedes[e].where, "precedes cycle: " + cycle);
      } else if (color[v] == 0) {
        dfs(v);
      }
    }
    stack.pop_back();
    color[u] = 2;
  };
  for (SpecId u = 0; u < n; ++u) {
    if (color[u] == 0) {
      dfs(u);
    }
  }
}

/// Reachability (least fixpoint): a goal can be instantiated when its parent can, and it is
/// untriggered or has a triggerer that can, and every goal preceding it can. Only the topmost
/// unreachable goal of a branch is reported.
void checkReachability(const GoalModel& m, core::Diagnostics& diags) {
  const std::size_t n = m.size();
  std::vector<bool> reach(n, false);
  reach[m.root()] = true;
  auto byTrigger = [&](SpecId s) {
    bool by_trigger = !m.isTriggered(s);
    for (const auto& t : m.triggers()) {
      if (t.positive && t.to == s && reach[t.from]) {
        by_trigger = true;
      }
    }
    return by_trigger;
  };
  bool changed = true;
  while (changed) {
    changed = false;
    for (SpecId s = 1; s < n; ++s) {
      if (reach[s] || !reach[*m.goal(s).parent]) {
        continue;
      }
      const auto& preds = m.predecessors(s);
      const bool preds_ok =
          std::all_of(preds.begin(), preds.end(), [&](SpecId q) { return reach[q]; });
      if (byTrigger(s) && preds_ok) {
        reach[s] = true;
        changed = true;
      }
    }
  }
  for (SpecId s = 1; s < n; ++s) {
    if (reach[s] || !reach[*m.goal(s).parent]) {
      continue;
    }
    std::string why = byTrigger(s) ? "it is preceded by a goal that is never instantiated"
                                   : "every goal that triggers it is unreachable";
    for (SpecId q : m.predecessors(s)) {
      if (!reach[q]) {
        why = "it is preceded by unreachable goal " + nameOf(m, q);
        break;
      }
    }
    report(diags, m.goal(s).where, "goal " + nameOf(m, s) + " is unreachable: " + why);
  }
}

}  // namespace

std::optional<GoalModel> GoalModelBuilder::build(core::Diagnostics& diags) const {
  const std::size_t before = diags.size();
  Resolution r;
  r.model_where = {goals_.empty() ? root_where_.file : goals_.front().where.file, 0};
  indexGoals(r, diags);
  if (goals_.empty()) {
    report(diags, root_where_.file.empty() ? r.model_where : root_where_,
           "the goal model has no goals");
    return std::nullopt;
  }
  resolveParents(r, diags);
  findRoot(r, diags);
  orderFromRoot(r, diags);
  resolveRelations(r, diags);
  if (r.root.empty()) {
    return std::nullopt;
  }
  // Go on with the goals under the root and the relations that resolve, so that the semantic
  // problems are reported together with the structural ones.
  GoalModel model = assemble(r);
  typeParameters(model, diags);
  checkRootUnconstrained(model, diags);
  checkCrossTreeTriggers(model, diags);
  checkPrecedes(model, diags);
  checkReachability(model, diags);
  if (diags.size() != before) {
    return std::nullopt;
  }
  return model;
}

}  // namespace collbing::org
