// Each application's capability registry and agent types: what its agents files may name.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "application.h"
#include "collbing/app/scenario.h"

using namespace collbing;
using app::detail::builtinAgentTypes;
using app::detail::makeApplication;
using app::detail::parseAgentsOf;

namespace {

const std::string kBase =
    "Sonar, BlobFinder, CBMovement, CBCommunication, AgentStatus, CBLocation, Clock";

std::vector<std::string> typeNames(const std::vector<caps::AgentType>& types) {
  std::vector<std::string> out;
  for (const auto& t : types) {
    out.push_back(t.name);
  }
  return out;
}

/// An agents file of one robot of type T (movement, location) with `capability` added at line 3.
std::string oneRobotWith(const std::string& capability) {
  return "<agents>\n"
         "  <agent name=\"r1\" type=\"T\" x=\"1\" y=\"1\">\n"
         "    <capability name=\"" +
         capability +
         "\"/></agent>\n"
         "  <agentType name=\"T\" capabilities=\"CBMovement CBLocation\"/>\n"
         "</agents>\n";
}

}  // namespace

TEST_CASE("each application registers the base capabilities followed by its own") {
  CHECK(makeApplication("construction")->capabilities().namesText(", ") ==
        kBase + ", ACProd, BProd, BuildingStatus, ObjectBTowerStatus, ObjectCTowerStatus");
  CHECK(makeApplication("foraging")->capabilities().namesText(", ") ==
        kBase + ", Gripper, HeavyGripper, NestStatus");
  for (const char* name : {"construction", "foraging"}) {
    CAPTURE(name);
    for (const auto& e : makeApplication(name)->capabilities().entries()) {
      CAPTURE(e.name);
      CHECK_FALSE(e.description.empty());
    }
  }
}

TEST_CASE("an application's agent types are those its built-in agents file declares") {
  const auto construction = builtinAgentTypes(*makeApplication("construction"));
  CHECK(typeNames(construction) == std::vector<std::string>{"SearcherAgent", "ACAgent", "BAgent"});
  REQUIRE(construction.size() == 3);
  CHECK(construction[0].capabilities.size() == 10);
  CHECK(construction[1].capabilities.back().name == "ACProd");
  CHECK(construction[2].capabilities.back().name == "BProd");
  const auto foraging = builtinAgentTypes(*makeApplication("foraging"));
  REQUIRE(typeNames(foraging) == std::vector<std::string>{"Collector"});
  CHECK(foraging[0].capabilities.size() == 9);
}

TEST_CASE("an application's capability is accepted only with that application's registry") {
  const auto construction = makeApplication("construction");
  const auto foraging = makeApplication("foraging");
  CHECK(parseAgentsOf(*construction, oneRobotWith("ACProd"), "a.xml").diagnostics.ok());
  CHECK(parseAgentsOf(*foraging, oneRobotWith("Gripper"), "a.xml").diagnostics.ok());
  CHECK(parseAgentsOf(*construction, oneRobotWith("Gripper"), "a.xml").diagnostics.str() ==
        "a.xml:3: <capability>: unknown capability 'Gripper' (known: " + kBase +
            ", ACProd, BProd, BuildingStatus, ObjectBTowerStatus, ObjectCTowerStatus)\n");
  CHECK(parseAgentsOf(*foraging, oneRobotWith("ACProd"), "a.xml").diagnostics.str() ==
        "a.xml:3: <capability>: unknown capability 'ACProd' (known: " + kBase +
            ", Gripper, HeavyGripper, NestStatus)\n");
}

TEST_CASE("an agents file of the seed's types without declarations still loads") {
  const auto load = app::detail::loadAgentsOf(*makeApplication("construction"),
                                              "tests/apps/data/no-ac-prod-agents.xml");
  REQUIRE_MESSAGE(load.agents.has_value(), load.diagnostics.str());
  CHECK(load.agents->types.empty());
  CHECK(load.agents->agents[2].type == "ACAgent");
  CHECK(load.agents->agents[2].capabilities.size() == 11);
  CHECK(load.agents->agents[2].score("ACProd") == 0.0);
}

TEST_CASE("the scenario loader refuses an agents file naming another application's capability") {
  app::ScenarioFiles files;
  files.agents = "tests/apps/data/unknown-capability-agents.xml";
  const auto construction = app::loadScenario(files);
  CHECK_FALSE(construction.scenario.has_value());
  CHECK(construction.diagnostics.mentions(
      "tests/apps/data/unknown-capability-agents.xml:7: <capability>: unknown capability "
      "'Gripper' (known: "));
}
