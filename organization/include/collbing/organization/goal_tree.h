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
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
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

  /// An immutable state of a tree that many replicas read through (copy on write): the
  /// instances, their per-specification lists and counters. Made by freeze(), read by adopt().
  struct Frozen;
  using Snapshot = std::shared_ptr<const Frozen>;

  explicit GoalTree(GoalModel model) : GoalTree(std::move(model), Options{}) {}
  GoalTree(GoalModel model, Options options);

  const GoalModel& model() const { return model_; }
  bool initialized() const { return size() != 0; }

  // --- Shared snapshots (docs/performance.md, "Loading and memory per robot") --------------
  /// An immutable copy of this tree's state. The tree itself is unchanged.
  Snapshot freeze() const;
  /// This tree takes `snapshot`'s state: it reads every instance from the snapshot until it
  /// first changes it, and then from a copy of its own (the snapshot is never written, so no
  /// replica sees another's changes). The snapshot must have been frozen from a tree of the
  /// same goal model and options.
  void adopt(Snapshot snapshot);
  /// Whether the tree's state is exactly `snapshot` (adopted and nothing changed since).
  bool holds(const Snapshot& snapshot) const;
  /// Copies every shared instance into the tree's own storage (the state is unchanged).
  void materialize();
  /// How many instances the tree holds copies of (its own storage): the shared ones it
  /// changed and those it created after adopt().
  std::size_t ownInstances() const { return overlay_.size() + own_.size(); }
  /// Whether `a` and `b` have equal states: the same instances (spec, number, parameters,
  /// parent, children, state) and counters.
  static bool sameState(const GoalTree& a, const GoalTree& b);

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
  /// Throws std::out_of_range for an id the tree does not hold.
  const InstanceGoal& instance(InstanceId id) const;
  /// Every instance, in id order (a copy: O(size) — prefer forEachOfSpec to look for one).
  std::vector<InstanceGoal> instances() const;
  /// Calls f(const InstanceGoal&) for every instance of `spec` ever created, in id order,
  /// without copying; stops when f returns false.
  template <class F>
  void forEachOfSpec(SpecId spec, F&& f) const {
    const auto visit = [&](const std::vector<InstanceId>& ids) {
      for (InstanceId i : ids) {
        if (!f(get(i))) {
          return false;
        }
      }
      return true;
    };
    if (const std::vector<InstanceId>* shared = baseOfSpec(spec);
        shared != nullptr && !visit(*shared)) {
      return;
    }
    if (spec < by_spec_.size()) {
      visit(by_spec_[spec]);
    }
  }
  /// The shared snapshot's instances of `spec`, in id order, or nullptr (no snapshot, or none).
  const std::vector<InstanceId>* baseOfSpec(SpecId spec) const;
  std::size_t size() const { return baseSize() + own_.size(); }
  /// Grows whenever an instance is created or changes state: equal values, equal states.
  std::uint64_t changes() const { return changes_; }
  /// How many instances of `spec` were ever created (whatever their state now).
  std::size_t count(SpecId spec) const;
  bool isLeaf(InstanceId id) const { return model_.goal(instance(id).spec).isLeaf(); }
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

  std::size_t baseSize() const;
  /// The instance `i` as this replica holds it (shared, or its own copy).
  const InstanceGoal& get(InstanceId i) const {
    const std::size_t nb = baseSize();
    if (i >= nb) {
      return own_[i - nb];
    }
    return shared(i);
  }
  const InstanceGoal& shared(InstanceId i) const;
  /// The instance `i`, to change: a shared one is copied into the overlay first.
  InstanceGoal& mut(InstanceId i);
  /// Calls f(id) for the instances of `spec` with ids above `after` (all: after = npos), in id
  /// order; stops when f returns false.
  template <class F>
  void forSpec(SpecId spec, InstanceId after, F&& f) const;

  GoalModel model_;
  Options options_;
  // Storage: ids below baseSize() are the snapshot's (read from base_ unless changed here,
  // then from overlay_), the rest are own_[id - baseSize()].
  Snapshot base_;
  std::unordered_map<InstanceId, InstanceGoal> overlay_;
  std::vector<InstanceGoal> own_;
  // What the running apply() touched: (instance, was an active leaf before), once each.
  bool isActiveLeaf(InstanceId i) const;
  void setState(InstanceId i, GoalState s);
  void track(InstanceId i);              // keeps active_parents_ up to date
  std::set<InstanceId> active_parents_;  // Active non-leaf instances
  bool applying_ = false;
  InstanceId first_new_ = 0;
  std::unordered_set<InstanceId> touched_set_;  // the instances the running apply() touched
  std::vector<std::pair<InstanceId, bool>> touched_;
  // per spec: its instances created after the snapshot, in id order (the snapshot's first)
  std::vector<std::vector<InstanceId>> by_spec_;
  std::vector<int> counters_;  // per spec: last number used
  std::uint64_t changes_ = 0;
};

}  // namespace collbing::org

namespace collbing::org {

struct GoalTree::Frozen {
  std::vector<InstanceGoal> instances;
  std::vector<std::vector<InstanceId>> by_spec;
  std::vector<int> counters;
  std::set<InstanceId> active_parents;
  std::uint64_t changes = 0;
};

}  // namespace collbing::org
