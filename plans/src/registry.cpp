#include "collbing/plans/registry.h"

#include <cassert>

namespace collbing::plans {

void PlanRegistry::add(PlanInfo info) {
  assert(info.make != nullptr && find(info.goal) == nullptr);
  entries_.push_back(std::move(info));
}

const PlanInfo* PlanRegistry::find(std::string_view goal) const {
  for (const auto& e : entries_) {
    if (e.goal == goal) {
      return &e;
    }
  }
  return nullptr;
}

std::unique_ptr<Plan> PlanRegistry::make(std::string_view goal, const PlanEnv& env) const {
  const PlanInfo* info = find(goal);
  if (info == nullptr) {
    return nullptr;
  }
  std::unique_ptr<Plan> plan = info->make(env);
  plan->declared_ = info->params;
  return plan;
}

}  // namespace collbing::plans
