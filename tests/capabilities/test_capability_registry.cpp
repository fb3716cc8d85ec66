#include <doctest/doctest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "collbing/capabilities/registry.h"
#include "seed_registry.h"
#include "test_world_fixture.h"

using namespace collbing;
using namespace collbing::caps;
using collbing::caps::testing::seedRegistry;
using collbing::caps::testing::seedTypes;

namespace {

/// A movement at half the robots' top speed: the capability a test registers.
class HalfSpeedMovement final : public Movement {
 public:
  explicit HalfSpeedMovement(std::unique_ptr<Movement> inner) : inner_(std::move(inner)) {}
  void setVelocity(Vec2 velocity) override { inner_->setVelocity(velocity); }
  double moveToward(Vec2 target, double speed) override {
    return inner_->moveToward(target, std::min(speed, maxSpeed()));
  }
  void stop() override { inner_->stop(); }
  double maxSpeed() const override { return inner_->maxSpeed() / 2.0; }

 private:
  std::unique_ptr<Movement> inner_;
};

CapabilityRegistry withHalfSpeedMovement() {
  CapabilityRegistry reg = CapabilityRegistry::base();
  reg.add({"HalfSpeedMovement", "movement at half the top speed",
           [](const CapabilitySite& s, RobotCapabilities& c) {
             c.movement = std::make_unique<HalfSpeedMovement>(makeMovement(s.world, s.robot));
           }});
  return reg;
}

}  // namespace

TEST_CASE("the base registry lists its seven capabilities, each with a description") {
  const CapabilityRegistry& base = CapabilityRegistry::base();
  CHECK(base.names() == std::vector<std::string>{"Sonar", "BlobFinder", "CBMovement",
                                                 "CBCommunication", "AgentStatus", "CBLocation",
                                                 "Clock"});
  for (const CapabilityEntry& e : base.entries()) {
    INFO(e.name);
    CHECK_FALSE(e.description.empty());
    CHECK(static_cast<bool>(e.make) == (e.name != "CBCommunication"));
  }
  CHECK(base.zoneStatusCount() == 0);
}

TEST_CASE("an application's registry is the base one followed by its own, in order") {
  const CapabilityRegistry& r = seedRegistry();
  CHECK(r.namesText(", ") ==
        "Sonar, BlobFinder, CBMovement, CBCommunication, AgentStatus, CBLocation, Clock, ACProd, "
        "BProd, BuildingStatus, ObjectBTowerStatus, ObjectCTowerStatus");
  CHECK(r.zoneStatusCount() == 3);
  CHECK(r.find("BProd")->description == "holds B");
  CHECK(CapabilityRegistry::base().find("ACProd") == nullptr);
}

TEST_CASE("an agents file naming an unregistered capability is refused at its line") {
  const std::string xml =
      "<agents>\n"
      "  <agentType name=\"Scout\" capabilities=\"Sonar Laser\"/>\n"
      "  <agent name=\"s1\" type=\"Scout\" x=\"1\" y=\"1\">\n"
      "    <capability name=\"Jetpack\"/></agent>\n"
      "</agents>\n";
  const AgentsLoad load = parseAgents(xml, "a.xml", CapabilityRegistry::base());
  CHECK_FALSE(load.agents.has_value());
  const std::string known =
      " (known: Sonar, BlobFinder, CBMovement, CBCommunication, AgentStatus, CBLocation, Clock)";
  CHECK(load.diagnostics.str() ==
        "a.xml:2: <agentType>: unknown capability 'Laser'" + known + "\n" +
            "a.xml:3: <agent>: unknown agent type 'Scout' (known: none)\n" +
            "a.xml:4: <capability>: unknown capability 'Jetpack'" + known + "\n");
}

TEST_CASE("a capability is accepted only with a registry that has it") {
  const std::string xml =
      "<agents>\n"
      "  <agentType name=\"Pusher\" capabilities=\"CBMovement ACProd\"/>\n"
      "  <agent name=\"p1\" type=\"Pusher\" x=\"1\" y=\"1\"/>\n"
      "</agents>\n";
  const AgentsLoad base = parseAgents(xml, "a.xml", CapabilityRegistry::base());
  CHECK_FALSE(base.agents.has_value());
  CHECK(base.diagnostics.mentions("a.xml:2: <agentType>: unknown capability 'ACProd'"));
  const AgentsLoad seed = parseAgents(xml, "a.xml", seedRegistry());
  REQUIRE_MESSAGE(seed.agents.has_value(), seed.diagnostics.str());
  CHECK(seed.agents->agents[0].has("ACProd"));
}

TEST_CASE("an agent type is a named list of capabilities declared in the agents file") {
  const std::string xml =
      "<agents>\n"
      "  <agent name=\"c1\" type=\"Carrier\" x=\"1\" y=\"1\">\n"
      "    <capability name=\"Sonar\" score=\"0.5\"/><capability name=\"Clock\"/></agent>\n"
      "  <agentType name=\"Carrier\" capabilities=\"CBMovement, Sonar BProd\"/>\n"
      "  <agent name=\"s1\" type=\"SearcherAgent\" x=\"2\" y=\"1\"/>\n"
      "</agents>\n";
  const AgentsLoad load = parseAgents(xml, "a.xml", seedRegistry(), seedTypes());
  REQUIRE_MESSAGE(load.agents.has_value(), load.diagnostics.str());
  const AgentsConfig& c = *load.agents;
  REQUIRE(c.types.size() == 1);
  CHECK(c.types[0] ==
        AgentType{"Carrier", {{"CBMovement", 1.0}, {"Sonar", 1.0}, {"BProd", 1.0}}, 4});
  CHECK(c.agents[0].type == "Carrier");
  CHECK(c.agents[0].capabilities ==
        std::vector<CapabilityScore>{
            {"CBMovement", 1.0}, {"Sonar", 0.5}, {"BProd", 1.0}, {"Clock", 1.0}});
  // A type the file does not declare is the default one.
  CHECK(c.agents[1].type == "SearcherAgent");
  CHECK(c.agents[1].capabilities.size() == 10);
}

TEST_CASE("a type the file declares replaces the default one of that name") {
  const std::string xml =
      "<agents>\n"
      "  <agentType name=\"ACAgent\" capabilities=\"CBMovement ACProd\"/>\n"
      "  <agent name=\"a1\" type=\"ACAgent\" x=\"1\" y=\"1\"/>\n"
      "</agents>\n";
  const AgentsLoad load = parseAgents(xml, "a.xml", seedRegistry(), seedTypes());
  REQUIRE_MESSAGE(load.agents.has_value(), load.diagnostics.str());
  CHECK(load.agents->agents[0].capabilities ==
        std::vector<CapabilityScore>{{"CBMovement", 1.0}, {"ACProd", 1.0}});
}

TEST_CASE("an agent type declared twice, without capabilities or listing one twice is refused") {
  const std::string xml =
      "<agents>\n"
      "  <agentType name=\"T\" capabilities=\"Sonar\"/>\n"
      "  <agentType name=\"T\" capabilities=\"Clock\"/>\n"
      "  <agentType name=\"U\"/>\n"
      "  <agentType name=\"V\" capabilities=\"Sonar Clock Sonar\"/>\n"
      "  <agent name=\"t1\" type=\"T\" x=\"1\" y=\"1\"/>\n"
      "</agents>\n";
  const AgentsLoad load = parseAgents(xml, "a.xml", CapabilityRegistry::base());
  CHECK_FALSE(load.agents.has_value());
  CHECK(load.diagnostics.str() ==
        "a.xml:3: <agentType>: agent type 'T' declared twice (first at line 2)\n"
        "a.xml:4: <agentType>: missing attribute 'capabilities'\n"
        "a.xml:5: <agentType>: capability 'Sonar' listed twice\n");
}

TEST_CASE("a capability registered in a test is built for one robot and drives it") {
  const CapabilityRegistry registry = withHalfSpeedMovement();
  const std::string xml =
      "<agents>\n"
      "  <agentType name=\"Walker\" capabilities=\"CBLocation HalfSpeedMovement\"/>\n"
      "  <agent name=\"w1\" type=\"Walker\" x=\"1\" y=\"1\"/>\n"
      "</agents>\n";
  const AgentsLoad load = parseAgents(xml, "a.xml", registry);
  REQUIRE_MESSAGE(load.agents.has_value(), load.diagnostics.str());
  const AgentDef& def = load.agents->agents[0];

  physics::World world(testing::smallEnvironment());
  const RobotId robot = world.addRobot(def.position, def.heading);
  RobotCapabilities c = makeRobotCapabilities(world, robot, def, load.agents->sensors, 1, registry);
  REQUIRE(c.movement != nullptr);
  REQUIRE(c.location != nullptr);
  CHECK(c.sonar == nullptr);
  CHECK(c.prod == nullptr);
  CHECK(c.zones.empty());
  CHECK(c.movement->maxSpeed() == 0.5);
  c.movement->moveToward({8.0, 1.0}, 5.0);
  world.step();
  // Half of the 1 m/s top speed for one 0.1 s turn.
  CHECK(c.location->position().x == doctest::Approx(1.05).epsilon(0.01));
}

TEST_CASE("a robot's prods make one prod and its zone statuses fill their slots") {
  const std::string xml =
      "<agents>\n"
      "  <agent name=\"x1\" type=\"SearcherAgent\" x=\"1\" y=\"1\">\n"
      "    <capability name=\"BProd\"/><capability name=\"ACProd\"/></agent>\n"
      "  <agentType name=\"Watcher\" capabilities=\"ObjectCTowerStatus\"/>\n"
      "  <agent name=\"w1\" type=\"Watcher\" x=\"2\" y=\"1\"/>\n"
      "</agents>\n";
  const AgentsLoad load = testing::parseSeedAgents(xml, "a.xml");
  REQUIRE_MESSAGE(load.agents.has_value(), load.diagnostics.str());
  physics::World world(testing::smallEnvironment());
  const auto build = [&](const AgentDef& def) {
    return makeRobotCapabilities(world, world.addRobot(def.position), def, load.agents->sensors, 1,
                                 seedRegistry());
  };
  const RobotCapabilities x = build(load.agents->agents[0]);
  REQUIRE(x.prod != nullptr);
  using construction::BlockType;
  CHECK(x.prod_kinds == std::vector<ObjectKind>{BlockType::A, BlockType::C, BlockType::B});
  CHECK(x.prod->allows(BlockType::B));
  CHECK(x.prod->allows(BlockType::C));
  REQUIRE(x.zones.size() == 3);
  CHECK(x.zones[0]->name() == "BuildingStatus");
  CHECK(x.zones[2]->name() == "ObjectCTowerStatus");
  const RobotCapabilities w = build(load.agents->agents[1]);
  REQUIRE(w.zones.size() == 3);
  CHECK(w.zones[0] == nullptr);
  CHECK(w.zones[1] == nullptr);
  REQUIRE(w.zones[2] != nullptr);
  CHECK(w.zones[2]->geometry().cell_count == 1);
  CHECK(w.movement == nullptr);
  CHECK(w.prod == nullptr);
}

TEST_CASE("more than 1000 agent types are refused at the first one too many") {
  std::string xml = "<agents>\n";
  for (int i = 0; i < 1001; ++i) {
    xml += "<agentType name=\"t" + std::to_string(i) + "\" capabilities=\"Clock\"/>\n";
  }
  xml += "<agent name=\"a\" type=\"t0\" x=\"1\" y=\"1\"/>\n</agents>\n";
  const AgentsLoad load = parseAgents(xml, "many.xml", CapabilityRegistry::base());
  CHECK_FALSE(load.agents.has_value());
  CHECK(load.diagnostics.str() == "many.xml:1002: <agentType>: more than 1000 agent types\n");
}
