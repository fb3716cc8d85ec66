// The built-in applications. Each is a folder of apps/src/ whose registration file defines
// `ApplicationRegistry::Entry NAMEApplication()`; adding one is that folder (its files listed
// in apps/CMakeLists.txt) and its line in COLLBING_APPLICATIONS. The first is the default.
#include "collbing/app/applications.h"

#include <cassert>
#include <utility>

#include "application.h"

#define COLLBING_APPLICATIONS(X) X(construction) X(foraging)

namespace collbing::app {

namespace detail {
#define COLLBING_DECLARE(name) ApplicationRegistry::Entry name##Application();
COLLBING_APPLICATIONS(COLLBING_DECLARE)
#undef COLLBING_DECLARE

std::unique_ptr<Application> makeApplication(std::string_view name) {
  const ApplicationRegistry::Entry* e = ApplicationRegistry::builtin().find(name);
  assert(e != nullptr && "the scenario loader checks the application's name");
  return e->make();
}
std::vector<caps::AgentType> builtinAgentTypes(const Application& application) {
  const Application::BuiltinConfig file =
      application.builtinConfig(Application::ConfigFile::kAgents);
  caps::AgentsLoad load = caps::parseAgents(file.text, file.name, application.capabilities());
  assert(load.agents && "an application's built-in agents file loads");
  return load.agents ? std::move(load.agents->types) : std::vector<caps::AgentType>{};
}

caps::AgentsLoad parseAgentsOf(const Application& application, std::string_view xml,
                               std::string_view filename) {
  return caps::parseAgents(xml, filename, application.capabilities(),
                           builtinAgentTypes(application));
}

caps::AgentsLoad loadAgentsOf(const Application& application, const std::string& path) {
  return caps::loadAgents(path, application.capabilities(), builtinAgentTypes(application));
}

}  // namespace detail

const ApplicationRegistry& ApplicationRegistry::builtin() {
  static const ApplicationRegistry r = [] {
    ApplicationRegistry reg;
#define COLLBING_ADD(name) reg.add(detail::name##Application());
    COLLBING_APPLICATIONS(COLLBING_ADD)
#undef COLLBING_ADD
    return reg;
  }();
  return r;
}

}  // namespace collbing::app
