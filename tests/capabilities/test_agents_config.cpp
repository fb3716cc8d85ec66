#include <doctest/doctest.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "../physics/construction_env.h"
#include "collbing/capabilities/agents_config.h"
#include "collbing/configio/numbers.h"
#include "collbing/physics/geometry.h"
#include "seed_registry.h"

using namespace collbing;
using namespace collbing::caps;
using collbing::caps::testing::seedRegistry;
using collbing::caps::testing::seedTypes;

namespace {

std::string join(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) {
    out += l;
    out += '\n';
  }
  return out;
}

/// Line 2 is the timing element, lines 3 and 4 are agents.
std::string agentsFile(
    const std::string& timing = R"(<timing auctionTimeout="25" commsTimeout="10"/>)",
    const std::string& agent3 = R"(<agent name="s1" type="SearcherAgent" x="1" y="1"/>)",
    const std::string& agent4 =
        R"(<agent name="ac1" type="ACAgent" x="2" y="1"><capability name="Sonar" score="0.5"/></agent>)") {
  return join({"<agents>", "  " + timing, "  " + agent3, "  " + agent4, "</agents>"});
}

}  // namespace

TEST_CASE("the shipped agents file loads without diagnostics") {
  const AgentsLoad load = loadAgents("configs/CollBing-Agents.xml", seedRegistry());
  INFO(load.diagnostics.str());
  REQUIRE(load.agents.has_value());
  const AgentsConfig& c = *load.agents;
  REQUIRE(c.agents.size() == 6);
  const char* names[] = {"searcher1", "searcher2", "ac1", "ac2", "b1", "b2"};
  const char* types[] = {"SearcherAgent", "SearcherAgent", "ACAgent",
                         "ACAgent",       "BAgent",        "BAgent"};
  for (int i = 0; i < 6; ++i) {
    CHECK(c.agents[i].name == names[i]);
    CHECK(c.agents[i].type == types[i]);
  }
  CHECK(c.timing.auction_timeout == 25);
  CHECK(c.timing.bid_timeout == 10);
  CHECK(c.timing.confirm_timeout == 5);
  CHECK(c.timing.achieved_task_cycle == 15);
  CHECK(c.timing.exec_msg_cycle == 5);
  CHECK(c.timing.comms_timeout == 10);
  CHECK(c.agents[2].has("ACProd"));
  CHECK_FALSE(c.agents[2].has("BProd"));
  CHECK(c.agents[4].has("BProd"));
  CHECK_FALSE(c.agents[0].has("ACProd"));
  CHECK(c.agents[0].capabilities.size() == 10);
  REQUIRE(c.types.size() == 3);
  CHECK(c.types[1].name == "ACAgent");
  CHECK(c.types[1].capabilities.size() == 11);
  CHECK(c.types[1].capabilities.back().name == "ACProd");

  const auto env = physics::loadEnvironment("configs/CollBingEnvironment.xml");
  REQUIRE(env.environment.has_value());
  const core::Diagnostics fit =
      checkAgainstEnvironment(c, *env.environment, "configs/CollBing-Agents.xml");
  INFO(fit.str());
  CHECK(fit.ok());
}

TEST_CASE("agent types give default capabilities and capability elements override scores") {
  const AgentsLoad load = testing::parseSeedAgents(agentsFile(), "a.xml");
  INFO(load.diagnostics.str());
  REQUIRE(load.agents.has_value());
  const AgentDef& ac = load.agents->agents[1];
  CHECK(ac.capabilities.size() == 11);
  CHECK(ac.score("Sonar") == 0.5);
  CHECK(ac.score("Clock") == 1.0);
  CHECK(ac.score("ACProd") == 1.0);
  CHECK(ac.line == 4);
  CHECK(load.agents->timing.bid_timeout == 10);  // seed default when absent
}

TEST_CASE("a capability can be added to an agent type") {
  const AgentsLoad load = testing::parseSeedAgents(
      agentsFile(
          R"(<timing/>)",
          R"(<agent name="s1" type="SearcherAgent" x="1" y="1"><capability name="BProd" score="0.25"/></agent>)"),
      "a.xml");
  REQUIRE(load.agents.has_value());
  CHECK(load.agents->agents[0].score("BProd") == 0.25);
}

TEST_CASE("a missing agent attribute is reported at the agent's line") {
  const AgentsLoad load = testing::parseSeedAgents(
      agentsFile(R"(<timing/>)", R"(<agent name="s1" type="SearcherAgent" x="1"/>)"), "a.xml");
  CHECK_FALSE(load.agents.has_value());
  CHECK(load.diagnostics.size() == 1);
  CHECK(load.diagnostics.mentions("a.xml:3: <agent>: missing attribute 'y'"));
}

TEST_CASE("a bad number in the agents file is reported") {
  const AgentsLoad load = testing::parseSeedAgents(
      agentsFile(R"(<timing bidTimeout="ten"/>)",
                 R"(<agent name="s1" type="SearcherAgent" x="1" y="inf"/>)"),
      "a.xml");
  CHECK_FALSE(load.agents.has_value());
  CHECK(load.diagnostics.mentions("a.xml:2: <timing>: attribute 'bidTimeout' = \"ten\" is not an"));
  CHECK(load.diagnostics.mentions("a.xml:3: <agent>: attribute 'y' = \"inf\" is not a finite"));
}

TEST_CASE("an unknown agent type or capability is reported") {
  const AgentsLoad load = testing::parseSeedAgents(
      agentsFile(
          R"(<timing/>)", R"(<agent name="s1" type="FlyingAgent" x="1" y="1"/>)",
          R"(<agent name="s2" type="BAgent" x="2" y="1"><capability name="Laser"/></agent>)"),
      "a.xml");
  CHECK_FALSE(load.agents.has_value());
  CHECK(
      load.diagnostics.mentions("a.xml:3: <agent>: unknown agent type 'FlyingAgent' (known: "
                                "SearcherAgent, ACAgent, BAgent)"));
  CHECK(load.diagnostics.mentions(
      "a.xml:4: <capability>: unknown capability 'Laser' (known: Sonar, BlobFinder, CBMovement, "
      "CBCommunication, AgentStatus, CBLocation, Clock, ACProd, BProd, BuildingStatus, "
      "ObjectBTowerStatus, ObjectCTowerStatus)"));
}

TEST_CASE("a capability score outside 0 to 1 is reported") {
  const AgentsLoad load = testing::parseSeedAgents(
      agentsFile(
          R"(<timing/>)",
          R"(<agent name="s1" type="SearcherAgent" x="1" y="1"><capability name="Sonar" score="1.5"/></agent>)"),
      "a.xml");
  CHECK_FALSE(load.agents.has_value());
  CHECK(load.diagnostics.mentions(
      "a.xml:3: <capability>: attribute 'score' = 1.5 must be in [0, 1]"));
}

TEST_CASE("duplicate agent names are reported") {
  const AgentsLoad load = testing::parseSeedAgents(
      agentsFile(R"(<timing/>)", R"(<agent name="x" type="SearcherAgent" x="1" y="1"/>)",
                 R"(<agent name="x" type="BAgent" x="2" y="1"/>)"),
      "a.xml");
  CHECK_FALSE(load.agents.has_value());
  CHECK(load.diagnostics.mentions(
      "a.xml:4: <agent>: duplicate agent name 'x' (first used at line 3)"));
}

TEST_CASE("a timing constraint violation is reported at the timing line") {
  const AgentsLoad load = testing::parseSeedAgents(
      agentsFile(R"(<timing execMsgCycle="5" commsTimeout="5"/>)"), "a.xml");
  CHECK_FALSE(load.agents.has_value());
  REQUIRE(load.diagnostics.size() == 1);
  CHECK(load.diagnostics.items()[0].line == 2);
  CHECK(load.diagnostics.mentions("a.xml:2: <timing>:"));
  CHECK(load.diagnostics.mentions("commsTimeout"));
}

TEST_CASE("a non-positive timing value is reported") {
  const AgentsLoad load =
      testing::parseSeedAgents(agentsFile(R"(<timing confirmTimeout="-1"/>)"), "a.xml");
  CHECK(load.diagnostics.mentions(
      "a.xml:2: <timing>: attribute 'confirmTimeout' = -1 must be in [1,"));
}

TEST_CASE("the achieved relay is the seed's one message per task unless the file says batched") {
  const AgentsLoad seed = testing::parseSeedAgents(agentsFile(R"(<timing/>)"), "a.xml");
  REQUIRE_MESSAGE(seed.agents.has_value(), seed.diagnostics.str());
  CHECK(seed.agents->timing.achieved_relay == core::AchievedRelay::kEach);
  const AgentsLoad each =
      testing::parseSeedAgents(agentsFile(R"(<timing achievedRelay="each"/>)"), "a.xml");
  REQUIRE_MESSAGE(each.agents.has_value(), each.diagnostics.str());
  CHECK(each.agents->timing.achieved_relay == core::AchievedRelay::kEach);
  const AgentsLoad batched =
      testing::parseSeedAgents(agentsFile(R"(<timing achievedRelay="batched"/>)"), "a.xml");
  REQUIRE_MESSAGE(batched.agents.has_value(), batched.diagnostics.str());
  CHECK(batched.agents->timing.achieved_relay == core::AchievedRelay::kBatched);
}

TEST_CASE("an unknown achieved relay is reported at the timing line with the known ones") {
  const AgentsLoad load = testing::parseSeedAgents(
      agentsFile(R"(<timing achievedRelay="Batched" bidTimeout="ten"/>)"), "a.xml");
  CHECK_FALSE(load.agents.has_value());
  REQUIRE(load.diagnostics.size() == 2);
  CHECK(load.diagnostics.mentions(
      "a.xml:2: <timing>: attribute 'achievedRelay' = \"Batched\" is not a relay (known: each, "
      "batched)"));
  CHECK(load.diagnostics.mentions("a.xml:2: <timing>: attribute 'bidTimeout' = \"ten\""));
}

TEST_CASE("malformed agents XML is reported with its line") {
  const AgentsLoad load =
      testing::parseSeedAgents("<agents>\n  <agent name=\"a\" type=\"BAgent\n</agents>\n", "a.xml");
  CHECK_FALSE(load.agents.has_value());
  REQUIRE(load.diagnostics.size() == 1);
  CHECK(load.diagnostics.mentions("a.xml:"));
  CHECK(load.diagnostics.mentions("malformed XML"));
  CHECK(load.diagnostics.items()[0].line >= 2);
}

TEST_CASE("a missing agents file is a diagnostic") {
  const AgentsLoad load = loadAgents("no/such/agents.xml", seedRegistry());
  CHECK_FALSE(load.agents.has_value());
  CHECK(load.diagnostics.mentions("no/such/agents.xml: cannot open"));
}

TEST_CASE("robots starting outside the arena or on a block are reported") {
  const AgentsLoad load = testing::parseSeedAgents(
      agentsFile(R"(<timing/>)", R"(<agent name="s1" type="SearcherAgent" x="0.1" y="1"/>)",
                 R"(<agent name="s2" type="BAgent" x="3.1" y="6"/>)"),
      "a.xml");
  REQUIRE(load.agents.has_value());
  const auto env = physics::loadEnvironment("configs/CollBingEnvironment.xml");
  REQUIRE(env.environment.has_value());
  const core::Diagnostics d = checkAgainstEnvironment(*load.agents, *env.environment, "a.xml");
  CHECK(d.mentions("a.xml:3: <agent>: 's1' starts outside the arena"));
  CHECK(d.mentions("a.xml:4: <agent>: 's2' starts on a block A at (3, 6)"));
}

TEST_CASE(
    "the start-pose check of a crowded team reports exactly the overlaps a check of every pair "
    "finds") {
  auto env = physics::loadEnvironment("configs/CollBingEnvironment.xml");
  REQUIRE(env.environment.has_value());
  physics::EnvironmentDef e = *env.environment;
  e.blocks.clear();
  // A fixed pseudo-random crowd: 400 robots and 60 blocks in the 20 x 20 m arena, dense enough
  // that many start on a block or on each other, and some a little outside.
  std::uint64_t state = 12345;
  const auto next = [&state] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / static_cast<double>(1ULL << 53);
  };
  for (int k = 0; k < 60; ++k) {
    e.blocks.push_back({physics::ObjectKind{static_cast<std::uint8_t>(k % 3)},
                        {next() * 20.0, next() * 20.0},
                        next() * 3.0});
  }
  AgentsConfig agents;
  for (int i = 0; i < 400; ++i) {
    AgentDef a;
    a.name = "r" + std::to_string(i);
    a.type = "BAgent";
    a.position = {next() * 20.4 - 0.2, next() * 20.4 - 0.2};
    a.line = i + 1;
    agents.agents.push_back(a);
  }
  // The reference: every robot against the arena, every block and every robot before it.
  core::Diagnostics reference;
  const double r = e.robots.radius;
  for (std::size_t i = 0; i < agents.agents.size(); ++i) {
    const AgentDef& a = agents.agents[i];
    const core::Vec2 p = a.position;
    if (p.x - r < 0.0 || p.y - r < 0.0 || p.x + r > e.arena_width || p.y + r > e.arena_height) {
      reference.add("a.xml", a.line, "<agent>: '" + a.name + "' starts outside the arena");
    }
    for (const physics::BlockDef& b : e.blocks) {
      if (physics::distanceToSquare(p, {b.position, e.block_settings.size, b.angle}) < r) {
        reference.add("a.xml", a.line,
                      "<agent>: '" + a.name + "' starts on a block " +
                          std::string(e.kindName(b.kind)) + " at (" +
                          configio::formatNumber(b.position.x) + ", " +
                          configio::formatNumber(b.position.y) + ")");
      }
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (physics::dist(p, agents.agents[j].position) < 2.0 * r) {
        reference.add("a.xml", a.line,
                      "<agent>: '" + a.name + "' starts on '" + agents.agents[j].name + "'");
      }
    }
  }
  const core::Diagnostics d = checkAgainstEnvironment(agents, e, "a.xml");
  REQUIRE(reference.size() == 204);  // the crowd really is crowded
  CHECK(d.str() == reference.str());
}

// --- Hostile input: numbers the simulation cannot represent --------------------------------

TEST_CASE("agent positions, headings and sensor reaches beyond the limits are refused") {
  const std::string xml = join({
      "<agents>",
      R"(  <communication range="1e308" loss="nan"/>)",
      R"(  <sensors sonarRange="1e30" blobFinderTolerance="0" locationNoise="1e9"/>)",
      R"(  <agent name="s1" type="SearcherAgent" x="1e308" y="1" heading="1e300"/>)",
      "</agents>",
  });
  const AgentsLoad load = testing::parseSeedAgents(xml, "a.xml");
  INFO(load.diagnostics.str());
  CHECK_FALSE(load.agents.has_value());
  CHECK(load.diagnostics.size() == 7);
  CHECK(load.diagnostics.mentions(
      "a.xml:2: <communication>: attribute 'range' = 1e+308 must be in [0, 1e+06]"));
  CHECK(load.diagnostics.mentions(
      "a.xml:2: <communication>: attribute 'loss' = \"nan\" is not a finite number"));
  CHECK(load.diagnostics.mentions(
      "a.xml:3: <sensors>: attribute 'sonarRange' = 1e+30 must be in (0, 100]"));
  CHECK(load.diagnostics.mentions(
      "a.xml:3: <sensors>: attribute 'blobFinderTolerance' = 0 must be in (0, 10]"));
  CHECK(load.diagnostics.mentions(
      "a.xml:3: <sensors>: attribute 'locationNoise' = 1e+09 must be in [0, 10]"));
  CHECK(load.diagnostics.mentions(
      "a.xml:4: <agent>: attribute 'x' = 1e+308 must be in [-1e+06, 1e+06]"));
  CHECK(load.diagnostics.mentions(
      "a.xml:4: <agent>: attribute 'heading' = 1e+300 must be in [-1000, 1000]"));
}

TEST_CASE("more than 100,000 agents are refused at the first one too many") {
  std::string xml = "<agents>\n";
  for (int i = 0; i < 100002; ++i) {
    xml +=
        R"(<agent name="s)" + std::to_string(i) + R"(" type="SearcherAgent" x="1" y="1"/>)" + "\n";
  }
  xml += "</agents>\n";
  const AgentsLoad load = testing::parseSeedAgents(xml, "many.xml");
  CHECK_FALSE(load.agents.has_value());
  CHECK(load.diagnostics.size() == 1);
  CHECK(load.diagnostics.mentions("many.xml:100002: <agent>: more than 100000 agents"));
}

TEST_CASE("allocator settings are kept as text per allocator, with their line") {
  const std::string xml = join({"<agents>", R"(  <allocator name="cbba" bundleSize="3" x="y"/>)",
                                R"(  <agent name="s1" type="SearcherAgent" x="1" y="1"/>)",
                                R"(  <allocator name="other"/>)", "</agents>"});
  const AgentsLoad load = testing::parseSeedAgents(xml, "a.xml");
  REQUIRE_MESSAGE(load.agents.has_value(), load.diagnostics.str());
  const auto& a = load.agents->allocators;
  REQUIRE(a.size() == 2);
  CHECK(a[0].name == "cbba");
  CHECK(a[0].line == 2);
  CHECK(a[0].values == std::map<std::string, std::string>{{"bundleSize", "3"}, {"x", "y"}});
  CHECK(a[1].name == "other");
  CHECK(a[1].values.empty());
}

TEST_CASE("an allocator element without a name or given twice is an error at its line") {
  const std::string xml =
      join({"<agents>", R"(  <allocator bundleSize="3"/>)", R"(  <allocator name="cbba"/>)",
            R"(  <allocator name="cbba"/>)",
            R"(  <agent name="s1" type="SearcherAgent" x="1" y="1"/>)", "</agents>"});
  const AgentsLoad load = testing::parseSeedAgents(xml, "a.xml");
  CHECK_FALSE(load.agents.has_value());
  CHECK(load.diagnostics.str() ==
        "a.xml:2: <allocator>: missing attribute 'name'\n"
        "a.xml:4: <allocator>: allocator 'cbba' has settings twice\n");
}
