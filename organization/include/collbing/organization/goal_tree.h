// GMoDS instance model: the run-time tree of instance goals created from a GoalModel, with the
// six state sets, AND/OR achievement and failure, triggers, negative triggers, precedes,
// promotion and obviation (docs/organization.md, "Instance model").
//
// Every mutating call returns the leaf goals that entered and left the Active set, which is
// the set of goals the organization assigns (and the bridge hands to DEMiR-CF).
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "collbing/organization/goal_model.h"

namespace collbing::org {

/// Index of an instance goal in its GoalTree, in creation order.
using InstanceId = std::size_t;

/// Instance goal parameters, name -> value. Unset parameters are absent.
using Params = std::map<std::string, std::string>;

enum class GoalState {
  kTriggered,  ///< Created but held back by precedence (GMoDS "pending").
  kActive,
  kAchieved,
  kFailed,
  kObviated,  ///< No longer needed: an ancestor was achieved or failed.
  kRemoved,   ///< Removed by a negative trigger.
};

inline constexpr GoalState kAllGoalStates[] = {GoalState::kTriggered, GoalState::kActive,
                                               GoalState::kAchieved,  GoalState::kFailed,
                                               GoalState::kObviated,  GoalState::kRemoved};

std::string_view toString(GoalState state);
/// Achieved, failed, obviated or removed.
constexpr bool isFinal(GoalState s) {
  return s != GoalState::kTriggered && s != GoalState::kActive;
}

struct InstanceGoal {
  InstanceId id = 0;
  SpecId spec = 0;
  int number = 0;  ///< The n of "Spec[n]": a counter per specification goal, from 1.
  Params params;
  std::set<std::string> inherited;  ///< Parameter names whose value came from the parent.
  std::optional<InstanceId> parent;
  std::vector<InstanceId> children;
  GoalState state = GoalState::kActive;
  std::uint64_t params_hash = 0;  ///< paramsHash(params): compared before the parameters.
};

/// A hash of parameters (FNV-1a over names and values): equal parameters, equal hashes.
std::uint64_t paramsHash(const Params& params);

/// What one call changed.
struct TreeChanges {
  std::vector<InstanceId> added;    ///< Leaves that entered Active, ascending.
  std::vector<InstanceId> removed;  ///< Leaves that left Active, ascending.
  std::vector<InstanceId> created;  ///< Instances created by the call, ascending.
  std::string error;                ///< Why the call was refused; empty when it was accepted.
  bool ok() const { return error.empty(); }
};

class GoalTree {
 public:
  struct Options {
    /// When true, a trigger (or create()) that would make a second live instance with the
    /// same specification goal, parent instance and parameters makes none: the existing one
    /// stands for it. Off in pure GMoDS; the ControlComponent turns it on, because a task's
    /// identity across robots is its goal name and parameters.
    bool merge_duplicates = false;
  };

  explicit GoalTree(GoalModel model) : GoalTree(std::move(model), Options{}) {}
  GoalTree(GoalModel model, Options options);

  const GoalModel& model() const { return model_; }
  bool initialized() const { return !instances_.empty(); }

  /// Creates the root instance (with `root_params`) and every untriggered goal below it.
  /// May be called once.
  TreeChanges initialize(const Params& root_params = {});

  /// ACHIEVED event of an Active instance.
  TreeChanges achieve(InstanceId goal);
  /// FAILED event of an Active instance.
  TreeChanges fail(InstanceId goal);
  /// User event `event(params)` raised by an Active instance: creates an instance of every
  /// goal its positive triggers name, and removes the live related instances whose parameters
  /// equal `params` for its negative triggers. The event must be declared on the instance's
  /// goal or one of its ancestors, and the names in `params` must be exactly the parameters
  /// each of its triggers declares. Atomic: a refused event (error set) changes nothing.
  TreeChanges raise(InstanceId goal, const std::string& event, const Params& params);

  /// Achievement learned from outside (another robot): like achieve(), but also accepted for
  /// a Triggered instance; a final instance is left as it is (no error, no change).
  TreeChanges markAchieved(InstanceId goal);
  /// Creates an instance of `spec` with `params` learned from outside (another robot's
  /// message), under the live instance of the parent goal whose parameters all agree with
  /// `params`. Its state follows the trigger rules. With merge_duplicates, when an equal live
  /// instance exists nothing is created (`created` stays empty; find() locates it).
  TreeChanges create(SpecId spec, const Params& params);

  // --- Queries ---------------------------------------------------------------------------
  const InstanceGoal& instance(InstanceId id) const { return instances_.at(id); }
  const std::vector<InstanceGoal>& instances() const { return instances_; }
  std::size_t size() const { return instances_.size(); }
  /// Grows whenever an instance is created or changes state: equal values, equal states.
  std::uint64_t changes() const { return changes_; }
  /// How many instances of `spec` were ever created (whatever their state now).
  std::size_t count(SpecId spec) const {
    return spec < by_spec_.size() ? by_spec_[spec].size() : 0;
  }
  bool isLeaf(InstanceId id) const { return model_.goal(instances_.at(id).spec).isLeaf(); }
  /// "Spec[n]".
  std::string label(InstanceId id) const;
  std::optional<InstanceId> findLabel(std::string_view label) const;
  /// The instance of `spec` with exactly `params`, preferring one that is not removed.
  std::optional<InstanceId> find(SpecId spec, const Params& params) const;
  /// Instances in `state`, ascending.
  std::vector<InstanceId> inState(GoalState state) const;
  /// Labels of the instances in `state`, ascending by id.
  std::vector<std::string> labels(GoalState state) const;
  /// Active leaves, ascending: the goals to assign.
  std::vector<InstanceId> activeLeaves() const;
  /// True when the root instance is final.
  bool finished() const;

  /// GMoDS related(g, S): the instances of `spec` in the scope of `g` (see the notes).
  std::vector<InstanceId> related(InstanceId g, SpecId spec) const;
  /// True when some goal preceding `g`'s goal has a related instance (existing or still
  /// possible through trigDeps) that is not final.
  bool preceded(InstanceId g) const;

 private:
  template <class Op>
  TreeChanges apply(Op&& op);
  InstanceId newInstance(SpecId spec, std::optional<InstanceId> parent, const Params& trigger);
  void formTree(InstanceId x);
  /// The instance under which an event of `g` places a new instance of `s` (its parent
  /// goal's instance on g's path, else the one in scope); an error when there is none or many.
  std::string resolveParent(InstanceId g, SpecId s, InstanceId& parent) const;
  /// Places a new instance of `s` under `q`, unless merge_duplicates finds an equal one.
  void triggerNew(SpecId s, InstanceId q, const Params& p);
  InstanceId place(SpecId s, InstanceId q, const Params& p);
  void finish(InstanceId p, GoalState state);
  void obviateBelow(InstanceId p);
  void removeTree(InstanceId i);
  bool isAncestorOrSelf(InstanceId a, InstanceId x) const;
  bool settledFor(InstanceId j, InstanceId x) const;
  bool closed(InstanceId p) const;
  bool done(bool achieved, InstanceId p) const;
  void descendantsOfSpec(InstanceId x, SpecId spec, std::vector<InstanceId>& out) const;
  bool promote(InstanceId x);
  void settle();

  GoalModel model_;
  Options options_;
  std::vector<InstanceGoal> instances_;
  // What the running apply() touched: (instance, was an active leaf before), once each.
  bool isActiveLeaf(InstanceId i) const;
  void setState(InstanceId i, GoalState s);
  void track(InstanceId i);              // keeps active_parents_ up to date
  std::set<InstanceId> active_parents_;  // Active non-leaf instances
  bool applying_ = false;
  std::uint32_t epoch_ = 0;
  InstanceId first_new_ = 0;
  std::vector<std::uint32_t> touched_mark_;  // per instance: the epoch it was last touched in
  std::vector<std::pair<InstanceId, bool>> touched_;
  std::vector<std::vector<InstanceId>> by_spec_;  // per spec: its instances, in id order
  std::vector<int> counters_;                     // per spec: last number used
  std::uint64_t changes_ = 0;
};

}  // namespace collbing::org
