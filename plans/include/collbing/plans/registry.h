// The plan registry: one entry per leaf goal a plan achieves, with the plan's description,
// the parameters it reads and its factory. Each application has its own registry
// (Application::plans(); construction::planRegistry, foraging::planRegistry): adding a plan is
// the plan and its factory plus one registration line there (docs/architecture.md).
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "collbing/plans/parameters.h"
#include "collbing/plans/plan.h"

namespace collbing::plans {

/// A plan factory registered under the name of the goal it achieves.
struct PlanInfo {
  using Factory = std::unique_ptr<Plan> (*)(const PlanEnv&);
  std::string goal;
  std::string description;
  std::vector<ParamDecl> params;  ///< What the plan reads from its task, checked at load.
  Factory make = nullptr;
};

/// Named plan factories; goals are bound to plans by name.
class PlanRegistry {
 public:
  /// REQUIRES (asserted): no plan of that name yet, a factory.
  void add(PlanInfo info);
  /// The entry for `goal`, or null.
  const PlanInfo* find(std::string_view goal) const;
  const std::vector<PlanInfo>& entries() const { return entries_; }
  /// A new plan for `goal` that receives its declared parameters typed when it starts, or
  /// null when no plan achieves `goal`.
  std::unique_ptr<Plan> make(std::string_view goal, const PlanEnv& env) const;

 private:
  std::vector<PlanInfo> entries_;
};

}  // namespace collbing::plans
