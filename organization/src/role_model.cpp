#include "collbing/organization/role_model.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

namespace collbing::org {

namespace {
std::string quoted(const std::string& s) {
  return "'" + s + "'";
}
}  // namespace

// --- RoleModel -------------------------------------------------------------------------------

const RoleSpec* RoleModel::role(const std::string& name) const {
  for (const auto& r : roles_) {
    if (r.name == name) {
      return &r;
    }
  }
  return nullptr;
}

const AgentSpec* RoleModel::agent(const std::string& name) const {
  for (const auto& a : agents_) {
    if (a.name == name) {
      return &a;
    }
  }
  return nullptr;
}

std::vector<std::string> RoleModel::requiredCapabilities(const std::string& name) const {
  auto it = required_.find(name);
  return it != required_.end() ? it->second : collectRequired(name);
}

std::vector<std::string> RoleModel::collectRequired(const std::string& name) const {
  std::set<std::string> out;
  std::set<std::string> seen;
  std::function<void(const std::string&)> collect = [&](const std::string& r) {
    const RoleSpec* spec = role(r);
    if (!spec || !seen.insert(r).second) {
      return;
    }
    out.insert(spec->requires_caps.begin(), spec->requires_caps.end());
    for (const auto& p : spec->extends) {
      collect(p);
    }
  };
  collect(name);
  return {out.begin(), out.end()};
}

double RoleModel::achieves(const std::string& r, const std::string& goal) const {
  const RoleSpec* spec = role(r);
  if (!spec) {
    return 0.0;
  }
  auto it = spec->achieves.find(goal);
  return it == spec->achieves.end() ? 0.0 : it->second;
}

std::vector<std::string> RoleModel::rolesAchieving(const std::string& goal) const {
  std::vector<std::string> out;
  for (const auto& r : roles_) {
    if (r.achieves.count(goal)) {
      out.push_back(r.name);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::optional<std::string> RoleModel::taskRole(const std::string& goal) const {
  // Every goal a role achieves has a template; any other goal has no task role.
  const TaskTemplate* t = taskTemplate(goal);
  return t != nullptr ? std::optional<std::string>(t->role) : std::nullopt;
}

const RoleModel::TaskTemplate* RoleModel::taskTemplate(const std::string& goal) const {
  auto it = templates_.find(goal);
  return it == templates_.end() ? nullptr : &it->second;
}

std::optional<std::string> RoleModel::chooseTaskRole(const std::string& goal) const {
  std::optional<std::string> best;
  std::size_t best_n = 0;
  for (const auto& r : rolesAchieving(goal)) {  // ascending names: first wins ties
    const std::size_t n = requiredCapabilities(r).size();
    if (!best || n < best_n) {
      best = r;
      best_n = n;
    }
  }
  return best;
}

Possesses RoleModel::possesses(const std::string& agent_type) const {
  Possesses out;
  std::set<std::string> seen;
  std::function<void(const std::string&)> collect = [&](const std::string& name) {
    const AgentSpec* a = agent(name);
    if (!a || !seen.insert(name).second) {
      return;
    }
    for (const auto& p : a->extends) {
      collect(p);
    }
    for (const auto& [c, s] : a->possesses) {
      out[c] = s;  // own scores override inherited ones
    }
  };
  collect(agent_type);
  return out;
}

// --- RoleModelBuilder ------------------------------------------------------------------------

void RoleModelBuilder::addCapability(std::string name, SourceRef where) {
  capabilities_.emplace_back(std::move(name), std::move(where));
}
void RoleModelBuilder::addRole(std::string name, SourceRef where) {
  roles_.emplace_back(std::move(name), std::move(where));
}
void RoleModelBuilder::addExtends(const std::string& role, std::string parent, SourceRef where) {
  extends_.push_back({role, std::move(parent), 0.0, std::move(where)});
}
void RoleModelBuilder::addRequires(const std::string& role, std::string capability,
                                   SourceRef where) {
  requires_.push_back({role, std::move(capability), 0.0, std::move(where)});
}
void RoleModelBuilder::addAchieves(const std::string& role, std::string goal, double score,
                                   SourceRef where) {
  achieves_.push_back({role, std::move(goal), score, std::move(where)});
}
void RoleModelBuilder::addGoalName(std::string goal, SourceRef where) {
  goal_names_.emplace_back(std::move(goal), std::move(where));
}
void RoleModelBuilder::addAgent(std::string name, SourceRef where) {
  agents_.emplace_back(std::move(name), std::move(where));
}
void RoleModelBuilder::addAgentExtends(const std::string& agent, std::string parent,
                                       SourceRef where) {
  agent_extends_.push_back({agent, std::move(parent), 0.0, std::move(where)});
}
void RoleModelBuilder::addPossesses(const std::string& agent, std::string capability, double score,
                                    SourceRef where) {
  possesses_.push_back({agent, std::move(capability), score, std::move(where)});
}

std::optional<RoleModel> RoleModelBuilder::build(core::Diagnostics& diags) const {
  const std::size_t before = diags.size();
  auto report = [&](const SourceRef& w, std::string msg) { diags.add(w.file, w.line, msg); };

  auto unique = [&](const std::vector<std::pair<std::string, SourceRef>>& items,
                    const std::string& what) {
    std::map<std::string, int> first;
    for (const auto& [name, where] : items) {
      if (name.empty()) {
        report(where, what + " without a name");
        continue;
      }
      auto [it, fresh] = first.emplace(name, where.line);
      if (!fresh) {
        report(where, what + " " + quoted(name) + " is declared twice (first at line " +
                          std::to_string(it->second) + ")");
      }
    }
    return first;
  };
  const auto caps = unique(capabilities_, "capability");
  const auto roles = unique(roles_, "role");
  const auto agents = unique(agents_, "agent");

  auto score_ok = [&](const Ref& r, const std::string& what) {
    if (!(r.score >= 0.0 && r.score <= 1.0)) {
      report(r.where, what + " score " + std::to_string(r.score) + " is outside [0, 1]");
    }
  };
  for (const auto& r : extends_) {
    if (!roles.count(r.target)) {
      report(r.where, "role " + quoted(r.owner) + " extends unknown role " + quoted(r.target));
    }
  }
  for (const auto& r : requires_) {
    if (!caps.count(r.target)) {
      report(r.where,
             "role " + quoted(r.owner) + " requires unknown capability " + quoted(r.target));
    }
  }
  for (const auto& r : achieves_) {
    if (r.target.empty()) {
      report(r.where, "role " + quoted(r.owner) + " achieves a goal without a name");
    }
    score_ok(r, "achieves");
  }
  for (const auto& r : agent_extends_) {
    if (!agents.count(r.target)) {
      report(r.where, "agent " + quoted(r.owner) + " extends unknown agent " + quoted(r.target));
    }
  }
  for (const auto& r : possesses_) {
    if (!caps.count(r.target)) {
      report(r.where,
             "agent " + quoted(r.owner) + " possesses unknown capability " + quoted(r.target));
    }
    score_ok(r, "possesses");
  }
  // Inheritance cycles.
  auto cycles = [&](const std::vector<Ref>& edges, const std::string& what) {
    std::map<std::string, std::vector<const Ref*>> out;
    for (const auto& e : edges) {
      out[e.owner].push_back(&e);
    }
    std::map<std::string, int> color;
    std::function<void(const std::string&)> dfs = [&](const std::string& u) {
      color[u] = 1;
      for (const Ref* e : out[u]) {
        if (color[e->target] == 1) {
          report(e->where, what + " inheritance cycle through " + quoted(e->owner) + " and " +
                               quoted(e->target));
        } else if (color[e->target] == 0) {
          dfs(e->target);
        }
      }
      color[u] = 2;
    };
    for (const auto& [u, v] : out) {
      if (color[u] == 0) {
        dfs(u);
      }
    }
  };
  cycles(extends_, "role");
  cycles(agent_extends_, "agent");
  if (diags.size() != before) {
    return std::nullopt;
  }

  RoleModel model;
  model.name_ = name_;
  for (const auto& [c, w] : capabilities_) {
    model.capabilities_.push_back(c);
  }
  std::sort(model.capabilities_.begin(), model.capabilities_.end());
  model.capabilities_.erase(std::unique(model.capabilities_.begin(), model.capabilities_.end()),
                            model.capabilities_.end());
  std::set<std::string> goal_set;
  for (const auto& [name, where] : roles_) {
    RoleSpec r;
    r.name = name;
    r.where = where;
    for (const auto& e : extends_) {
      if (e.owner == name) {
        r.extends.push_back(e.target);
      }
    }
    for (const auto& e : requires_) {
      if (e.owner == name && std::find(r.requires_caps.begin(), r.requires_caps.end(), e.target) ==
                                 r.requires_caps.end()) {
        r.requires_caps.push_back(e.target);
      }
    }
    for (const auto& e : achieves_) {
      if (e.owner == name) {
        r.achieves[e.target] = e.score;
        goal_set.insert(e.target);
      }
    }
    model.roles_.push_back(std::move(r));
  }
  for (const auto& [name, where] : agents_) {
    AgentSpec a;
    a.name = name;
    a.where = where;
    for (const auto& e : agent_extends_) {
      if (e.owner == name) {
        a.extends.push_back(e.target);
      }
    }
    for (const auto& e : possesses_) {
      if (e.owner == name) {
        a.possesses[e.target] = e.score;
      }
    }
    model.agents_.push_back(std::move(a));
  }
  for (const auto& [g, w] : goal_names_) {
    goal_set.insert(g);
  }
  model.goals_.assign(goal_set.begin(), goal_set.end());
  for (const auto& r : model.roles_) {
    model.required_[r.name] = model.collectRequired(r.name);
  }
  for (const auto& g : model.goals_) {
    if (const auto role = model.chooseTaskRole(g)) {
      RoleModel::TaskTemplate t;
      t.role = *role;
      for (const auto& cap : model.required_[*role]) {
        t.required.insert(core::makeCapability(cap));
      }
      model.templates_.emplace(g, std::move(t));
    }
  }
  return model;
}

// --- OMACS functions -------------------------------------------------------------------------

double rcf(const Possesses& agent, const std::vector<std::string>& required, RcfKind kind) {
  if (required.empty()) {
    return 1.0;
  }
  double product = 1.0;
  double sum = 0.0;
  for (const auto& c : required) {
    auto it = agent.find(c);
    const double s = it == agent.end() ? 0.0 : it->second;
    if (s <= 0.0) {
      return 0.0;
    }
    product *= s;
    sum += s;
  }
  const double n = static_cast<double>(required.size());
  if (kind == RcfKind::kArithmeticMean) {
    return sum / n;
  }
  return required.size() < 2 ? product : std::pow(product, 1.0 / n);
}

void Organization::setAgent(const std::string& agent, Possesses scores) {
  agents_[agent] = std::move(scores);
}

void Organization::removeAgent(const std::string& agent) {
  agents_.erase(agent);
}

const Possesses* Organization::agent(const std::string& agent) const {
  auto it = agents_.find(agent);
  return it == agents_.end() ? nullptr : &it->second;
}

std::vector<std::string> Organization::agents() const {
  std::vector<std::string> out;
  for (const auto& [name, scores] : agents_) {
    out.push_back(name);
  }
  return out;
}

double Organization::capable(const std::string& agent, const std::string& role) const {
  const Possesses* a = this->agent(agent);
  if (!a || !roles_.role(role)) {
    return 0.0;
  }
  return rcf(*a, roles_.requiredCapabilities(role), kind_);
}

double Organization::potential(const std::string& agent, const std::string& role,
                               const std::string& goal) const {
  return roles_.achieves(role, goal) * capable(agent, role);
}

bool Organization::eligible(const std::string& agent, const std::string& goal) const {
  return bestRole(agent, goal).has_value();
}

std::optional<std::string> Organization::bestRole(const std::string& agent,
                                                  const std::string& goal) const {
  std::optional<std::string> best;
  double best_p = 0.0;
  for (const auto& r : roles_.rolesAchieving(goal)) {
    const double p = potential(agent, r, goal);
    if (p > best_p) {
      best = r;
      best_p = p;
    }
  }
  return best;
}

void checkModels(const GoalModel& goals, const RoleModel& roles, core::Diagnostics& diags) {
  for (SpecId leaf : goals.leaves()) {
    const auto& g = goals.goal(leaf);
    if (roles.rolesAchieving(g.name).empty()) {
      diags.add(g.where.file, g.where.line,
                "leaf goal " + quoted(g.name) + " is achieved by no role of role model " +
                    quoted(roles.name()));
    }
  }
  for (const auto& r : roles.roles()) {
    for (const auto& [goal, score] : r.achieves) {
      auto id = goals.find(goal);
      if (!id) {
        diags.add(r.where.file, r.where.line,
                  "role " + quoted(r.name) + " achieves " + quoted(goal) +
                      ", which is not a goal of goal model " + quoted(goals.name()));
      } else if (!goals.goal(*id).isLeaf()) {
        diags.add(
            r.where.file, r.where.line,
            "role " + quoted(r.name) + " achieves " + quoted(goal) + ", which is not a leaf goal");
      }
    }
  }
}

}  // namespace collbing::org
