#include "collbing/app/scenario.h"

#include "collbing/app/allocators.h"
#include "collbing/app/plan_binding.h"
#include "collbing/capabilities/default_configs.h"
#include "collbing/organization/model_io.h"
#include "collbing/plans/registry.h"

namespace collbing::app {

namespace {

std::string builtinName(std::string_view file) {
  return "<built-in " + std::string(file) + ">";
}

}  // namespace

ScenarioLoad loadScenario(const ScenarioFiles& files, std::optional<std::uint64_t> seed) {
  ScenarioLoad out;
  core::Diagnostics& d = out.diagnostics;

  auto env = files.environment.empty()
                 ? physics::parseEnvironment(caps::defaultEnvironmentXml(),
                                             builtinName("CollBingEnvironment.xml"), seed)
                 : physics::loadEnvironment(files.environment, seed);
  d.append(env.diagnostics);
  const std::string agents_name =
      files.agents.empty() ? builtinName("CollBing-Agents.xml") : files.agents;
  auto agents = files.agents.empty() ? caps::parseAgents(caps::defaultAgentsXml(), agents_name)
                                     : caps::loadAgents(files.agents);
  d.append(agents.diagnostics);
  const std::string costs_name =
      files.costs.empty() ? builtinName("CollBing-CostFunctions.xml") : files.costs;
  auto costs = files.costs.empty() ? parseCostMapping(builtinConfig("CollBing-CostFunctions.xml"),
                                                      costs_name, CostFunctionRegistry::builtin())
                                   : loadCostMapping(files.costs, CostFunctionRegistry::builtin());
  d.append(costs.diagnostics);
  const std::string goals_name =
      files.goals.empty() ? builtinName("CollBingGoals.xml") : files.goals;
  auto goals = files.goals.empty()
                   ? org::parseGoalModel(builtinConfig("CollBingGoals.xml"), goals_name, d)
                   : org::loadGoalModel(files.goals, d);
  auto roles = files.roles.empty() ? org::parseRoleModel(builtinConfig("CollBingRoles.xml"),
                                                         builtinName("CollBingRoles.xml"), d)
                                   : org::loadRoleModel(files.roles, d);

  if (env.environment && agents.agents) {
    d.append(caps::checkAgainstEnvironment(*agents.agents, *env.environment, agents_name));
  }
  if (agents.agents) {
    d.append(AllocatorRegistry::builtin().check(*agents.agents, agents_name));
  }
  if (goals && roles) {
    org::checkModels(*goals, *roles, d);
  }
  if (goals && costs.mapping) {
    for (const auto& [goal, line] : costs.mapping->line_of_goal) {
      if (!goals->find(goal)) {
        d.add(costs_name, line, "goal '" + goal + "' is not in the goal model " + goals_name);
      }
    }
    for (const auto leaf : goals->leaves()) {
      const auto& spec = goals->goal(leaf);
      if (spec.auctioned && costs.mapping->by_goal.count(spec.name) == 0) {
        d.add(goals_name, spec.where.line,
              "goal '" + spec.name + "' is auctioned but " + costs_name +
                  " gives it no cost function");
      }
    }
  }
  if (goals) {
    checkPlanBindings(*goals, plans::PlanRegistry::builtin(), d);
  }
  if (d.ok()) {
    out.scenario = Scenario{std::move(*env.environment), std::move(*agents.agents),
                            std::move(*costs.mapping), std::move(*goals), std::move(*roles)};
  }
  return out;
}

}  // namespace collbing::app
