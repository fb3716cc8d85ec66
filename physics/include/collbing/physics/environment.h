// The simulated environment (arena, physics settings, blocks, zones) and its XML loader.
// The file format is described in docs/configs.md.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "collbing/base/diagnostics.h"
#include "collbing/physics/geometry.h"
#include "collbing/physics/ids.h"
#include "collbing/physics/structure.h"

namespace collbing::physics {

/// What the loaders accept (docs/configs.md, "Limits"). Box2D computes in single precision
/// and is tuned for bodies of 0.1 to 10 m moving at most 2 m per step; outside these ranges it
/// asserts or silently misbehaves, so a file that leaves them is refused at load time.
namespace limits {
inline constexpr double kMaxCoordinate = 1e6;  ///< |x|, |y| of any position or direction, m
inline constexpr double kMaxAngle = 1000.0;    ///< |angle| or |heading|, rad
inline constexpr double kMinArena = 1.0;       ///< arena width and height, m
/// A 10 km side keeps Box2D's float positions within 1 mm (2^-24 of it: 0.6 mm).
inline constexpr double kMaxArena = 10000.0;
inline constexpr double kMinWall = 0.05;  ///< wall thickness, m
inline constexpr double kMaxWall = 100.0;
inline constexpr double kMinBodySize = 0.02;  ///< robot radius, block side, cell side, m
inline constexpr double kMaxBodySize = 10.0;
inline constexpr double kMinDensity = 0.01;  ///< kg/m^2
inline constexpr double kMaxDensity = 1e5;
inline constexpr double kMaxFriction = 10.0;  ///< contact and floor friction coefficients
inline constexpr double kMaxGravity = 100.0;  ///< m/s^2
inline constexpr double kMinTurnSeconds = 1e-3;
inline constexpr double kMaxTurnSeconds = 10.0;
inline constexpr double kMaxSpeed = 100.0;  ///< robot maxSpeed, m/s
/// Box2D's b2_maxTranslation: no body moves further in one step, whatever its velocity, so
/// maxSpeed * turnSeconds / stepsPerTurn must stay below it.
inline constexpr double kMaxStepTravel = 2.0;
inline constexpr int kMaxBlocks = 100000;  ///< fixed plus random blocks in one environment
inline constexpr int kMaxCells = 100000;   ///< cells of one structure
}  // namespace limits

/// Box2D stepping. One turn lasts `turn_seconds` and is split into `steps_per_turn` steps.
struct PhysicsSettings {
  double turn_seconds = 0.1;  ///< Simulated seconds per turn (> 0).
  int steps_per_turn = 6;     ///< Box2D steps per turn (>= 1); default step 1/60 s.
  int velocity_iterations = 8;
  int position_iterations = 3;
  double gravity = 9.81;  ///< m/s^2, only used for the top-down friction model.
};

struct RobotSettings {
  double radius = 0.25;    ///< m (> 0).
  double max_speed = 1.0;  ///< m/s (> 0); commanded velocities are clamped to it.
  double density = 10.0;   ///< kg/m^2 (> 0).
  double friction = 0.3;   ///< Contact friction coefficient (>= 0).
};

struct BlockSettings {
  double size = 0.4;             ///< Side of the square, m (> 0).
  double density = 5.0;          ///< kg/m^2 (> 0).
  double ground_friction = 0.6;  ///< Top-down friction coefficient mu against the floor (>= 0).
  double friction = 0.3;         ///< Contact friction coefficient (>= 0).
};

/// One block in its initial pose.
struct BlockDef {
  ObjectKind kind;
  Vec2 position;       ///< Centre, m.
  double angle = 0.0;  ///< rad.
};

/// A named zone: a row of square cells (a building site, a tower, a nest).
struct Zone {
  std::string name;  ///< The element that declares it in the environment file.
  StructureDef def;
};

/// What an application calls the things of its world in the environment file: the names of its
/// object kinds (`<block type="NAME">`) and its zones (each an element `<NAME x= y= .../>`
/// that must appear exactly once). The physics knows no kind or zone of its own.
struct EnvironmentVocabulary {
  /// Kind i is called kinds[i] (at most 255 kinds).
  std::vector<std::string> kinds;
  struct ZoneSpec {
    std::string element;
    /// The kinds whose blocks must all fit in the zone: its cell count defaults to their number
    /// (at least 1), and a smaller `cells` is refused.
    std::vector<ObjectKind> holds;
  };
  std::vector<ZoneSpec> zones;
};

struct EnvironmentDef {
  std::string name = "CollBing";
  /// Seed that placed the <random> blocks (and the default seed of the run).
  std::uint64_t seed = 1;
  /// The floor, from (0, 0) to (width, height), enclosed by static box walls.
  double arena_width = 20.0;
  double arena_height = 20.0;
  double wall_thickness = 0.5;
  PhysicsSettings physics;
  RobotSettings robots;
  BlockSettings block_settings;
  /// Every block, fixed ones first in file order, then the randomly placed ones. Block i of the
  /// World created from this definition has BlockId{i}.
  std::vector<BlockDef> blocks;
  /// Where blocks may be found; searchers explore it.
  Rect search_area{{0.0, 0.0}, {20.0, 20.0}};
  /// The kinds' names (kind i is kinds[i]), from the vocabulary the file was read with.
  std::vector<std::string> kinds;
  /// The zones, in the vocabulary's order (ZoneId i is zones[i]).
  std::vector<Zone> zones;
  /// Static boxes on the floor, axis-aligned (<obstacle x y width height/>, x and y the
  /// south-west corner): walls to robots, blocks and sensors alike.
  std::vector<Rect> obstacles;

  Rect arena() const { return {{0.0, 0.0}, {arena_width, arena_height}}; }
  /// REQUIRES: `zone` names one of `zones`.
  const StructureDef& zone(ZoneId zone) const { return zones.at(zone.value).def; }
  StructureDef& zone(ZoneId zone) { return zones.at(zone.value).def; }
  /// The zone called `name`, or nullopt.
  std::optional<ZoneId> findZone(std::string_view name) const;
  /// Number of blocks of `kind`.
  int count(ObjectKind kind) const;
  /// The name of `kind` ("?" when the vocabulary has none).
  std::string_view kindName(ObjectKind kind) const;
};

struct EnvironmentLoad {
  /// Set only when `diagnostics` is empty.
  std::optional<EnvironmentDef> environment;
  base::Diagnostics diagnostics;
};

/// Parses an environment file with the application's `vocabulary`. `filename` is used in
/// diagnostics only. `seed`, when given,
/// overrides the root's seed attribute (it places the <random> blocks). Never throws on bad
/// input: every problem found becomes a "file:line: ..." diagnostic.
EnvironmentLoad parseEnvironment(std::string_view xml, std::string_view filename,
                                 const EnvironmentVocabulary& vocabulary,
                                 std::optional<std::uint64_t> seed = std::nullopt);

/// Reads and parses the file at `path`. A missing or unreadable file is a diagnostic.
EnvironmentLoad loadEnvironment(const std::string& path, const EnvironmentVocabulary& vocabulary,
                                std::optional<std::uint64_t> seed = std::nullopt);

}  // namespace collbing::physics
