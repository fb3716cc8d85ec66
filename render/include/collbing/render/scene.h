// A plain snapshot of one simulation turn, filled by the simulator and read by a Renderer.
// It holds values only: the renderer never sees the simulation, Box2D or DEMiR-CF, so drawing
// a frame cannot change a run.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "collbing/base/turn.h"
#include "collbing/base/vec2.h"
#include "collbing/physics/geometry.h"
#include "collbing/physics/structure.h"

namespace collbing::render {

using base::Vec2;

/// An 8-bit RGBA colour (a = 255 is opaque).
struct Colour {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
  std::uint8_t a = 255;
  constexpr bool operator==(const Colour&) const = default;
  /// The same colour with alpha `alpha`.
  constexpr Colour withAlpha(std::uint8_t alpha) const { return {r, g, b, alpha}; }
};

/// How frames show one object kind: the legend's word, the letter on the object, its colour.
struct SceneKind {
  std::string name;
  char letter = '?';
  Colour colour;
};

/// How frames show one agent type: the legend's word and the robot's colour.
struct SceneAgentType {
  std::string name;
  Colour colour;
};

/// The application's words and colours for what a frame shows (the renderer knows no
/// application): its object kinds, its agent types and what its progress counts.
struct SceneDescription {
  std::vector<SceneKind> kinds;             ///< By object kind (SceneBlock::kind).
  std::vector<SceneAgentType> agent_types;  ///< By agent type (SceneRobot::type).
  /// What SceneCaption::placed counts, e.g. "blocks placed", "items delivered".
  std::string progress = "placed";
  /// The legend's word for a structure's cell, e.g. "site / tower cell".
  std::string cell = "cell";
};

/// A structure of the application (a building site, a tower, a nest): a row of square cells
/// (geometry in physics::StructureDef).
struct SceneStructure {
  /// Shown next to the row, e.g. "building site", "nest".
  std::string name;
  physics::StructureDef def;
};

/// One block on the floor, being carried, or placed in a structure.
struct SceneBlock {
  /// Centre, metres.
  Vec2 position;
  /// Rotation, radians counter-clockwise from +x.
  double angle = 0.0;
  /// Side of the square, metres.
  double size = 0.4;
  /// Its object kind: an index of SceneDescription::kinds (another is drawn in the "unknown"
  /// colour).
  std::uint8_t kind = 0;
  /// True once some robot has identified the block.
  bool identified = false;
  /// True while a robot holds it; held blocks are drawn above the robots.
  bool held = false;
};

/// A sonar ray: from the robot centre to the point it hit (or its end at full range).
struct SonarRay {
  Vec2 from;
  Vec2 to;
};

/// One robot.
struct SceneRobot {
  std::string name;
  /// Its agent type, which sets its colour: an index of SceneDescription::agent_types.
  std::uint8_t type = 0;
  /// Centre, metres.
  Vec2 position;
  /// Heading, radians counter-clockwise from +x.
  double heading = 0.0;
  /// Disc radius, metres.
  double radius = 0.25;
  /// Failed robots are drawn grey.
  bool failed = false;
  /// Short label of the current task or phase, e.g. "Push-object-A"; empty for none.
  std::string task;
  /// Drawn only when RenderOptions::draw_sonar is set.
  std::vector<SonarRay> sonar;
};

/// A message delivered (or lost) this turn, drawn as a line from sender to receiver.
struct SceneMessage {
  Vec2 from;
  Vec2 to;
  /// Lost messages are drawn dashed, in their own colour.
  bool lost = false;
};

/// Numbers shown in the caption above the arena.
struct SceneCaption {
  base::Turn turn = 0;
  double sim_seconds = 0.0;
  int tasks_achieved = 0;
  /// Units of the mission done (SceneDescription::progress says what they are), of `total`.
  int placed = 0;
  int total = 0;
};

/// Everything one frame shows. World coordinates are metres, y up.
struct Scene {
  /// The floor runs from (0, 0) to (arena_width, arena_height).
  double arena_width = 20.0;
  double arena_height = 20.0;
  /// Walls of this thickness surround the floor on the outside.
  double wall_thickness = 0.5;
  /// Static boxes on the floor (axis-aligned, m), drawn like the walls.
  std::vector<physics::Rect> obstacles;
  /// The application's structures, in drawing order.
  std::vector<SceneStructure> structures;
  std::vector<SceneBlock> blocks;
  std::vector<SceneRobot> robots;
  std::vector<SceneMessage> messages;
  SceneCaption caption;
  SceneDescription description;
};

}  // namespace collbing::render
