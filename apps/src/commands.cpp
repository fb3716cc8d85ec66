#include "commands.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>

#include "application.h"
#include "collbing/app/allocators.h"
#include "collbing/app/applications.h"
#include "collbing/capabilities/agents_config.h"
#include "collbing/organization/model_io.h"
#include "collbing/organization/render.h"
#include "collbing/physics/environment.h"
#include "collbing/plans/registry.h"

namespace collbing::app {

namespace {

/// The root element's name, or empty.
std::string rootName(std::string_view text) {
  std::size_t i = 0;
  while (true) {
    i = text.find('<', i);
    if (i == std::string_view::npos || i + 1 >= text.size()) {
      return {};
    }
    const char c = text[i + 1];
    if (c != '?' && c != '!') {
      break;
    }
    i += 2;
  }
  std::size_t j = i + 1;
  while (j < text.size() && text[j] != ' ' && text[j] != '>' && text[j] != '/' && text[j] != '\n' &&
         text[j] != '\t' && text[j] != '\r') {
    ++j;
  }
  return std::string(text.substr(i + 1, j - i - 1));
}

}  // namespace

int validateCommand(const ScenarioFiles& files, const std::vector<std::string>& paths, bool list) {
  if (list) {
    std::cout << "Applications (--app):\n";
    for (const auto& a : ApplicationRegistry::builtin().entries()) {
      const bool first = &a == &ApplicationRegistry::builtin().entries().front();
      std::cout << "  " << a.name << (first ? " (default)" : "") << ": " << a.description << "\n";
    }
    const auto application = detail::makeApplication(files.application);
    std::cout << "Plans (one per leaf goal, with the goal parameters they read):\n";
    for (const auto& p : application->plans().entries()) {
      std::cout << "  " << p.name << "(" << plans::describe(p.params) << "): " << p.description
                << "\n";
    }
    std::cout << "Cost functions:\n";
    for (const auto& c : application->costFunctions().entries()) {
      std::cout << "  " << c.name << ": " << c.description << "\n";
    }
    const std::string app_name = files.application.empty()
                                     ? ApplicationRegistry::builtin().entries().front().name
                                     : files.application;
    std::cout << "Capabilities of " << app_name << " (agents file <agentType>, <capability>):\n";
    for (const auto& c : application->capabilities().entries()) {
      std::cout << "  " << c.name << ": " << c.description << "\n";
    }
    std::cout << "Agent types of " << app_name << " (its built-in agents file):\n";
    for (const auto& t : detail::builtinAgentTypes(*application)) {
      std::cout << "  " << t.name << ":";
      for (const auto& c : t.capabilities) {
        std::cout << ' ' << c.name;
      }
      std::cout << "\n";
    }
    std::cout << "Allocators (--allocator, <allocators>):\n";
    for (const auto& a : AllocatorRegistry::builtin().entries()) {
      std::cout << "  " << a.name << ": " << a.description << "\n";
      for (const auto& s : a.settings) {
        char value[32];
        std::snprintf(value, sizeof value, "%g", s.default_value);
        std::cout << "    " << s.name << " (agents file <allocator name=\"" << a.name
                  << "\">, default " << value << "): " << s.description << "\n";
      }
    }
    if (paths.empty()) {
      return 0;
    }
  }
  core::Diagnostics d;
  if (paths.empty()) {
    auto load = loadScenario(files);
    if (!load.scenario) {
      std::cerr << load.diagnostics.str();
      return 2;
    }
    const auto& s = *load.scenario;
    std::cout << "scenario OK: " << s.agents.agents.size() << " agents, "
              << s.environment.blocks.size() << " blocks, goal model '" << s.goals.name() << "' ("
              << s.goals.size() << " goals), role model '" << s.roles.name() << "' ("
              << s.roles.roles().size() << " roles), " << s.costs.by_goal.size()
              << " goals with cost functions\n";
    return 0;
  }
  std::vector<std::filesystem::path> models;
  for (const auto& path : paths) {
    const auto text = org::readTextFile(path, d);
    if (!text) {
      continue;
    }
    const std::string root = rootName(*text);
    if (root == "environment") {
      auto env = physics::parseEnvironment(
          *text, path, detail::makeApplication(files.application)->environmentVocabulary());
      d.append(env.diagnostics);
      if (env.environment) {
        std::cout << path << ": environment '" << env.environment->name
                  << "': " << env.environment->blocks.size() << " blocks, arena "
                  << env.environment->arena_width << " x " << env.environment->arena_height
                  << " m\n";
      }
    } else if (root == "agents") {
      auto agents = detail::parseAgentsOf(*detail::makeApplication(files.application), *text, path);
      d.append(agents.diagnostics);
      if (agents.agents) {
        std::cout << path << ": " << agents.agents->agents.size() << " agents\n";
      }
    } else if (root == "cost-functions") {
      auto costs = parseCostMapping(*text, path, CostFunctionRegistry::builtin());
      d.append(costs.diagnostics);
      if (costs.mapping) {
        std::cout << path << ": cost functions for " << costs.mapping->by_goal.size() << " goals\n";
      }
    } else if (org::detectFormat(*text) != org::ModelFormat::kUnknown) {
      models.push_back(path);
    } else {
      d.add(path, 1,
            "unknown kind of file (root element <" + root +
                ">; expected environment, agents, cost-functions, goalModel, roleModel, "
                "GoalDiagram or RoleDiagram)");
    }
  }
  if (!models.empty()) {
    for (const auto& s : org::validateModelFiles(models, d)) {
      std::cout << s.str() << "\n";
    }
  }
  if (!d.ok()) {
    std::cerr << d.str();
    return 2;
  }
  return 0;
}

int treeCommand(const std::string& path, bool dot, const std::string& application) {
  core::Diagnostics d;
  const auto builtin =
      detail::makeApplication(application)->builtinConfig(detail::Application::ConfigFile::kGoals);
  auto model = path.empty() ? org::parseGoalModel(builtin.text, builtin.name, d)
                            : org::loadGoalModel(path, d);
  if (!model) {
    std::cerr << d.str();
    return 2;
  }
  std::cout << (dot ? org::specTreeDot(*model) : org::specTreeText(*model));
  return 0;
}

}  // namespace collbing::app
