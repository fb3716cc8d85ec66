// Fuzzes the agents loader (with the construction application's capabilities and types) and
// the start-pose check against the default environment.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "application.h"
#include "collbing/capabilities/agents_config.h"
#include "collbing/capabilities/default_configs.h"
#include "collbing/physics/environment.h"
#include "collbing/app/construction/vocabulary.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto env =
      collbing::physics::parseEnvironment(collbing::caps::defaultEnvironmentXml(), "env.xml",
                                          collbing::construction::environmentVocabulary());
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  static const auto application = collbing::app::detail::makeApplication("construction");
  const auto load = collbing::app::detail::parseAgentsOf(*application, text, "fuzz.xml");
  if (load.agents.has_value() != load.diagnostics.ok()) {
    __builtin_trap();
  }
  if (load.agents && env.environment) {
    (void)collbing::caps::checkAgainstEnvironment(*load.agents, *env.environment, "fuzz.xml");
  }
  return 0;
}
