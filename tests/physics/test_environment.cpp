#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "collbing/physics/environment.h"
#include "collbing/physics/world.h"
#include "construction_env.h"

using namespace collbing::physics;
using collbing::construction::BlockType;

namespace {

std::string join(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) {
    out += l;
    out += '\n';
  }
  return out;
}

/// A small valid environment; line 4 and line 5 are the two blocks, replaceable.
std::string smallEnvironment(const std::string& block4 = R"(<block type="A" x="2" y="3"/>)",
                             const std::string& block5 = R"(<block type="B" x="4" y="3"/>)",
                             const std::string& arena2 = R"(<arena width="10" height="10"/>)") {
  return join({
      R"(<environment seed="7">)",               // 1
      "  " + arena2,                             // 2
      R"(  <blocks size="0.4">)",                // 3
      "    " + block4,                           // 4
      "    " + block5,                           // 5
      R"(  </blocks>)",                          // 6
      R"(  <building x="2" y="9" cells="4"/>)",  // 7
      R"(  <bTower x="5" y="9"/>)",              // 8
      R"(  <cTower x="7" y="9"/>)",              // 9
      R"(</environment>)",                       // 10
  });
}

}  // namespace

TEST_CASE("the shipped environment file loads without diagnostics") {
  const EnvironmentLoad load = loadEnvironment("configs/CollBingEnvironment.xml");
  INFO(load.diagnostics.str());
  REQUIRE(load.diagnostics.ok());
  REQUIRE(load.environment.has_value());
  const EnvironmentDef& env = *load.environment;
  CHECK(env.count(BlockType::A) == 3);
  CHECK(env.count(BlockType::B) == 2);
  CHECK(env.count(BlockType::C) == 2);
  CHECK(env.zone(collbing::construction::kBuilding).cell_count == 7);
  CHECK(env.zone(collbing::construction::kBTower).cell_count == 2);
  CHECK(env.zone(collbing::construction::kCTower).cell_count == 2);
  CHECK(env.arena_width == 20.0);
  CHECK(env.physics.steps_per_turn == 6);
  for (const BlockDef& b : env.blocks) {
    CHECK(env.search_area.contains(b.position));
  }
}

TEST_CASE("a valid small environment gives structures their default cell counts") {
  const EnvironmentLoad load = parseEnvironment(smallEnvironment(), "small.xml");
  INFO(load.diagnostics.str());
  REQUIRE(load.environment.has_value());
  CHECK(load.environment->seed == 7);
  CHECK(load.environment->zone(collbing::construction::kBuilding).cell_count == 4);
  CHECK(load.environment->zone(collbing::construction::kBTower).cell_count == 1);  // one B block
  CHECK(load.environment->zone(collbing::construction::kCTower).cell_count ==
        1);  // no C block, but at least one cell
  CHECK(load.environment->zone(collbing::construction::kBuilding).approach_normal.y ==
        doctest::Approx(-1.0));
}

TEST_CASE("a missing attribute is reported at its element's line") {
  const EnvironmentLoad load =
      parseEnvironment(smallEnvironment(R"(<block type="A" y="3"/>)"), "env.xml");
  CHECK_FALSE(load.environment.has_value());
  CHECK(load.diagnostics.size() == 1);
  CHECK(load.diagnostics.mentions("env.xml:4: <block>: missing attribute 'x'"));
}

TEST_CASE("a number that does not parse or is not finite is reported") {
  const EnvironmentLoad load = parseEnvironment(
      smallEnvironment(R"(<block type="A" x="two" y="3"/>)", R"(<block type="B" x="4" y="nan"/>)"),
      "env.xml");
  CHECK_FALSE(load.environment.has_value());
  CHECK(load.diagnostics.mentions("env.xml:4: <block>: attribute 'x' = \"two\" is not a finite"));
  CHECK(load.diagnostics.mentions("env.xml:5: <block>: attribute 'y' = \"nan\" is not a finite"));
}

TEST_CASE("an unknown block type is reported") {
  const EnvironmentLoad load =
      parseEnvironment(smallEnvironment(R"(<block type="D" x="2" y="3"/>)"), "env.xml");
  CHECK_FALSE(load.environment.has_value());
  CHECK(load.diagnostics.mentions("env.xml:4: <block>: unknown block type 'D'"));
}

TEST_CASE("a negative arena size is reported") {
  const EnvironmentLoad load = parseEnvironment(
      smallEnvironment(R"(<block type="A" x="2" y="3"/>)", R"(<block type="B" x="4" y="3"/>)",
                       R"(<arena width="-10" height="10"/>)"),
      "env.xml");
  CHECK_FALSE(load.environment.has_value());
  CHECK(load.diagnostics.mentions(
      "env.xml:2: <arena>: attribute 'width' = -10 must be in [1, 10000]"));
}

TEST_CASE("overlapping blocks are reported at the later block") {
  const EnvironmentLoad load = parseEnvironment(
      smallEnvironment(R"(<block type="A" x="2" y="3"/>)", R"(<block type="B" x="2.3" y="3.1"/>)"),
      "env.xml");
  CHECK_FALSE(load.environment.has_value());
  CHECK(load.diagnostics.size() == 1);
  CHECK(load.diagnostics.mentions("env.xml:5: <block>: block overlaps the block at line 4"));
}

TEST_CASE("a block outside the arena is reported") {
  const EnvironmentLoad load =
      parseEnvironment(smallEnvironment(R"(<block type="A" x="9.9" y="3"/>)"), "env.xml");
  CHECK_FALSE(load.environment.has_value());
  CHECK(load.diagnostics.mentions("env.xml:4: <block>: block at (9.9, 3) is not entirely inside"));
}

TEST_CASE("malformed XML is reported with the line where parsing failed") {
  const std::string xml = join({
      R"(<environment>)",
      R"(  <arena width="10" height="10"/>)",
      R"(  <blocks>)",
      R"(    <block type="A" x="2" y="3">)",
      R"(  </blocks>)",
      R"(</environment>)",
  });
  const EnvironmentLoad load = parseEnvironment(xml, "bad.xml");
  CHECK_FALSE(load.environment.has_value());
  REQUIRE(load.diagnostics.size() == 1);
  CHECK(load.diagnostics.items()[0].line == 5);
  CHECK(load.diagnostics.mentions("bad.xml:5: malformed XML"));
}

TEST_CASE("every problem in a file is reported, not just the first") {
  const EnvironmentLoad load = parseEnvironment(
      smallEnvironment(R"(<block type="Q" x="2" y="3"/>)", R"(<block type="B" x="4" wy="3"/>)",
                       R"(<arena width="0" height="10"/>)"),
      "env.xml");
  CHECK(load.diagnostics.mentions("env.xml:2:"));
  CHECK(load.diagnostics.mentions("env.xml:4: <block>: unknown block type 'Q'"));
  CHECK(load.diagnostics.mentions("env.xml:5: <block>: unknown attribute 'wy'"));
  CHECK(load.diagnostics.mentions("env.xml:5: <block>: missing attribute 'y'"));
}

TEST_CASE("a building with fewer cells than blocks is reported") {
  std::string xml = smallEnvironment();
  xml.replace(xml.find(R"(cells="4")"), 9, R"(cells="1")");
  const EnvironmentLoad load = parseEnvironment(xml, "env.xml");
  CHECK(load.diagnostics.mentions("env.xml:7: <building>: has 1 cells but 2 blocks"));
}

TEST_CASE("a missing environment file is a diagnostic, not a crash") {
  const EnvironmentLoad load = loadEnvironment("no/such/environment.xml");
  CHECK_FALSE(load.environment.has_value());
  REQUIRE(load.diagnostics.size() == 1);
  CHECK(load.diagnostics.items()[0].line == 0);
  CHECK(load.diagnostics.mentions("no/such/environment.xml: cannot open"));
}

namespace {

std::string randomEnvironment() {
  return join({
      R"(<environment seed="11">)",
      R"(  <arena width="12" height="12"/>)",
      R"(  <blocks>)",
      R"(    <block type="A" x="6" y="6"/>)",
      R"(    <random type="A" count="4"/>)",
      R"(    <random type="C" count="3"/>)",
      R"(  </blocks>)",
      R"(  <searchArea x="1" y="1" width="10" height="8"/>)",
      R"(  <building x="2" y="11"/>)",
      R"(  <bTower x="7" y="11"/>)",
      R"(  <cTower x="9" y="11"/>)",
      R"(</environment>)",
  });
}

}  // namespace

TEST_CASE("random blocks are placed inside the search area without overlap") {
  const EnvironmentLoad load = parseEnvironment(randomEnvironment(), "random.xml");
  INFO(load.diagnostics.str());
  REQUIRE(load.environment.has_value());
  const EnvironmentDef& env = *load.environment;
  REQUIRE(env.blocks.size() == 8);
  CHECK(env.count(BlockType::A) == 5);
  CHECK(env.count(BlockType::C) == 3);
  CHECK(env.zone(collbing::construction::kBuilding).cell_count == 8);
  for (std::size_t i = 0; i < env.blocks.size(); ++i) {
    const Square si{env.blocks[i].position, env.block_settings.size, env.blocks[i].angle};
    if (i > 0) {
      CHECK(insideRect(si, env.search_area));
    }
    for (std::size_t j = i + 1; j < env.blocks.size(); ++j) {
      CHECK_FALSE(
          overlaps(si, {env.blocks[j].position, env.block_settings.size, env.blocks[j].angle}));
    }
  }
}

TEST_CASE("random placement depends only on the seed") {
  const auto a = parseEnvironment(randomEnvironment(), "r.xml");
  const auto b = parseEnvironment(randomEnvironment(), "r.xml");
  const auto c = parseEnvironment(randomEnvironment(), "r.xml", 12);
  REQUIRE(a.environment.has_value());
  REQUIRE(b.environment.has_value());
  REQUIRE(c.environment.has_value());
  CHECK(c.environment->seed == 12);
  bool all_same = true;
  bool any_different = false;
  for (std::size_t i = 0; i < a.environment->blocks.size(); ++i) {
    all_same = all_same && a.environment->blocks[i].position == b.environment->blocks[i].position;
    any_different =
        any_different || a.environment->blocks[i].position != c.environment->blocks[i].position;
  }
  CHECK(all_same);
  CHECK(any_different);
}

TEST_CASE("random blocks that cannot fit are reported at the random element") {
  std::string xml = randomEnvironment();
  const std::string area = R"(width="10" height="8")";
  xml.replace(xml.find(area), area.size(), R"(width="0.8" height="0.8")");
  const EnvironmentLoad load = parseEnvironment(xml, "r.xml");
  CHECK_FALSE(load.environment.has_value());
  CHECK(load.diagnostics.mentions(
      "r.xml:5: <random>: the random blocks, 0.1 m apart, cannot fit in the search area"));
}

// --- Hostile input: every number within what the float physics can represent ----------------

TEST_CASE("an arena of 1e308 m is refused at its line instead of reaching Box2D") {
  const EnvironmentLoad load = parseEnvironment(
      smallEnvironment(R"(<block type="A" x="2" y="3"/>)", R"(<block type="B" x="4" y="3"/>)",
                       R"(<arena width="1e308" height="1e308"/>)"),
      "env.xml");
  CHECK_FALSE(load.environment.has_value());
  CHECK(load.diagnostics.mentions(
      "env.xml:2: <arena>: attribute 'width' = 1e+308 must be in [1, 10000]"));
  CHECK(load.diagnostics.mentions(
      "env.xml:2: <arena>: attribute 'height' = 1e+308 must be in [1, 10000]"));
}

TEST_CASE("numbers outside the physics limits are refused, each at its element") {
  struct Case {
    std::string element;  // replaces line 2 (the arena) together with a valid arena
    std::string message;
  };
  const std::vector<Case> cases = {
      {R"(<physics turnSeconds="inf"/>)",
       "<physics>: attribute 'turnSeconds' = \"inf\" is not a finite number"},
      {R"(<physics turnSeconds="100"/>)",
       "<physics>: attribute 'turnSeconds' = 100 must be in [0.001, 10]"},
      {R"(<physics gravity="1e9"/>)", "<physics>: attribute 'gravity' = 1e+09 must be in [0, 100]"},
      {R"(<robots radius="1e-9"/>)", "<robots>: attribute 'radius' = 1e-09 must be in [0.02, 10]"},
      {R"(<robots maxSpeed="1e30"/>)",
       "<robots>: attribute 'maxSpeed' = 1e+30 must be in (0, 100]"},
      {R"(<robots density="1e40"/>)",
       "<robots>: attribute 'density' = 1e+40 must be in [0.01, 100000]"},
      {R"(<robots friction="-1"/>)", "<robots>: attribute 'friction' = -1 must be in [0, 10]"},
      {R"(<searchArea x="0" y="0" width="1e300" height="2"/>)",
       "<searchArea>: attribute 'width' = 1e+300 must be in (0, 10000]"},
      {R"(<arena width="10" height="10" wallThickness="1e-30"/>)",
       "<arena>: attribute 'wallThickness' = 1e-30 must be in [0.05, 100]"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.element);
    const std::string arena = c.element.rfind("<arena", 0) == 0
                                  ? c.element
                                  : R"(<arena width="10" height="10"/>)" + c.element;
    const EnvironmentLoad load =
        parseEnvironment(smallEnvironment(R"(<block type="A" x="2" y="3"/>)",
                                          R"(<block type="B" x="4" y="3"/>)", arena),
                         "env.xml");
    INFO(load.diagnostics.str());
    CHECK_FALSE(load.environment.has_value());
    CHECK(load.diagnostics.mentions("env.xml:2: " + c.message));
  }
}

TEST_CASE("block and structure positions and angles beyond the limits are refused") {
  const EnvironmentLoad load =
      parseEnvironment(smallEnvironment(R"(<block type="A" x="1e300" y="3" angle="1e20"/>)",
                                        R"(<block type="B" x="-inf" y="3"/>)"),
                       "env.xml");
  CHECK_FALSE(load.environment.has_value());
  CHECK(load.diagnostics.mentions(
      "env.xml:4: <block>: attribute 'x' = 1e+300 must be in [-1e+06, 1e+06]"));
  CHECK(load.diagnostics.mentions(
      "env.xml:4: <block>: attribute 'angle' = 1e+20 must be in [-1000, 1000]"));
  CHECK(load.diagnostics.mentions("env.xml:5: <block>: attribute 'x' = \"-inf\" is not a finite"));

  std::string xml = smallEnvironment();
  const std::string building = R"(<building x="2" y="9" cells="4"/>)";
  xml.replace(xml.find(building), building.size(),
              R"(<building x="2" y="9" directionX="1e308" directionY="1e308" cells="4"/>)");
  const EnvironmentLoad dir = parseEnvironment(xml, "env.xml");
  CHECK_FALSE(dir.environment.has_value());
  CHECK(dir.diagnostics.mentions(
      "env.xml:7: <building>: attribute 'directionX' = 1e+308 must be in [-1e+06, 1e+06]"));
}

TEST_CASE("a structure with more than 100,000 cells is refused") {
  std::string xml = smallEnvironment();
  const std::string building = R"(<building x="2" y="9" cells="4"/>)";
  xml.replace(xml.find(building), building.size(), R"(<building x="2" y="9" cells="100001"/>)");
  const EnvironmentLoad load = parseEnvironment(xml, "env.xml");
  CHECK_FALSE(load.environment.has_value());
  CHECK(load.diagnostics.mentions(
      "env.xml:7: <building>: attribute 'cells' = 100001 must be in [1, 100000]"));
}

TEST_CASE("a robot that would move more than 2 m in one physics step is refused") {
  const EnvironmentLoad load = parseEnvironment(
      smallEnvironment(
          R"(<block type="A" x="2" y="3"/>)", R"(<block type="B" x="4" y="3"/>)",
          R"(<arena width="10" height="10"/><physics turnSeconds="1" stepsPerTurn="1"/>)"
          R"(<robots maxSpeed="50"/>)"),
      "env.xml");
  CHECK_FALSE(load.environment.has_value());
  CHECK(load.diagnostics.size() == 1);
  CHECK(load.diagnostics.mentions(
      "env.xml:2: <robots>: a robot at maxSpeed 50 m/s would move 50 m in one physics step"));
}

TEST_CASE("more than 100,000 blocks in all are refused before any is placed") {
  const EnvironmentLoad load = parseEnvironment(
      smallEnvironment(R"(<random type="A" count="60000"/>)", R"(<random type="B" count="40001"/>)",
                       R"(<arena width="100" height="100"/>)"),
      "env.xml");
  CHECK_FALSE(load.environment.has_value());
  CHECK(load.diagnostics.size() == 1);
  CHECK(
      load.diagnostics.mentions("env.xml:3: <blocks>: 100001 blocks; at most 100000 are allowed"));
}

TEST_CASE("random blocks with no free spot are reported once, not once per random element") {
  // 25 fixed blocks tile the 2 m x 2 m search area edge to edge: no room is left.
  std::string fixed;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) {
      fixed += R"(<block type="A" x=")" + std::to_string(1.2 + 0.4 * i) + R"(" y=")" +
               std::to_string(1.2 + 0.4 * j) + R"("/>)";
    }
  }
  const std::string xml = join({
      R"(<environment seed="3">)",
      R"(  <arena width="20" height="20"/>)",
      R"(  <blocks size="0.4">)" + fixed,
      R"(    <random type="B" count="1"/>)",
      R"(    <random type="C" count="1"/>)",
      R"(  </blocks>)",
      R"(  <searchArea x="1" y="1" width="2" height="2"/>)",
      R"(  <building x="2" y="18" cells="30"/>)",
      R"(  <bTower x="2" y="9"/>)",
      R"(  <cTower x="4" y="9"/>)",
      R"(</environment>)",
  });
  const EnvironmentLoad load = parseEnvironment(xml, "crowded.xml");
  INFO(load.diagnostics.str());
  CHECK_FALSE(load.environment.has_value());
  CHECK(load.diagnostics.size() == 1);
  CHECK(load.diagnostics.mentions(
      "crowded.xml:4: <random>: could not place block 1 of 1 in the search area without overlap"));
}

TEST_CASE("an environment at the edge of every limit loads and steps in Box2D") {
  // The largest arena, the smallest bodies, the heaviest, the fastest a step allows.
  const std::string xml = join({
      R"(<environment seed="5">)",
      R"(  <arena width="1000" height="1000" wallThickness="100"/>)",
      R"(  <physics turnSeconds="10" stepsPerTurn="1000" gravity="100"/>)",
      R"(  <robots radius="0.02" maxSpeed="100" density="100000" friction="10"/>)",
      R"(  <blocks size="0.02" density="100000" groundFriction="10" friction="10">)",
      R"(    <block type="A" x="999.985" y="0.015" angle="1000"/>)",
      R"(    <random type="B" count="3"/>)",
      R"(  </blocks>)",
      R"(  <building x="500" y="990" cellSize="10" cells="4"/>)",
      R"(  <bTower x="0.01" y="999.99" cellSize="0.02"/>)",
      R"(  <cTower x="999.99" y="999.99" cellSize="0.02"/>)",
      R"(</environment>)",
  });
  const EnvironmentLoad load = parseEnvironment(xml, "edge.xml");
  INFO(load.diagnostics.str());
  REQUIRE(load.environment.has_value());
  World world(*load.environment);
  const RobotId robot = world.addRobot({500.0, 500.0}, -1000.0);
  world.commandVelocity(robot, {100.0, 0.0});
  world.step();
  world.step();
  const Vec2 p = world.robotPosition(robot);
  // 1000 m a turn at 100 m/s: it crosses to the east wall and stops there, inside the arena.
  CHECK(p.x == doctest::Approx(1000.0 - 0.02).epsilon(1e-4));
  CHECK(p.y == doctest::Approx(500.0).epsilon(1e-4));
}

TEST_CASE("obstacles load as static boxes given by their south-west corner and size") {
  std::string xml = smallEnvironment();
  xml.insert(xml.find("</environment>"),
             "  <obstacle x=\"4\" y=\"5\" width=\"1.5\" height=\"0.5\"/>\n"
             "  <obstacle x=\"1\" y=\"6\" width=\"1\" height=\"1\"/>\n");
  const EnvironmentLoad load = parseEnvironment(xml, "env.xml");
  REQUIRE(load.environment.has_value());
  REQUIRE(load.environment->obstacles.size() == 2);
  const Rect& box = load.environment->obstacles[0];
  CHECK(box.min.x == 4.0);
  CHECK(box.min.y == 5.0);
  CHECK(box.max.x == 5.5);
  CHECK(box.max.y == 5.5);
}

TEST_CASE("an obstacle outside the arena, on a block or on a structure cell is reported") {
  std::string xml = smallEnvironment();
  xml.insert(xml.find("</environment>"),
             "  <obstacle x=\"9\" y=\"1\" width=\"2\" height=\"1\"/>\n"          // line 10
             "  <obstacle x=\"1.9\" y=\"2.9\" width=\"1\" height=\"1\"/>\n"      // line 11: block 4
             "  <obstacle x=\"1.5\" y=\"8.5\" width=\"0.5\" height=\"0.5\"/>\n"  // line 12: cell 0
             "  <obstacle x=\"1\" y=\"1\" width=\"0\" height=\"1\"/>\n");        // line 13
  const EnvironmentLoad load = parseEnvironment(xml, "env.xml");
  CHECK_FALSE(load.environment.has_value());
  CHECK(load.diagnostics.mentions("env.xml:10: <obstacle>: must lie inside the arena"));
  CHECK(load.diagnostics.mentions("env.xml:4: <block>: block at (2, 3) overlaps an obstacle"));
  CHECK(load.diagnostics.mentions("env.xml:7: <building>: cell 0 overlaps an obstacle"));
  CHECK(load.diagnostics.mentions("env.xml:13:"));
}

TEST_CASE("random blocks are never placed on an obstacle") {
  const std::string xml = join({
      R"(<environment seed="3">)",
      R"(  <arena width="20" height="10"/>)",
      R"(  <blocks size="0.4"><random type="A" count="30"/></blocks>)",
      R"(  <searchArea x="1" y="1" width="6" height="6"/>)",
      R"(  <obstacle x="1" y="1" width="6" height="3"/>)",
      R"(  <building x="2" y="9" cells="30"/>)",
      R"(  <bTower x="1" y="8"/>)",
      R"(  <cTower x="3" y="8"/>)",
      R"(</environment>)",
  });
  const EnvironmentLoad load = parseEnvironment(xml, "env.xml");
  REQUIRE(load.environment.has_value());
  REQUIRE(load.environment->blocks.size() == 30);
  for (const BlockDef& b : load.environment->blocks) {
    CHECK(b.position.y >= 4.2);
  }
}
