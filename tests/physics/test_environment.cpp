#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "collbing/physics/environment.h"

using namespace collbing::physics;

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
  CHECK(env.building.cell_count == 7);
  CHECK(env.b_tower.cell_count == 2);
  CHECK(env.c_tower.cell_count == 2);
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
  CHECK(load.environment->building.cell_count == 4);
  CHECK(load.environment->b_tower.cell_count == 1);  // one B block
  CHECK(load.environment->c_tower.cell_count == 1);  // no C block, but at least one cell
  CHECK(load.environment->building.approach_normal.y == doctest::Approx(-1.0));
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
  CHECK(load.diagnostics.mentions("env.xml:2: <arena>: attribute 'width' = -10 must be > 0"));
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
  CHECK(env.building.cell_count == 8);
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
  CHECK(load.diagnostics.mentions("r.xml:5: <random>: could not place block"));
}
