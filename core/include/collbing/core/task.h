// A DEMiR-CF task: what every robot knows about one unit of work.
#pragma once

#include <map>
#include <string>

#include "collbing/core/types.h"

namespace collbing::core {

/// Task parameters (for goal-model tasks, the instance goal's parameters), name -> value.
/// Ordered, so that two robots with the same parameters build the same TaskId.
using TaskParams = std::map<std::string, std::string>;

struct Task {
  TaskId id;
  /// The kind of task; for goal-model tasks, the specification goal's name. Cost functions are
  /// chosen by kind.
  std::string kind;
  /// Capabilities an agent must have to execute the task.
  CapabilitySet required;
  /// Resource capacity the task needs (seed 2.2.5). 0 means the task needs none.
  double required_capacity = 0.0;
  TaskParams params;
  /// The role that executes the task, when the client uses roles (informational for core).
  std::string role;

  bool operator==(const Task&) const = default;
};

}  // namespace collbing::core
