#include "collbing/organization/task_identity.h"

namespace collbing::org {

namespace {
void appendEscaped(std::string& out, const std::string& s) {
  for (char c : s) {
    if (c == '\\' || c == ',' || c == '=' || c == '(' || c == ')') {
      out += '\\';
    }
    out += c;
  }
}
}  // namespace

core::TaskId makeTaskId(const std::string& goal, const Params& params) {
  std::string id;
  appendEscaped(id, goal);
  if (!params.empty()) {
    id += '(';
    bool first = true;
    for (const auto& [k, v] : params) {  // std::map: name order
      if (!first) {
        id += ',';
      }
      first = false;
      appendEscaped(id, k);
      id += '=';
      appendEscaped(id, v);
    }
    id += ')';
  }
  return core::TaskId{id};
}

core::Task makeTask(const GoalTree& tree, InstanceId goal, const RoleModel& roles) {
  const auto& inst = tree.instance(goal);
  const auto& spec = tree.model().goal(inst.spec);
  core::Task task;
  task.id = makeTaskId(spec.name, inst.params);
  task.kind = spec.name;
  task.params = inst.params;
  if (const RoleModel::TaskTemplate* t = roles.taskTemplate(spec.name)) {
    task.role = t->role;
    task.required = t->required;
  }
  return task;
}

core::CapabilitySet capabilitySet(const Possesses& scores) {
  core::CapabilitySet out;
  for (const auto& [name, score] : scores) {
    if (score > 0.0) {
      out.insert(core::makeCapability(name));
    }
  }
  return out;
}

}  // namespace collbing::org
