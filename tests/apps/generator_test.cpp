#include "collbing/app/construction/generator.h"

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "../physics/construction_env.h"
#include "application.h"
#include "collbing/app/scenario.h"

using namespace collbing;
using namespace collbing::app;

namespace {

GeneratedScenario generate(const GeneratorOptions& o) {
  GeneratorResult g = generateScenario(o);
  INFO(describeOptions(o) << ": " << g.error);
  REQUIRE(g.scenario.has_value());
  return std::move(*g.scenario);
}

std::string refusal(const GeneratorOptions& o) {
  const GeneratorResult g = generateScenario(o);
  CHECK_FALSE(g.scenario.has_value());
  return g.error;
}

double distanceToCells(physics::Vec2 p, const physics::StructureDef& s) {
  double best = 1e9;
  for (int i = 0; i < s.cell_count; ++i) {
    best = std::min(best, physics::distanceToSquare(p, s.cellSquare(i)));
  }
  return best;
}

}  // namespace

TEST_CASE(
    "every layout and placement gives a scenario that reads back exactly and keeps its "
    "clearances") {
  for (const auto layout :
       {StructureLayout::kRow, StructureLayout::kMiddle, StructureLayout::kScattered}) {
    for (const auto placement : {Placement::kRows, Placement::kRandom}) {
      for (const int robots : {6, 12, 30}) {
        for (const std::uint64_t seed : {1u, 2u, 3u}) {
          GeneratorOptions o;
          o.robots = robots;
          o.layout = layout;
          o.placement = placement;
          o.seed = seed;
          const GeneratedScenario g = generate(o);
          INFO(describeOptions(o));
          const auto& e = g.environment;
          const int s = robots / 6;
          CHECK(g.agents.agents.size() == static_cast<std::size_t>(robots));
          CHECK(e.count(construction::BlockType::A) == 3 * s);
          CHECK(e.count(construction::BlockType::B) == 2 * s);
          CHECK(e.count(construction::BlockType::C) == 2 * s);
          CHECK(e.arena_width * e.arena_height == doctest::Approx(400.0 * s));
          CHECK(e.zone(construction::kBuilding).cell_count == 7 * s);
          // Read back through the loaders: no diagnostics, the same blocks and robots.
          const auto env = physics::parseEnvironment(environmentXml(e, "test"), "env.xml");
          // The written file declares its agent types: the capabilities alone read it back.
          const auto agents =
              caps::parseAgents(agentsXml(g.agents, "test"), "agents.xml",
                                app::detail::makeApplication("construction")->capabilities());
          REQUIRE(env.diagnostics.str() == "");
          REQUIRE(agents.diagnostics.str() == "");
          CHECK(caps::checkAgainstEnvironment(*agents.agents, *env.environment, "a").ok());
          REQUIRE(env.environment->blocks.size() == e.blocks.size());
          for (std::size_t i = 0; i < e.blocks.size(); ++i) {
            CHECK(env.environment->blocks[i].position == e.blocks[i].position);
            CHECK(env.environment->blocks[i].kind == e.blocks[i].kind);
          }
          REQUIRE(agents.agents->agents.size() == g.agents.agents.size());
          for (std::size_t i = 0; i < g.agents.agents.size(); ++i) {
            CHECK(agents.agents->agents[i].position == g.agents.agents[i].position);
            CHECK(agents.agents->agents[i].type == g.agents.agents[i].type);
            CHECK(agents.agents->agents[i].capabilities == g.agents.agents[i].capabilities);
          }
          CHECK(env.environment->zone(construction::kBuilding).origin ==
                e.zone(construction::kBuilding).origin);
          CHECK(env.environment->zone(construction::kBTower).approach_normal ==
                e.zone(construction::kBTower).approach_normal);
          // Clearances: blocks 1 m apart, 1.5 m from the walls, 1 m from every cell, in the
          // search area; robots 0.75 m from the walls.
          for (std::size_t i = 0; i < e.blocks.size(); ++i) {
            const auto p = e.blocks[i].position;
            CHECK(p.x >= 1.5);
            CHECK(p.y >= 1.5);
            CHECK(p.x <= e.arena_width - 1.5);
            CHECK(p.y <= e.arena_height - 1.5);
            CHECK(e.search_area.contains(p));
            for (const auto* st : {&e.zone(construction::kBuilding), &e.zone(construction::kBTower),
                                   &e.zone(construction::kCTower)}) {
              CHECK(distanceToCells(p, *st) >= 1.0);
            }
            for (std::size_t j = 0; j < i; ++j) {
              CHECK(physics::dist(p, e.blocks[j].position) >= 1.0);
            }
          }
          for (const auto& a : g.agents.agents) {
            CHECK(a.position.x >= 0.75);
            CHECK(a.position.y >= 0.75);
            CHECK(a.position.x <= e.arena_width - 0.75);
            CHECK(a.position.y <= e.arena_height - 0.75);
          }
        }
      }
    }
  }
}

TEST_CASE("blocks keep 1.5 m from the walls in an arena narrower than 20 m") {
  GeneratorOptions o;
  o.robots = 6;
  o.arena = std::array<double, 2>{18.0, 20.0};
  for (const std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    o.seed = seed;
    const auto g = generate(o);
    for (const auto& b : g.environment.blocks) {
      CHECK(b.position.x >= 1.5);
      CHECK(b.position.x <= 16.5);
    }
  }
}

TEST_CASE("the same options give the same scenario and another seed moves the blocks") {
  GeneratorOptions o;
  o.robots = 12;
  o.placement = Placement::kRandom;
  o.layout = StructureLayout::kScattered;
  o.seed = 7;
  const auto a = generate(o);
  const auto b = generate(o);
  CHECK(environmentXml(a.environment, "") == environmentXml(b.environment, ""));
  CHECK(agentsXml(a.agents, "") == agentsXml(b.agents, ""));
  o.seed = 8;
  const auto c = generate(o);
  CHECK(environmentXml(a.environment, "") != environmentXml(c.environment, ""));
  CHECK(agentsXml(a.agents, "") != agentsXml(c.agents, ""));
}

TEST_CASE("the team splits evenly and explicit block counts and arenas are kept") {
  GeneratorOptions o;
  o.robots = 8;
  o.blocks = std::array<int, 3>{5, 0, 1};
  o.arena = std::array<double, 2>{30.0, 20.0};
  const auto g = generate(o);
  std::map<std::string, int> types;
  for (const auto& a : g.agents.agents) {
    ++types[a.type];
  }
  CHECK(types == std::map<std::string, int>{{"SearcherAgent", 2}, {"ACAgent", 3}, {"BAgent", 3}});
  CHECK(g.environment.count(construction::BlockType::A) == 5);
  CHECK(g.environment.count(construction::BlockType::B) == 0);
  CHECK(g.environment.count(construction::BlockType::C) == 1);
  CHECK(g.environment.zone(construction::kBTower).cell_count == 1);
  CHECK(g.environment.arena_width == 30.0);
  CHECK(g.environment.arena_height == 20.0);
}

TEST_CASE("unsound requests are refused with the reason") {
  GeneratorOptions o;
  o.team = std::array<int, 3>{2, 0, 2};
  CHECK(refusal(o) == "A and C blocks need at least one ACAgent (the team has none)");
  o.team = std::array<int, 3>{2, 2, 0};
  CHECK(refusal(o) == "B blocks need at least one BAgent (the team has none)");
  o.blocks = std::array<int, 3>{3, 0, 2};
  CHECK(generateScenario(o).scenario.has_value());  // no B blocks: no BAgent needed
  o = {};
  o.blocks = std::array<int, 3>{0, 0, 0};
  CHECK(refusal(o) == "there must be at least one block");
  o = {};
  o.arena = std::array<double, 2>{10.0, 10.0};
  CHECK(refusal(o).find("needs an arena at least 17.75 m wide; it is 10 m") != std::string::npos);
  o = {};
  o.placement = Placement::kRandom;
  o.blocks = std::array<int, 3>{60, 0, 0};
  o.arena = std::array<double, 2>{44.0, 6.0};  // the row and its lane leave two small patches
  CHECK(refusal(o).find(" of 60 blocks fit the free floor") != std::string::npos);
  o = {};
  o.robots = 0;
  CHECK(refusal(o) == "--robots must be at least 1");
}

TEST_CASE("generated files load as a scenario") {
  GeneratorOptions o;
  o.robots = 12;
  o.layout = StructureLayout::kMiddle;
  o.placement = Placement::kRandom;
  const auto g = generate(o);
  const auto dir = std::filesystem::temp_directory_path() / "collbing_generator_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "environment.xml") << environmentXml(g.environment, "generated -- test");
  std::ofstream(dir / "agents.xml") << agentsXml(g.agents, "");
  ScenarioFiles files;
  files.environment = (dir / "environment.xml").string();
  files.agents = (dir / "agents.xml").string();
  const auto load = loadScenario(files);
  CHECK(load.diagnostics.str() == "");
  REQUIRE(load.scenario.has_value());
  CHECK(load.scenario->agents.agents.size() == 12);
  CHECK(load.scenario->environment.blocks.size() == 14);
}

namespace {
double distToBox(physics::Vec2 p, const physics::Rect& r) {
  const double dx = std::max({r.min.x - p.x, 0.0, p.x - r.max.x});
  const double dy = std::max({r.min.y - p.y, 0.0, p.y - r.max.y});
  return std::hypot(dx, dy);
}
bool boxesApart(const physics::Rect& a, const physics::Rect& b, double gap) {
  return a.max.x + gap <= b.min.x || b.max.x + gap <= a.min.x || a.max.y + gap <= b.min.y ||
         b.max.y + gap <= a.min.y;
}
}  // namespace

TEST_CASE(
    "obstacles keep 2 m from the walls, the structures, the robots' rows and each other, and "
    "blocks and robots keep clear of them") {
  for (const auto layout :
       {StructureLayout::kRow, StructureLayout::kMiddle, StructureLayout::kScattered}) {
    for (const auto placement : {Placement::kRows, Placement::kRandom}) {
      for (const std::uint64_t seed : {1u, 2u, 3u}) {
        GeneratorOptions o;
        o.robots = 12;
        o.layout = layout;
        o.placement = placement;
        o.obstacles = 6;
        o.seed = seed;
        const GeneratedScenario g = generate(o);
        INFO(describeOptions(o));
        const auto& e = g.environment;
        REQUIRE(e.obstacles.size() == 6);
        double top_robot = 0.0;
        for (const auto& a : g.agents.agents) {
          top_robot = std::max(top_robot, a.position.y);
        }
        for (std::size_t i = 0; i < e.obstacles.size(); ++i) {
          const physics::Rect& box = e.obstacles[i];
          CHECK(box.width() >= 1.0);
          CHECK(box.width() <= 2.5 + 1e-9);
          CHECK(box.height() >= 1.0);
          CHECK(box.height() <= 2.5 + 1e-9);
          CHECK(box.min.x >= 2.0);
          CHECK(box.min.y >= 2.0);
          CHECK(box.max.x <= e.arena_width - 2.0 + 1e-9);
          CHECK(box.max.y <= e.arena_height - 2.0 + 1e-9);
          if (placement == Placement::kRows) {
            CHECK(box.min.y >= top_robot + 0.25 + 2.0 - 1e-9);
          }
          for (const auto* st : {&e.zone(construction::kBuilding), &e.zone(construction::kBTower),
                                 &e.zone(construction::kCTower)}) {
            for (int c = 0; c < st->cell_count; ++c) {
              // Cell half-size, the 0.75 m margin and the 2 m gap.
              CHECK(distToBox(st->cellCentre(c), box) >= 0.25 + 0.75 + 2.0 - 1e-9);
            }
          }
          for (std::size_t j = 0; j < i; ++j) {
            CHECK(boxesApart(box, e.obstacles[j], 2.0));
          }
          for (const auto& b : e.blocks) {
            CHECK(distToBox(b.position, box) >= 1.5);
          }
          for (const auto& a : g.agents.agents) {
            CHECK(distToBox(a.position, box) >= 0.75);
          }
        }
        // The file reads back as the same boxes.
        const auto env = physics::parseEnvironment(environmentXml(e, "test"), "env.xml");
        REQUIRE(env.diagnostics.str() == "");
        REQUIRE(env.environment->obstacles.size() == e.obstacles.size());
        for (std::size_t i = 0; i < e.obstacles.size(); ++i) {
          CHECK(env.environment->obstacles[i].min == e.obstacles[i].min);
          CHECK(env.environment->obstacles[i].max == e.obstacles[i].max);
        }
      }
    }
  }
}

TEST_CASE("obstacles that do not fit are refused with how many did") {
  GeneratorOptions o;
  o.robots = 6;
  o.obstacles = 400;
  const std::string why = refusal(o);
  CHECK(why.rfind("only ", 0) == 0);
  CHECK(why.find(" of 400 obstacles fit the free floor (2 m from the walls") != std::string::npos);
}

TEST_CASE("no obstacles by default: the generated family is unchanged") {
  GeneratorOptions o;
  o.robots = 12;
  o.placement = Placement::kRandom;
  CHECK(generate(o).environment.obstacles.empty());
  CHECK(describeOptions(o) == "--robots 12 --layout row --placement random --seed 1");
  o.obstacles = 3;
  CHECK(describeOptions(o) == "--robots 12 --layout row --placement random --obstacles 3 --seed 1");
}
