// Binding goals to plans: every leaf goal is achieved by the plan registered under its name,
// which reads the goal's parameters. checkPlanBindings refuses, at load, a goal model whose
// leaf goals cannot feed their plans.
#pragma once

#include "collbing/core/diagnostics.h"
#include "collbing/organization/goal_model.h"
#include "collbing/plans/registry.h"

namespace collbing::app {

/// Reports, as "file:line: ..." at the goal's or the parameter's declaration:
///  - a leaf goal no plan of `plans` achieves;
///  - a parameter its plan requires that the goal does not declare;
///  - a goal parameter whose declared type (<parameter type="...">) cannot feed the plan's
///    (plans::feeds: the same type, an integer for a number, anything for text). A parameter
///    declared without a type is text that the plan converts when it starts.
void checkPlanBindings(const org::GoalModel& goals, const plans::PlanRegistry& plans,
                       core::Diagnostics& diags);

}  // namespace collbing::app
