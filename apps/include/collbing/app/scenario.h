// A scenario: the five configuration files of a run (environment, agents, cost functions, goal
// model, role model), loaded, checked against each other, and reported as file:line errors.
// An empty path means the built-in default (the same text as the file in configs/).
#pragma once

#include <optional>
#include <string>

#include "collbing/app/cost_functions.h"
#include "collbing/capabilities/agents_config.h"
#include "collbing/core/diagnostics.h"
#include "collbing/organization/goal_model.h"
#include "collbing/organization/role_model.h"
#include "collbing/physics/environment.h"

namespace collbing::app {

struct ScenarioFiles {
  std::string environment;  ///< configs/CollBingEnvironment.xml
  std::string agents;       ///< configs/CollBing-Agents.xml
  std::string costs;        ///< configs/CollBing-CostFunctions.xml
  std::string goals;        ///< configs/CollBingGoals.xml
  std::string roles;        ///< configs/CollBingRoles.xml
  /// The application (ApplicationRegistry, collbing/app/applications.h) whose built-in files
  /// fill the empty paths and whose plans and cost functions the files are checked against;
  /// empty: the default (construction).
  std::string application;
};

struct Scenario {
  physics::EnvironmentDef environment;
  caps::AgentsConfig agents;
  CostMapping costs;
  org::GoalModel goals;
  org::RoleModel roles;
  /// The application the scenario was loaded for (ScenarioFiles::application, resolved); empty:
  /// the default.
  std::string application;
};

struct ScenarioLoad {
  std::optional<Scenario> scenario;
  core::Diagnostics diagnostics;
};

/// Loads and cross-checks a scenario of files.application (unknown: an error naming the known
/// ones): the agents fit the arena; goal and role models agree;
/// every auctioned leaf goal has a cost function; every leaf goal has a plan and declares the
/// parameters it reads (checkPlanBindings); every mapped goal exists.
/// `seed` overrides the environment's seed (it places random blocks).
ScenarioLoad loadScenario(const ScenarioFiles& files, std::optional<std::uint64_t> seed = {});

/// The construction application's built-in default of a configuration file, by its configs/
/// file name ("CollBing-CostFunctions.xml", "CollBingGoals.xml", "CollBingRoles.xml"); empty
/// when there is none. Generated from apps/src/construction/default_configs.cpp.in.
std::string_view builtinConfig(std::string_view file_name);

}  // namespace collbing::app
