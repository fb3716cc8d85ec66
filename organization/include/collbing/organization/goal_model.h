// GMoDS specification model: the design-time goal tree with AND/OR decomposition, goal
// parameters, positive and negative triggers and precedes relations (docs/organization.md).
// A GoalModel is built with GoalModelBuilder, which resolves names and validates the model;
// once built it is immutable and every query is deterministic.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "collbing/core/diagnostics.h"

namespace collbing::org {

/// Index of a specification goal in its GoalModel (0 is the root of a built model).
using SpecId = std::size_t;

/// Where something was declared: file and 1-based line (0 when unknown).
struct SourceRef {
  std::string file;
  int line = 0;
};

/// How a non-leaf goal is achieved from its children.
enum class Decomposition {
  kAnd,  ///< Conjunctive: achieved when every child is achieved (or removed).
  kOr,   ///< Disjunctive: achieved when some child is achieved.
};

/// A trigger (positive: creates instances) or negative trigger (removes instances).
struct TriggerSpec {
  std::string event;
  SpecId from = 0;  ///< The goal on which the event is declared (its descendants may raise it).
  SpecId to = 0;    ///< The goal whose instances are created or removed.
  bool positive = true;
  std::vector<std::string> params;  ///< The event's parameter names (the new instance's values).
  SourceRef where;
};

/// `from` precedes `to`: no related instance of `to` becomes active while an instance of
/// `from` (or a goal that could still trigger one) is not final.
struct PrecedesSpec {
  SpecId from = 0;
  SpecId to = 0;
  SourceRef where;
};

/// A goal parameter as declared: its name, the type its declaration gives (`<parameter
/// type="...">`; empty when none; the organization does not interpret it, the application's
/// plans do) and where it is declared (the goal's line when the format gives none).
struct ParamSpec {
  std::string name;
  std::string type;
  SourceRef where;
};

struct GoalSpec {
  std::string name;
  Decomposition decomposition = Decomposition::kAnd;
  /// False for goals every agent executes itself (DEMiRCF::addTask), e.g. Load-scenario.
  bool auctioned = true;
  double preference = 1.0;
  std::vector<std::string> params;
  std::vector<ParamSpec> param_specs;  ///< `params` with their types and lines, in order.
  std::optional<SpecId> parent;
  std::vector<SpecId> children;
  SourceRef where;
  bool isLeaf() const { return children.empty(); }
  /// The declaration of parameter `name`, or null.
  const ParamSpec* param(const std::string& name) const;
};

/// An immutable, validated GMoDS specification tree.
class GoalModel {
 public:
  const std::string& name() const { return name_; }
  SpecId root() const { return 0; }
  std::size_t size() const { return goals_.size(); }
  const GoalSpec& goal(SpecId id) const { return goals_.at(id); }
  const std::vector<GoalSpec>& goals() const { return goals_; }
  const std::vector<TriggerSpec>& triggers() const { return triggers_; }
  const std::vector<PrecedesSpec>& precedes() const { return precedes_; }
  /// The goal called `name`, if any.
  std::optional<SpecId> find(const std::string& name) const;

  /// True when `anc` is `id` or one of its ancestors.
  bool isAncestorOrSelf(SpecId anc, SpecId id) const;
  /// The closest common ancestor (or self) of two goals.
  SpecId commonAncestor(SpecId a, SpecId b) const;
  /// True when some positive trigger creates instances of `id`.
  bool isTriggered(SpecId id) const { return triggered_.at(id); }
  /// Positive or negative triggers for event `event` raised by an instance of `raiser`
  /// (declared on `raiser` or one of its ancestors), in declaration order.
  std::vector<const TriggerSpec*> triggersFor(SpecId raiser, const std::string& event,
                                              bool positive) const;
  /// True when `event` is declared on `raiser` or one of its ancestors.
  bool declaresEvent(SpecId raiser, const std::string& event) const;
  /// Goals that precede `id`, ascending.
  const std::vector<SpecId>& predecessors(SpecId id) const { return preceded_by_.at(id); }
  /// GMoDS trigDeps(id): goals whose instances could still, directly or transitively, create
  /// new instances of `id` (empty for goals that are not positively triggered). Ascending.
  const std::vector<SpecId>& trigDeps(SpecId id) const { return trig_deps_.at(id); }
  /// The leaves, ascending.
  std::vector<SpecId> leaves() const;
  std::size_t positiveTriggerCount() const;
  std::size_t negativeTriggerCount() const;

 private:
  friend class GoalModelBuilder;
  void computeDerived();

  std::string name_;
  std::vector<GoalSpec> goals_;
  std::vector<TriggerSpec> triggers_;
  std::vector<PrecedesSpec> precedes_;
  std::vector<bool> triggered_;
  std::vector<std::vector<SpecId>> preceded_by_;
  std::vector<std::vector<SpecId>> trig_deps_;
};

/// Collects a goal model by names (any order, forward references allowed), then resolves and
/// validates it. Used by both XML loaders and by tests.
class GoalModelBuilder {
 public:
  explicit GoalModelBuilder(std::string model_name = {}) : name_(std::move(model_name)) {}

  /// Declares a goal. `parent` is empty for a top-level goal.
  void addGoal(std::string name, std::string parent, Decomposition decomposition,
               std::vector<std::string> params = {}, SourceRef where = {}, bool auctioned = true,
               double preference = 1.0);
  /// Adds `child` under `parent` (for formats that list children on the parent, like
  /// agentTool's `<and>`); an explicit parent given to addGoal takes part in the same checks.
  void addChild(std::string parent, std::string child, SourceRef where = {});
  void setDecomposition(const std::string& goal, Decomposition decomposition);
  /// Gives parameter `param` of `goal` (declared with addGoal) a type and a source line.
  void setParameterType(const std::string& goal, const std::string& param, std::string type,
                        SourceRef where = {});
  void addTrigger(std::string from, std::string event, std::string to,
                  std::vector<std::string> params = {}, SourceRef where = {});
  void addNegativeTrigger(std::string from, std::string event, std::string to,
                          std::vector<std::string> params = {}, SourceRef where = {});
  void addPrecedes(std::string from, std::string to, SourceRef where = {});
  /// Names the root; when unset the root is the unique goal without a parent.
  void setRoot(std::string name, SourceRef where = {});

  /// Resolves every name and runs the GMoDS validity checks: unique names, one root, root
  /// neither triggered nor preceded, one parent per goal, no dangling reference, every goal
  /// reachable, no cross-tree trigger, no precedes cycle and no precedes between a goal and its
  /// own ancestor. Every problem goes to `diags` as "file:line: ...". Returns the model only
  /// when there is none.
  std::optional<GoalModel> build(core::Diagnostics& diags) const;

 private:
  struct Goal {
    std::string name;
    Decomposition decomposition;
    std::vector<std::string> params;
    SourceRef where;
    bool auctioned;
    double preference;
  };
  struct Edge {
    std::string parent, child;
    SourceRef where;
  };
  struct Trig {
    std::string from, event, to;
    std::vector<std::string> params;
    bool positive;
    SourceRef where;
  };
  struct Prec {
    std::string from, to;
    SourceRef where;
  };
  struct ParamType {
    std::string goal, param, type;
    SourceRef where;
  };
  /// What the passes of build() hand on to one another (goal_model.cpp).
  struct Resolution;
  // The passes of build(), in order; each reports its problems to `diags`.
  void indexGoals(Resolution& r, core::Diagnostics& diags) const;
  void resolveParents(Resolution& r, core::Diagnostics& diags) const;
  void findRoot(Resolution& r, core::Diagnostics& diags) const;
  void orderFromRoot(Resolution& r, core::Diagnostics& diags) const;
  void resolveRelations(const Resolution& r, core::Diagnostics& diags) const;
  GoalModel assemble(const Resolution& r) const;
  void typeParameters(GoalModel& model, core::Diagnostics& diags) const;
  std::string name_;
  std::vector<Goal> goals_;
  std::vector<Edge> edges_;
  std::vector<std::pair<std::string, Decomposition>> decompositions_;
  std::vector<Trig> triggers_;
  std::vector<Prec> precedes_;
  std::vector<ParamType> param_types_;
  std::string root_;
  SourceRef root_where_;
};

}  // namespace collbing::org
