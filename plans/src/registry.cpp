#include "collbing/plans/registry.h"

#include <cassert>
#include <utility>

namespace collbing::plans {

void PlanRegistry::add(Entry e) {
  assert(e.make != nullptr && find(e.name) == nullptr &&
         "a plan is registered once, with a factory");
  NamedList::add(std::move(e));
}

std::unique_ptr<Plan> PlanRegistry::make(std::string_view goal, const PlanEnv& env) const {
  const Entry* entry = find(goal);
  if (entry == nullptr) {
    return nullptr;
  }
  std::unique_ptr<Plan> plan = entry->make(env);
  plan->declared_ = entry->params;
  return plan;
}

}  // namespace collbing::plans
