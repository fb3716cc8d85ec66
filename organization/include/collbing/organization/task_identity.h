// Mapping between GMoDS instance goals (with their OMACS role) and DEMiR-CF tasks (seed 2.4).
#pragma once

#include <string>

#include "collbing/core/task.h"
#include "collbing/organization/goal_tree.h"
#include "collbing/organization/role_model.h"

namespace collbing::org {

/// A task's identity, the same on every robot: the specification goal's name followed by its
/// parameters in name order, e.g. "Push-object-A(object=A2,x=3.5,y=7)"; just the name when
/// there are none. Never the robot-local instance number. The characters \ , = ( ) in names
/// and values are escaped with a backslash.
core::TaskId makeTaskId(const std::string& goal, const Params& params);

/// The DEMiR-CF task for an instance goal: id from makeTaskId, kind = goal name, params =
/// instance parameters, role = RoleModel::taskRole (the achieving role with the fewest required
/// capabilities), required = that role's capabilities, inherited ones included (empty when no
/// role achieves the goal).
core::Task makeTask(const GoalTree& tree, InstanceId goal, const RoleModel& roles);

/// The capabilities an agent has: those it possesses with a score above 0.
core::CapabilitySet capabilitySet(const Possesses& scores);

}  // namespace collbing::org
