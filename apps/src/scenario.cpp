#include "collbing/app/scenario.h"

#include "application.h"
#include "collbing/app/allocators.h"
#include "collbing/app/plan_binding.h"
#include "collbing/organization/model_io.h"
#include "collbing/plans/registry.h"

namespace collbing::app {

ScenarioLoad loadScenario(const ScenarioFiles& files, std::optional<std::uint64_t> seed) {
  ScenarioLoad out;
  core::Diagnostics& d = out.diagnostics;
  const ApplicationRegistry::Entry* entry = ApplicationRegistry::builtin().find(files.application);
  if (entry == nullptr) {
    d.add("--app", 0,
          "unknown application '" + files.application +
              "' (known: " + ApplicationRegistry::builtin().namesText(", ") + ")");
    return out;
  }
  const auto application = entry->make();
  using File = detail::Application::ConfigFile;
  const auto builtin = [&](File f) { return application->builtinConfig(f); };

  auto env =
      files.environment.empty()
          ? physics::parseEnvironment(builtin(File::kEnvironment).text,
                                      builtin(File::kEnvironment).name,
                                      application->environmentVocabulary(), seed)
          : physics::loadEnvironment(files.environment, application->environmentVocabulary(), seed);
  d.append(env.diagnostics);
  const std::string agents_name = files.agents.empty() ? builtin(File::kAgents).name : files.agents;
  auto agents = files.agents.empty()
                    ? detail::parseAgentsOf(*application, builtin(File::kAgents).text, agents_name)
                    : detail::loadAgentsOf(*application, files.agents);
  d.append(agents.diagnostics);
  const std::string costs_name = files.costs.empty() ? builtin(File::kCosts).name : files.costs;
  auto costs = files.costs.empty() ? parseCostMapping(builtin(File::kCosts).text, costs_name,
                                                      application->costFunctions())
                                   : loadCostMapping(files.costs, application->costFunctions());
  d.append(costs.diagnostics);
  const std::string goals_name = files.goals.empty() ? builtin(File::kGoals).name : files.goals;
  auto goals = files.goals.empty() ? org::parseGoalModel(builtin(File::kGoals).text, goals_name, d)
                                   : org::loadGoalModel(files.goals, d);
  auto roles = files.roles.empty()
                   ? org::parseRoleModel(builtin(File::kRoles).text, builtin(File::kRoles).name, d)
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
    checkPlanBindings(*goals, application->plans(), d);
  }
  if (d.ok()) {
    out.scenario =
        Scenario{std::move(*env.environment), std::move(*agents.agents), std::move(*costs.mapping),
                 std::move(*goals),           std::move(*roles),         entry->name};
  }
  return out;
}

}  // namespace collbing::app
