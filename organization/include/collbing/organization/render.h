// A way to look at goal models: the specification tree and an instance tree's current states,
// as indented text and as Graphviz DOT; and a role model as text.
#pragma once

#include <string>

#include "collbing/organization/goal_model.h"
#include "collbing/organization/goal_tree.h"
#include "collbing/organization/role_model.h"

namespace collbing::org {

/// The specification tree, one goal a line, indented two spaces a level, with decomposition,
/// parameters, non-auctioned flag, triggers and precedes.
std::string specTreeText(const GoalModel& model);
/// The specification tree as a Graphviz digraph: solid edges for decomposition, dashed for
/// triggers (labelled with the event), dotted for precedes.
std::string specTreeDot(const GoalModel& model);
/// The instance tree, one instance a line: "Spec[n](params) State".
std::string instanceTreeText(const GoalTree& tree);
/// The instance tree as a Graphviz digraph, nodes coloured by state.
std::string instanceTreeDot(const GoalTree& tree);
/// Roles (with inherited requirements and achieved goals), capabilities and agent types.
std::string roleModelText(const RoleModel& model);

}  // namespace collbing::org
