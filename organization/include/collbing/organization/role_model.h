// OMACS: capabilities, roles (requires capabilities, achieves goals, inherits requirements
// from the roles it extends), agent types with possesses scores, and the capable (rcf) and
// potential functions (docs/organization.md, "Role model").
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "collbing/core/diagnostics.h"
#include "collbing/core/types.h"
#include "collbing/organization/goal_model.h"

namespace collbing::org {

/// An agent's capability scores, capability name -> possesses score in [0, 1]. A capability
/// that is absent scores 0.
using Possesses = std::map<std::string, double>;

struct RoleSpec {
  std::string name;
  std::vector<std::string> extends;        ///< Roles whose requirements this role inherits.
  std::vector<std::string> requires_caps;  ///< Its own required capabilities.
  std::map<std::string, double> achieves;  ///< Goal name -> achieves score in [0, 1].
  SourceRef where;
};

/// A kind of agent (e.g. the seed's ACAgent) and the capabilities it possesses.
struct AgentSpec {
  std::string name;
  std::vector<std::string> extends;  ///< Agent types whose capabilities this one has too.
  Possesses possesses;               ///< Its own scores (overriding inherited ones).
  SourceRef where;
};

/// An immutable, validated role model.
class RoleModel {
 public:
  const std::string& name() const { return name_; }
  /// Every declared capability, ascending.
  const std::vector<std::string>& capabilities() const { return capabilities_; }
  /// Roles in declaration order.
  const std::vector<RoleSpec>& roles() const { return roles_; }
  const RoleSpec* role(const std::string& name) const;
  /// Agent types in declaration order.
  const std::vector<AgentSpec>& agents() const { return agents_; }
  const AgentSpec* agent(const std::string& name) const;
  /// Goal names the model refers to (achieves targets and agentTool goal stubs), ascending.
  const std::vector<std::string>& goals() const { return goals_; }

  /// requires(role), inherited requirements included, ascending.
  std::vector<std::string> requiredCapabilities(const std::string& role) const;
  /// achieves(role, goal): the score, 0 when the role does not achieve the goal. Roles do not
  /// inherit achieves from the roles they extend.
  double achieves(const std::string& role, const std::string& goal) const;
  /// Roles that achieve `goal`, ascending by name.
  std::vector<std::string> rolesAchieving(const std::string& goal) const;
  /// The role a task for `goal` is given: the achieving role with the fewest required
  /// capabilities (ties: the smaller name). Empty when no role achieves the goal.
  std::optional<std::string> taskRole(const std::string& goal) const;
  /// An agent type's scores, inherited ones included.
  Possesses possesses(const std::string& agent_type) const;

  /// What a task for `goal` gets: its taskRole and that role's required capabilities
  /// (inherited ones included) as DEMiR-CF capabilities. Null when no role achieves the goal.
  struct TaskTemplate {
    std::string role;
    core::CapabilitySet required;
  };
  const TaskTemplate* taskTemplate(const std::string& goal) const;

 private:
  friend class RoleModelBuilder;
  std::vector<std::string> collectRequired(const std::string& role) const;
  std::optional<std::string> chooseTaskRole(const std::string& goal) const;
  std::string name_;
  std::vector<std::string> capabilities_;
  std::vector<RoleSpec> roles_;
  std::vector<AgentSpec> agents_;
  std::vector<std::string> goals_;
  // Computed once by the builder (every robot's replica makes a task per instance goal).
  std::map<std::string, std::vector<std::string>> required_;  ///< Role -> requires.
  /// Goal -> its task's role and capabilities, for every goal some role achieves.
  std::map<std::string, TaskTemplate> templates_;
};

/// Collects a role model by names (any order), then resolves and validates it.
class RoleModelBuilder {
 public:
  explicit RoleModelBuilder(std::string model_name = {}) : name_(std::move(model_name)) {}
  void addCapability(std::string name, SourceRef where = {});
  void addRole(std::string name, SourceRef where = {});
  void addExtends(const std::string& role, std::string parent, SourceRef where = {});
  void addRequires(const std::string& role, std::string capability, SourceRef where = {});
  void addAchieves(const std::string& role, std::string goal, double score = 1.0,
                   SourceRef where = {});
  /// A goal the model mentions without any role achieving it (agentTool goal stubs).
  void addGoalName(std::string goal, SourceRef where = {});
  void addAgent(std::string name, SourceRef where = {});
  void addAgentExtends(const std::string& agent, std::string parent, SourceRef where = {});
  void addPossesses(const std::string& agent, std::string capability, double score = 1.0,
                    SourceRef where = {});

  /// Checks: unique names, known capabilities, roles and agent types, no inheritance cycle,
  /// scores in [0, 1]. Every problem goes to `diags`; the model is returned only when clean.
  std::optional<RoleModel> build(core::Diagnostics& diags) const;

 private:
  struct Ref {
    std::string owner, target;
    double score;
    SourceRef where;
  };
  std::string name_;
  std::vector<std::pair<std::string, SourceRef>> capabilities_, roles_, agents_, goal_names_;
  std::vector<Ref> extends_, requires_, achieves_, agent_extends_, possesses_;
};

/// The role capability function variants. Both give 0 when a required capability is missing
/// (or scores 0) and 1 for a role that requires nothing.
enum class RcfKind {
  kGeometricMean,   ///< (product of scores)^(1/n), as in KSU's last OMACS code. The default.
  kArithmeticMean,  ///< Mean of the scores, as in the OMACS paper.
};

/// rcf over the given required capabilities.
double rcf(const Possesses& agent, const std::vector<std::string>& required,
           RcfKind kind = RcfKind::kGeometricMean);

/// One robot's OMACS view: the role model plus the agents it knows.
class Organization {
 public:
  explicit Organization(RoleModel roles, RcfKind kind = RcfKind::kGeometricMean)
      : roles_(std::move(roles)), kind_(kind) {}
  const RoleModel& roleModel() const { return roles_; }
  RcfKind rcfKind() const { return kind_; }

  /// Adds or replaces an agent and its possesses scores.
  void setAgent(const std::string& agent, Possesses scores);
  void removeAgent(const std::string& agent);
  const Possesses* agent(const std::string& agent) const;
  /// Agent names, ascending.
  std::vector<std::string> agents() const;

  /// capable(a, r) = rcf(a, r); 0 for an unknown agent or role.
  double capable(const std::string& agent, const std::string& role) const;
  /// potential(a, r, g) = achieves(r, g) * capable(a, r).
  double potential(const std::string& agent, const std::string& role,
                   const std::string& goal) const;
  /// An agent is eligible for a goal when it is capable of some role that achieves it.
  bool eligible(const std::string& agent, const std::string& goal) const;
  /// The achieving role with the highest potential for this agent (ties: smaller name).
  std::optional<std::string> bestRole(const std::string& agent, const std::string& goal) const;

 private:
  RoleModel roles_;
  RcfKind kind_;
  std::map<std::string, Possesses> agents_;
};

/// Cross-checks a goal model against a role model: every leaf goal is achieved by some role,
/// and every goal a role achieves is a leaf of the goal model. Problems go to `diags`, at the
/// role model's lines.
void checkModels(const GoalModel& goals, const RoleModel& roles, core::Diagnostics& diags);

}  // namespace collbing::org
