// The plan registry: one entry per leaf goal a plan achieves, with the plan's description,
// the parameters it reads and its factory. Each application has its own registry
// (Application::plans(); construction::planRegistry, foraging::planRegistry): adding a plan is
// the plan and its factory plus one registration line there (docs/architecture.md). It is a
// base::NamedList, as the capability, cost-function, allocator and application registries are.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "collbing/base/named_list.h"
#include "collbing/plans/parameters.h"
#include "collbing/plans/plan.h"

namespace collbing::plans {

/// One plan: the name of the leaf goal it achieves, what it does, what it reads and how to make
/// it.
struct PlanEntry {
  using Factory = std::unique_ptr<Plan> (*)(const PlanEnv&);
  std::string name;  ///< The goal it achieves.
  std::string description;
  std::vector<ParamDecl> params;  ///< What the plan reads from its task, checked at load.
  Factory make = nullptr;
};

/// Named plan factories; goals are bound to plans by name (checkPlanBindings refuses a leaf goal
/// no entry achieves, naming the entries: namesText()).
class PlanRegistry : public base::NamedList<PlanEntry> {
 public:
  using Entry = PlanEntry;
  using Factory = Entry::Factory;
  /// REQUIRES (asserted): no plan of that name yet, a factory.
  void add(Entry e);
  /// A new plan for `goal` that receives its declared parameters typed when it starts, or
  /// null when no plan achieves `goal`.
  std::unique_ptr<Plan> make(std::string_view goal, const PlanEnv& env) const;
};

}  // namespace collbing::plans
