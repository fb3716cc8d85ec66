#include <doctest/doctest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "../physics/construction_env.h"
#include "collbing/capabilities/agents_config.h"
#include "collbing/capabilities/default_configs.h"
#include "seed_registry.h"

namespace {

std::string readFile(const char* path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("the compiled-in default environment equals the shipped file") {
  const std::string file = readFile("configs/CollBingEnvironment.xml");
  REQUIRE_FALSE(file.empty());
  CHECK(collbing::caps::defaultEnvironmentXml() == file);
  CHECK(collbing::physics::parseEnvironment(collbing::caps::defaultEnvironmentXml(), "default")
            .diagnostics.ok());
}

TEST_CASE("the compiled-in default agents equal the shipped file") {
  const std::string file = readFile("configs/CollBing-Agents.xml");
  REQUIRE_FALSE(file.empty());
  CHECK(collbing::caps::defaultAgentsXml() == file);
  CHECK(collbing::caps::parseAgents(collbing::caps::defaultAgentsXml(), "default",
                                    collbing::caps::testing::seedRegistry())
            .diagnostics.ok());
}
