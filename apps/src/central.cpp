#include "central.h"

#include <limits>

#include "collbing/organization/task_identity.h"
#include "robot.h"

namespace collbing::app::detail {

CentralPlanner::CentralPlanner(const Scenario& scenario, const core::CostFunction& costs)
    : scenario_(scenario), costs_(costs), tree_(scenario.goals, org::GoalTree::Options{true}) {
  tree_.initialize();
  loadScenario();
}

/// The planner knows the scenario: it raises Load-scenario's events itself (the seed's
/// LoadScenarioPlan reads the environment the same way) instead of every robot running it.
void CentralPlanner::loadScenario() {
  for (org::InstanceId leaf : tree_.activeLeaves()) {
    const auto& spec = tree_.model().goal(tree_.instance(leaf).spec);
    if (spec.auctioned) {
      continue;
    }
    for (physics::BlockType t :
         {physics::BlockType::A, physics::BlockType::B, physics::BlockType::C}) {
      const std::string event = std::string("load") + static_cast<char>('A' + static_cast<int>(t));
      for (int n = 1; n <= scenario_.environment.count(t); ++n) {
        tree_.raise(leaf, event, {{"n", std::to_string(n)}});
      }
    }
    tree_.achieve(leaf);
  }
}

void CentralPlanner::assign(const std::vector<Robot*>& robots, core::Turn now) {
  // The open tasks: active leaves nobody executes.
  std::vector<core::Task> open;
  for (org::InstanceId leaf : tree_.activeLeaves()) {
    core::Task t = org::makeTask(tree_, leaf, scenario_.roles);
    by_task_[t.id] = leaf;
    if (assigned_.count(t.id) == 0) {
      open.push_back(std::move(t));
    }
  }
  std::vector<Robot*> free;
  for (Robot* r : robots) {
    if (!r->failed() && !r->executing()) {
      free.push_back(r);
    }
  }
  // Greedy: the cheapest (robot, task) pair first, until robots or tasks run out.
  while (!open.empty() && !free.empty()) {
    double best = std::numeric_limits<double>::infinity();
    std::size_t bi = 0, bt = 0;
    for (std::size_t i = 0; i < free.size(); ++i) {
      core::CostContext c;
      c.agent = core::AgentId{free[i]->name()};
      c.location = free[i]->truePosition();
      c.now = now;
      for (std::size_t k = 0; k < open.size(); ++k) {
        if (!free[i]->framework().capabilities().containsAll(open[k].required) ||
            refused_.count({free[i]->name(), open[k].id}) != 0) {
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
    assigned_[task.id] = free[bi]->name();
    free[bi]->start(task, tree_.instance(by_task_.at(task.id)).params);
    open.erase(open.begin() + static_cast<std::ptrdiff_t>(bt));
    free.erase(free.begin() + static_cast<std::ptrdiff_t>(bi));
  }
}

int CentralPlanner::instances(const std::string& goal) const {
  const auto spec = tree_.model().find(goal);
  int n = 0;
  for (const auto& g : tree_.instances()) {
    n += spec && g.spec == *spec ? 1 : 0;
  }
  return n;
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
    refused_.insert({robot, task});
  }
}

}  // namespace collbing::app::detail
