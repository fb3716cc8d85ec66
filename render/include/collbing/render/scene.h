// A plain snapshot of one simulation turn, filled by the simulator and read by a Renderer.
// It holds values only: the renderer never sees the simulation, Box2D or DEMiR-CF, so drawing
// a frame cannot change a run.
#pragma once

#include <string>
#include <vector>

#include "collbing/base/turn.h"
#include "collbing/base/vec2.h"
#include "collbing/physics/geometry.h"
#include "collbing/physics/structure.h"

namespace collbing::render {

using base::Vec2;

/// A building site or tower: a row of square cells (geometry in physics::StructureDef).
struct SceneStructure {
  /// Shown next to the row, e.g. "Building site", "B tower".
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
  /// 'A', 'B' or 'C'; any other letter is drawn in the "unknown" colour.
  char type = 'A';
  /// True once some robot has identified the block.
  bool identified = false;
  /// True while a robot holds it; held blocks are drawn above the robots.
  bool held = false;
};

/// Agent type of a robot, which sets its colour.
enum class RobotKind { Searcher, ACAgent, BAgent };

/// A sonar ray: from the robot centre to the point it hit (or its end at full range).
struct SonarRay {
  Vec2 from;
  Vec2 to;
};

/// One robot.
struct SceneRobot {
  std::string name;
  RobotKind kind = RobotKind::Searcher;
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
  int blocks_placed = 0;
  int blocks_total = 0;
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
  /// Usually three: the building site, the B tower and the C tower.
  std::vector<SceneStructure> structures;
  std::vector<SceneBlock> blocks;
  std::vector<SceneRobot> robots;
  std::vector<SceneMessage> messages;
  SceneCaption caption;
};

}  // namespace collbing::render
