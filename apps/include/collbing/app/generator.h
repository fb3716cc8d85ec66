// The scenario generator: a family of sound object construction scenarios of any size, written
// as an environment file and an agents file (`collbing scenario`, docs/configs.md). The bench
// (bench/mission_bench), the batch sweeps (<scenario generate ...>) and the tests share it.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "collbing/capabilities/agents_config.h"
#include "collbing/physics/environment.h"

namespace collbing::app {

/// Where the three structures (building, B tower, C tower) stand.
enum class StructureLayout {
  kRow,        ///< One row 2.5 m from the north wall, C tower, building, B tower (the default's).
  kMiddle,     ///< The same row across the middle of the arena: blocks lie on both sides of it.
  kScattered,  ///< Each structure on its own, at a random place, facing a random side.
};

/// Where the robots start and the blocks lie.
enum class Placement {
  kRows,    ///< Robots in rows along the south wall, blocks at random above them.
  kRandom,  ///< Robots and blocks at random anywhere in the arena (with clearances).
};

struct GeneratorOptions {
  /// Team size; split evenly into searchers, A/C and B constructors (the remainder goes to A/C,
  /// then B). Ignored when `team` is given.
  int robots = 6;
  /// Searchers, A/C constructors, B constructors.
  std::optional<std::array<int, 3>> team;
  /// A, B and C blocks. Default, with s = robots / 6: 3s, 2s, 2s, rounded.
  std::optional<std::array<int, 3>> blocks;
  /// Arena width and height, m. Default: 400 s m², square unless the row layout needs a wider
  /// arena (then a rectangle of the same area).
  std::optional<std::array<double, 2>> arena;
  StructureLayout layout = StructureLayout::kRow;
  Placement placement = Placement::kRows;
  /// Static boxes placed at random on the free floor (sides 1 to 2.5 m), each apart from the
  /// walls, the structures, the robots' rows and each other, so that every block stays
  /// reachable.
  int obstacles = 0;
  std::uint64_t seed = 1;
};

/// Clearances the generator keeps, m (docs/configs.md states them).
struct GeneratorClearances {
  double block_wall = 1.5;         ///< Block centre to wall (a robot fits behind it).
  double block_block = 1.0;        ///< Block centre to block centre.
  double structure_margin = 0.75;  ///< Around a structure's cells, kept free.
  double approach_lane = 2.0;      ///< Beyond that margin on the open side (the delivery lane).
  double robot_wall = 0.75;        ///< Robot centre to wall.
  double robot_robot = 0.8;        ///< Robot centre to robot centre.
  double robot_block = 0.9;        ///< Robot centre to block centre.
  double obstacle_gap = 2.0;       ///< Obstacle to wall, keep-out, robot row or obstacle.
  double block_obstacle = 1.5;     ///< Block centre to obstacle (a robot fits behind it).
  double robot_obstacle = 0.75;    ///< Robot centre to obstacle.
  double obstacle_min = 1.0;       ///< Shortest side of an obstacle, m.
  double obstacle_max = 2.5;       ///< Longest side of an obstacle, m.
};

struct GeneratedScenario {
  physics::EnvironmentDef environment;
  caps::AgentsConfig agents;
};

struct GeneratorResult {
  std::optional<GeneratedScenario> scenario;
  /// Why the request is unsound (empty when `scenario` is set).
  std::string error;
};

/// Generates the scenario, deterministically for the options (the seed draws every random
/// position). Refuses unsound requests with an error: no robots, no blocks, zero robots of a
/// type some block needs, or structures, blocks or robots that do not fit the arena.
GeneratorResult generateScenario(const GeneratorOptions& options);

/// The generated files. Numbers are written so that they read back exactly.
std::string environmentXml(const physics::EnvironmentDef& environment, std::string_view comment);
std::string agentsXml(const caps::AgentsConfig& agents, std::string_view comment);

/// "A,B,C": three non-negative whole numbers (block counts, or searchers, AC and B robots).
std::optional<std::array<int, 3>> parseCounts(std::string_view text);
/// "WIDTHxHEIGHT" in m, both positive and at most 10000.
std::optional<std::array<double, 2>> parseArenaSize(std::string_view text);
std::optional<StructureLayout> parseLayout(std::string_view name);
std::optional<Placement> parsePlacement(std::string_view name);
std::string_view layoutName(StructureLayout layout);
std::string_view placementName(Placement placement);

/// The command line that generates `options` ("--robots 12 --layout row ... --seed 3").
std::string describeOptions(const GeneratorOptions& options);

}  // namespace collbing::app
