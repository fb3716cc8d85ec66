// The factories of the object construction application's plans (plans.cpp), which
// registry.cpp registers under their goals' names.
#pragma once

#include <memory>

#include "collbing/plans/plan.h"

namespace collbing::plans::detail {

/// Load-scenario: raises loadA/B/C(n) once per object of each type.
std::unique_ptr<Plan> makeLoadScenarioPlan(const PlanEnv& env);
/// Find-object-X: wanders the search area until it identifies an unclaimed block of `type`.
std::unique_ptr<Plan> makeFindPlan(const PlanEnv& env, BlockType type);
/// Push-object-X (to `destination`) and Add-object-X (to the building, `gate` true: once the
/// layers below are complete). Reads object (integer), x and y (numbers).
std::unique_ptr<Plan> makeDeliverPlan(const PlanEnv& env, BlockType type,
                                      caps::StructureStatus* PlanCapabilities::*destination,
                                      bool gate);

}  // namespace collbing::plans::detail
