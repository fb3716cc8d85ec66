// `--allocator central`, the baseline: one omniscient, lossless planner holds the only goal
// tree and gives each free robot the cheapest task it can do, with full knowledge of every
// robot's position and every task's state. Robots still find, fetch and deliver blocks with
// the same plans and sensors; only the allocation differs. It sends no messages.
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "allocator.h"
#include "application.h"
#include "collbing/app/allocators.h"
#include "collbing/organization/goal_tree.h"
#include "collbing/organization/task_identity.h"
#include "robot.h"

namespace collbing::app::detail {

namespace {

class CentralPlanner final : public TeamAllocator {
 public:
  CentralPlanner(const Scenario& scenario, const core::CostFunction& costs);

  std::unique_ptr<Allocator> join(Robot& robot, const core::LogConfig& log,
                                  core::Observer* observer) override;
  /// Assigns tasks to the free robots.
  void beginDecide(core::Turn now) override;
  /// Every member's plan events change the planner's one tree: the robots step on one thread.
  bool independentMembers() const override { return false; }
  /// A robot's plan raised a goal event while executing `task`.
  void raise(const core::TaskId& task, const std::string& event, const core::TaskParams& params);
  /// A robot achieved `task`.
  void achieved(const core::TaskId& task);
  /// A robot could not do `task` (or stopped: failure): it goes back to the pool; `robot` is
  /// not given it again for kRefusalRetryTurns when it was unachievable for that robot.
  void released(const std::string& robot, const core::TaskId& task, bool unachievable);
  /// How many instances of `spec` the planner's tree holds (e.g. Push-object-A: blocks found).
  std::size_t instances(org::SpecId spec) const;
  /// Calls f for every instance of `spec` in the planner's tree, in id order, until it returns
  /// false.
  void forEachInstance(org::SpecId spec,
                       const std::function<bool(const org::InstanceGoal&)>& f) const {
    tree_.forEachOfSpec(spec, f);
  }

 private:
  struct Member {
    Robot* robot;
    core::CapabilitySet capabilities;
  };
  void loadScenario();
  const Scenario& scenario_;
  const core::CostFunction& costs_;
  org::GoalTree tree_;
  std::vector<Member> robots_;  // in id order
  std::map<core::TaskId, org::InstanceId> by_task_;
  std::map<core::TaskId, std::string> assigned_;
  std::map<std::string, Refusals> refused_;  ///< Per robot.
  core::Turn now_ = 0;
};

/// A robot's side: it reports to the planner, which decides for it.
class CentralMember final : public Allocator {
 public:
  CentralMember(CentralPlanner& planner, const Robot& robot) : planner_(planner), robot_(robot) {}
  void decide(core::Vec2, const Inbox&) override {}
  void raised(const core::TaskId& task, const std::string& event,
              const core::TaskParams& params) override {
    planner_.raise(task, event, params);
  }
  void achieved(const core::TaskId& task) override { planner_.achieved(task); }
  void unachievable(const core::TaskId& task) override {
    planner_.released(robot_.name(), task, true);
  }
  void failed(const std::optional<core::Task>& was) override {
    if (was) {
      planner_.released(robot_.name(), was->id, false);
    }
  }
  void recovered() override {}
  std::size_t instances(org::SpecId spec) const override { return planner_.instances(spec); }
  void forEachInstance(org::SpecId spec,
                       const std::function<bool(const org::InstanceGoal&)>& f) const override {
    planner_.forEachInstance(spec, f);
  }

 private:
  CentralPlanner& planner_;
  const Robot& robot_;
};

CentralPlanner::CentralPlanner(const Scenario& scenario, const core::CostFunction& costs)
    : scenario_(scenario), costs_(costs), tree_(scenario.goals, org::GoalTree::Options{true}) {
  tree_.initialize();
  loadScenario();
}

/// The planner knows the scenario: it raises the events of the non-auctioned leaves itself (the
/// application's setupEvents; construction: Load-scenario's, as the seed's LoadScenarioPlan
/// reads them from the environment) instead of every robot running their plans.
void CentralPlanner::loadScenario() {
  const auto events = makeApplication(scenario_.application)->setupEvents(scenario_);
  for (org::InstanceId leaf : tree_.activeLeaves()) {
    const auto& spec = tree_.model().goal(tree_.instance(leaf).spec);
    if (spec.auctioned) {
      continue;
    }
    for (const auto& [event, params] : events) {
      tree_.raise(leaf, event, params);
    }
    tree_.achieve(leaf);
  }
}

std::unique_ptr<Allocator> CentralPlanner::join(Robot& robot, const core::LogConfig&,
                                                core::Observer*) {
  robots_.push_back({&robot, org::capabilitySet(robot.scores())});
  return std::make_unique<CentralMember>(*this, robot);
}

void CentralPlanner::beginDecide(core::Turn now) {
  now_ = now;
  // The open tasks: active leaves nobody executes.
  std::vector<core::Task> open;
  for (org::InstanceId leaf : tree_.activeLeaves()) {
    core::Task t = org::makeTask(tree_, leaf, scenario_.roles);
    by_task_[t.id] = leaf;
    if (assigned_.count(t.id) == 0) {
      open.push_back(std::move(t));
    }
  }
  std::vector<const Member*> free;
  for (const Member& m : robots_) {
    if (!m.robot->failed() && !m.robot->executing()) {
      free.push_back(&m);
    }
  }
  // Greedy: the cheapest (robot, task) pair first, until robots or tasks run out.
  while (!open.empty() && !free.empty()) {
    double best = std::numeric_limits<double>::infinity();
    std::size_t bi = 0, bt = 0;
    for (std::size_t i = 0; i < free.size(); ++i) {
      core::CostContext c;
      const Robot& r = *free[i]->robot;
      c.agent = core::AgentId{r.name()};
      c.location = r.truePosition();
      c.now = now;
      for (std::size_t k = 0; k < open.size(); ++k) {
        if (!free[i]->capabilities.containsAll(open[k].required) ||
            refused_[r.name()].refused(open[k].id, now)) {
          continue;
        }
        const double cost = costs_.getCost(open[k], c);
        if (cost < best) {
          best = cost;
          bi = i;
          bt = k;
        }
      }
    }
    if (best == std::numeric_limits<double>::infinity()) {
      break;
    }
    const core::Task task = open[bt];
    assigned_[task.id] = free[bi]->robot->name();
    free[bi]->robot->start(task, tree_.instance(by_task_.at(task.id)).params);
    open.erase(open.begin() + static_cast<std::ptrdiff_t>(bt));
    free.erase(free.begin() + static_cast<std::ptrdiff_t>(bi));
  }
}

std::size_t CentralPlanner::instances(org::SpecId spec) const {
  return tree_.count(spec);  // every instance of spec ever created, as a walk would count
}

void CentralPlanner::raise(const core::TaskId& task, const std::string& event,
                           const core::TaskParams& params) {
  auto it = by_task_.find(task);
  if (it != by_task_.end()) {
    tree_.raise(it->second, event, params);
  }
}

void CentralPlanner::achieved(const core::TaskId& task) {
  assigned_.erase(task);
  auto it = by_task_.find(task);
  if (it != by_task_.end() && tree_.instance(it->second).state == org::GoalState::kActive) {
    tree_.achieve(it->second);
  }
}

void CentralPlanner::released(const std::string& robot, const core::TaskId& task,
                              bool unachievable) {
  assigned_.erase(task);
  if (unachievable) {
    refused_[robot].add(task, now_);
  }
}

}  // namespace

AllocatorRegistry::Entry centralAllocator() {
  return {"central",
          "an omniscient, lossless central planner assigns every task (the baseline)",
          [](const AllocatorSetup& s) -> std::unique_ptr<TeamAllocator> {
            return std::make_unique<CentralPlanner>(s.scenario, s.costs);
          },
          {},
          /*baseline=*/true};
}

}  // namespace collbing::app::detail
